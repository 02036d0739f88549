#!/usr/bin/env bash
# Builds the FCC for the Cortex-M4F, runs it under QEMU's mps2-an386 on the recorded inputs,
# prints the digest of all outputs and checks it against the host's (expected-digest.txt,
# which `cargo test -p fcc --test replay` verifies on the host).
set -euo pipefail
cd "$(dirname "$0")"
command -v qemu-system-arm >/dev/null || { echo "qemu-system-arm is missing (apt-get install qemu-system-arm)" >&2; exit 2; }
cargo build --release --quiet
elf="${CARGO_TARGET_DIR:-target}/thumbv7em-none-eabihf/release/fcc-mps2"
output="$(timeout 600 qemu-system-arm -cpu cortex-m4 -machine mps2-an386 -nographic \
    -semihosting-config enable=on,target=native -kernel "$elf")"
echo "$output"
target_digest="$(echo "$output" | sed -n 's/^fcc replay digest: //p')"
host_digest="$(tr -d '[:space:]' < expected-digest.txt)"
if [[ "$target_digest" == "$host_digest" ]]; then
    echo "qemu digest matches the host: $host_digest"
else
    echo "qemu digest $target_digest differs from the host's $host_digest" >&2
    exit 1
fi
