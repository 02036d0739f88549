#!/usr/bin/env bash
# Builds hil-bridge's vcan integration tests on this machine and runs them where vcan0 exists
# (here, or in the QEMU guest of run.sh). Arguments go to run.sh (for example --timeout 600).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
cd "$repo"
binary=$(cargo test -p hil-bridge --features socketcan --test vcan --no-run --message-format=json 2>/dev/null \
  | sed -n 's/.*"executable":"\([^"]*\)".*/\1/p' | tail -n 1)
if [[ -z "$binary" ]]; then
  echo "vcan-tests: building the vcan test binary failed" >&2
  cargo test -p hil-bridge --features socketcan --test vcan --no-run
  exit 1
fi
exec "$here/run.sh" "$@" -- "$binary" --ignored --nocapture --test-threads=1
