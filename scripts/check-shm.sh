#!/usr/bin/env bash
# After the test suite: no Fast DDS or phri segment in /dev/shm newer than STAMP (a file touched
# before the suite), killed processes included. Lists what it finds. Usage: check-shm.sh STAMP
set -euo pipefail
stamp="$1"
left="$(find /dev/shm -maxdepth 1 -newer "$stamp" \( -name 'fast*' -o -name 'phri*' -o -name 'sem.fast*' \) 2>/dev/null || true)"
if [ -n "$left" ]; then
  echo "/dev/shm after the test suite: $(wc -l <<<"$left") Fast DDS segment(s) left:"; echo "$left"; exit 1
fi
echo "/dev/shm after the test suite: no Fast DDS or phri segment left"
