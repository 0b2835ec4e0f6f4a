#!/usr/bin/env bash
# The longest functions of the project's own code (Universal Ctags), longest first.
#   scripts/function-lengths.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
ctags -R --languages=C++ --kinds-C++=f --fields=+ne -x --_xformat='%{end} %{line} %F %N' components bench 2>/dev/null |
  awk '$1 ~ /^[0-9]+$/ {print $1 - $2 + 1, $3 ":" $2, $4}' | sort -rn | head -"${1:-12}"
