#!/usr/bin/env bash
# The LWA driver over a real kernel CAN stack: this host's kernel may have no CAN, so boot Debian's
# kernel (the linux-image package, fetched into the build tree) under qemu (TCG, no KVM needed)
# with an initramfs of busybox, the can, can-raw and vcan modules, and the statically linked
# driver + emulator check (tests/vm/vcan_check.cpp) on vcan0.
#   run_vcan_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
vm=$build/vm
mkdir -p "$vm"
cd "$vm"

for tool in qemu-system-x86_64 busybox cpio gzip apt-cache python3 strings; do
  command -v "$tool" >/dev/null || { echo "vcan test: $tool not found (make deps installs qemu-system-x86, busybox-static, cpio)"; exit 2; }
done

# Debian's current kernel for this release, unpacked (not installed).
if ! ls kernel/boot/vmlinuz-* >/dev/null 2>&1; then
  pkg=$(apt-cache depends linux-image-amd64 | awk '/Depends: linux-image-[0-9]/{print $2; exit}')
  [ -n "$pkg" ] || { echo "vcan test: no linux-image package behind linux-image-amd64"; exit 2; }
  rm -f ./*.deb
  apt-get download "$pkg" >download.log 2>&1 || { cat download.log; echo "vcan test: could not download $pkg"; exit 2; }
  rm -rf kernel && dpkg-deb -x ./"$pkg"_*.deb kernel && rm -f ./*.deb
fi
vmlinuz=$(ls kernel/boot/vmlinuz-* | head -1)
kver=${vmlinuz##*/vmlinuz-}
mods=kernel/lib/modules/$kver/kernel

# The check, static (the initramfs has no libraries).
g++ -std=c++17 -O2 -static -pthread -I"$src/components/drivers/include" \
  "$src"/components/drivers/src/{can_port,powercube_protocol,lwa_driver,powercube_emulator,canopen,wheel_driver,ds402_emulator,ati_can,ft_driver,ft_emulator}.cpp \
  "$src/tests/vm/vcan_check.cpp" -o vcan_check 2> >(grep -v "statically linked" >&2)

# The arm's limits from the robot file (Table 2.2), as the driver process reads them.
limits=$(python3 - "$src/config/robots/aros.yaml" <<'PY'
import math, sys, yaml
robot = yaml.safe_load(open(sys.argv[1]))
print(";".join("%s:%.9g,%.9g,%.9g,%.9g" % (j["name"], math.radians(j["position_deg"][0]), math.radians(j["position_deg"][1]),
      math.radians(j["max_velocity_deg_s"]), math.radians(j["max_acceleration_deg_s2"])) for j in robot["joints"]))
PY
)

rm -rf root && mkdir -p root/bin root/mod root/proc root/sys root/dev
cp "$(command -v busybox)" root/bin/busybox
for a in sh mount insmod ip poweroff cat echo uname grep sleep; do ln -s busybox "root/bin/$a"; done
# The modules and what they depend on (their modinfo "depends=" line), dependencies first.
order=()
want() {
  local name=$1 file dep
  for m in "${order[@]}"; do [ "$m" = "$name" ] && return 0; done
  file=$(find "$mods" -name "$name.ko" -o -name "${name//-/_}.ko" | head -1)
  [ -n "$file" ] || { echo "vcan test: module $name not in $pkg_dir"; exit 2; }
  for dep in $(strings "$file" | sed -n 's/^depends=//p' | tr ',' ' '); do want "$dep"; done
  order+=("$name")
  cp "$file" root/mod/
}
pkg_dir=$mods
for m in can can-raw vcan; do want "$m"; done
printf '%s\n' "${order[@]}" > root/mod/order
cp vcan_check root/vcan_check
printf '%s' "$limits" > root/limits
cat > root/init <<'INIT'
#!/bin/sh
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
for m in $(cat /mod/order); do insmod /mod/$m.ko || echo "VM: insmod $m failed"; done
for i in vcan0 vcan1; do ip link add dev $i type vcan && ip link set $i up || echo "VM: $i not created"; done
echo "VM: kernel $(uname -r), $(grep -c ^processor /proc/cpuinfo) CPU(s), $(ip -o link show type vcan | grep -o 'vcan[0-9]' | tr '\n' ' ')"
/vcan_check vcan0 vcan1 "$(cat /limits)"
echo "VM-EXIT $?"
poweroff -f
INIT
chmod +x root/init
(cd root && find . | cpio -o -H newc --quiet) | gzip -1 > initramfs.gz

start=$(date +%s)
timeout 900 qemu-system-x86_64 -accel tcg -m 512 -smp 2 -nographic -no-reboot \
  -kernel "$vmlinuz" -initrd initramfs.gz -append "console=ttyS0 panic=-1 quiet" > console.log 2>&1 || true
end=$(date +%s)
grep -E "^(VM|VCAN-CHECK)" console.log | tr -d '\r'
echo "vcan test: the VM ran $((end - start)) s (boot, the check, power-off; qemu TCG on this host)"
grep -q "^VCAN-CHECK PASS" <(tr -d '\r' < console.log) || { echo "vcan test: no PASS; the console is in $vm/console.log"; tail -30 console.log; exit 1; }
