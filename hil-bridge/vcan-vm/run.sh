#!/usr/bin/env bash
# Runs a command where a vcan0 interface exists.
#
# If this machine's kernel has vcan (vcan0 is up, or can be made), the command runs here.
# Otherwise a QEMU x86-64 guest boots Debian's stock kernel (software emulation, -accel tcg;
# KVM guests hang on nested virtualisation), loads the virtio, 9p and CAN modules, mounts
# this machine's root read-only over 9p, creates vcan0 and runs the command chrooted into it.
# The command's exit status comes back over the serial console.
#
# Usage: run.sh [--timeout SECONDS] [--vm] -- COMMAND [ARGS...]
#   --timeout  give up after this long (default 300 s); exit 124
#   --vm       use the guest even if the kernel here has vcan
# The command sees FTC_VCAN=vcan0 and starts in the current directory.
#
# Needs (nothing is installed by this script):
#   apt-get install -y qemu-system-x86 linux-image-amd64 busybox-static can-utils
# (can-utils is optional: it gives the guest cansend/candump.)
# Exit status: the command's; 124 on timeout; 2 when a requirement is missing; 3 when the
# guest did not report a status.
set -euo pipefail

timeout_s=300
force_vm=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --timeout) timeout_s="$2"; shift 2 ;;
    --vm) force_vm=1; shift ;;
    --) shift; break ;;
    *) break ;;
  esac
done
if [[ $# -eq 0 ]]; then
  sed -n '2,/^set -euo/p' "$0" | sed '$d' >&2
  exit 2
fi

say() { echo "vcan-vm: $*" >&2; }

native_vcan() {
  ip link show vcan0 >/dev/null 2>&1 && return 0
  { ip link add dev vcan0 type vcan && ip link set up vcan0; } >/dev/null 2>&1
}

if [[ $force_vm -eq 0 ]] && native_vcan; then
  say "kernel has vcan: running directly on vcan0"
  ip link set up vcan0 >/dev/null 2>&1 || true
  FTC_VCAN=vcan0 timeout "$timeout_s" "$@"
  exit $?
fi

missing=()
command -v qemu-system-x86_64 >/dev/null || missing+=("qemu-system-x86_64 (package qemu-system-x86)")
kver=""
for dir in /lib/modules/*/; do
  v=$(basename "$dir")
  [[ -f /boot/vmlinuz-$v && -d /lib/modules/$v/kernel/drivers/net/can ]] && kver="$v"
done
[[ -n "$kver" ]] || missing+=("a Debian kernel with CAN modules under /boot and /lib/modules (package linux-image-amd64)")
busybox=""
for candidate in /bin/busybox /usr/bin/busybox; do
  if [[ -x $candidate ]] && ! ldd "$candidate" >/dev/null 2>&1; then busybox=$candidate; fi
done
[[ -n "$busybox" ]] || missing+=("a static busybox (package busybox-static)")
command -v cpio >/dev/null || missing+=("cpio")
if [[ ${#missing[@]} -gt 0 ]]; then
  say "this kernel has no vcan and a guest cannot be booted; missing:"
  for m in "${missing[@]}"; do say "  - $m"; done
  say "install with: apt-get install -y qemu-system-x86 linux-image-amd64 busybox-static can-utils cpio"
  exit 2
fi
command -v cansend >/dev/null || say "can-utils not installed: the guest has no cansend/candump"

work=$(mktemp -d "${TMPDIR:-/tmp}/vcan-vm.XXXXXX")
trap 'rm -rf "$work"' EXIT
root="$work/initramfs"
mkdir -p "$root/bin" "$root/lib/modules" "$root/proc" "$root/sys" "$root/dev" "$root/host"
cp "$busybox" "$root/bin/busybox"

modules=(virtio_ring virtio virtio_pci_modern_dev virtio_pci_legacy_dev virtio_pci
  9pnet 9pnet_virtio netfs fscache 9p can-dev can can-raw vcan)
: > "$root/modules.list"
for m in "${modules[@]}"; do
  file=$(find "/lib/modules/$kver/kernel" -name "$m.ko*" | head -n 1)
  if [[ -z "$file" ]]; then
    say "module $m not found as a file (built in?), skipped"
    continue
  fi
  case "$file" in
    *.ko.xz) xz -dc "$file" > "$root/lib/modules/$m.ko" ;;
    *.ko.zst) zstd -dcq "$file" > "$root/lib/modules/$m.ko" ;;
    *.ko.gz) gzip -dc "$file" > "$root/lib/modules/$m.ko" ;;
    *) cp "$file" "$root/lib/modules/$m.ko" ;;
  esac
  echo "$m" >> "$root/modules.list"
done

# The command, quoted for the guest's shell.
{
  printf 'cd %q || exit 125\n' "$PWD"
  printf 'export FTC_VCAN=vcan0 TMPDIR=/run/ftc-vm HOME=/run/ftc-vm PATH=%q\n' "$PATH"
  printf 'mkdir -p /run/ftc-vm\n'
  printf 'exec'; printf ' %q' "$@"; printf '\n'
} > "$root/command.sh"

cat > "$root/init" <<'INIT'
#!/bin/busybox sh
/bin/busybox --install -s /bin
export PATH=/bin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
for m in $(cat /modules.list); do
  insmod /lib/modules/$m.ko 2>/dev/null || echo "vcan-vm guest: insmod $m failed"
done
status=3
if mount -t 9p -o trans=virtio,version=9p2000.L,ro host /host; then
  mount -t proc proc /host/proc
  mount -t sysfs sysfs /host/sys
  mount -t devtmpfs devtmpfs /host/dev
  # Writable scratch space where the host has nothing the command needs.
  mount -t tmpfs tmpfs /host/run
  cp /command.sh /host/run/command.sh
  if chroot /host /bin/sh -c 'ip link add dev vcan0 type vcan && ip link set up vcan0'; then
    chroot /host /bin/sh /run/command.sh
    status=$?
  else
    echo "vcan-vm guest: cannot create vcan0"
  fi
else
  echo "vcan-vm guest: cannot mount the host root over 9p"
fi
echo "FTC_VM_EXIT=$status"
poweroff -f
INIT
chmod +x "$root/init"
(cd "$root" && find . | cpio -o -H newc --quiet | gzip -1) > "$work/initrd.gz"

say "booting Debian kernel $kver under QEMU (tcg) for: $*"
start_ms=$(( $(date +%s%N) / 1000000 ))
set +e
timeout "$timeout_s" qemu-system-x86_64 -accel tcg -m 1024 -smp 1 \
  -kernel "/boot/vmlinuz-$kver" -initrd "$work/initrd.gz" \
  -virtfs local,path=/,mount_tag=host,security_model=none,readonly=on,multidevs=remap \
  -nographic -no-reboot -append "console=ttyS0 quiet panic=-1" \
  < /dev/null | tee "$work/console.log"
qemu_status=${PIPESTATUS[0]}
set -e
elapsed_ms=$(( $(date +%s%N) / 1000000 - start_ms ))
say "guest boot, command and power-off took $((elapsed_ms / 1000)).$(printf %03d $((elapsed_ms % 1000))) s"
if [[ $qemu_status -eq 124 ]]; then
  say "timed out after ${timeout_s} s"
  exit 124
fi
status=$(tr -d '\r' < "$work/console.log" | sed -n 's/^FTC_VM_EXIT=\([0-9]*\)$/\1/p' | tail -n 1)
if [[ -z "$status" ]]; then
  say "the guest reported no exit status (qemu exit $qemu_status)"
  exit 3
fi
exit "$status"
