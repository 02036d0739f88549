#!/usr/bin/env bash
# The browser test of the visualisation (tests/browser/run.mjs): headless Debian Chromium,
# driven by playwright-core, against the real closed loop (`ftc run ... --viz --realtime`).
# Installs nothing: it needs Chromium (`apt-get install chromium`) and Node.js with npm; the
# test's only npm package comes from the registry through `npm ci`. Screenshots go to
# out/browser-test/. Also checks that the committed front end (host/web/dist) is what
# host/web/build.sh makes from its sources.
set -euo pipefail
cd "$(dirname "$0")/.."
CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$CHROMIUM" ]; then
  echo "browser test: no Chromium at $CHROMIUM (apt-get install chromium)" >&2
  exit 1
fi
for tool in node npm cargo; do
  command -v "$tool" >/dev/null || { echo "browser test: $tool not found" >&2; exit 1; }
done

bash host/web/build.sh >/dev/null
if ! git diff --quiet --exit-code -- host/web/dist; then
  echo "browser test: host/web/dist is not what host/web/build.sh builds; rebuild and commit it" >&2
  git diff --stat -- host/web/dist >&2
  exit 1
fi

cargo build --release -p ftc-host --bin ftc
target=${CARGO_TARGET_DIR:-target}
(cd tests/browser && npm ci --no-audit --no-fund --loglevel=error)
CHROMIUM="$CHROMIUM" FTC="$target/release/ftc" node tests/browser/run.mjs
