#!/usr/bin/env bash
# The HIL sessions over SocketCAN, in the QEMU guest of hil-bridge/vcan-vm/run.sh (or directly
# where the kernel has vcan):
#   1. hil-bridge's vcan tests;
#   2. a lockstep session of scenarios/fig7-stuck-aileron.toml, fcc-hil and ftc hil both on
#      vcan0 under one session key (the FCC from --link-key-file, the aircraft from
#      FTC_LINK_KEY: each cycle closed by an authenticator frame), with unknown-identifier and
#      malformed frames injected by cansend during it, one second of the bus (both ways)
#      recorded by candump and replayed by canplayer 2.55 s after the recording began, and
#      floods (cangen, 500 random frames on an identifier no node takes and 500 on a position
#      identifier): with no cycle lost to the authentication, the state hash and the fault
#      times must equal `ftc run`'s (computed here, before the guest); with some (a copy
#      interleaved past the gate's search, counted), the real fault must still be isolated;
#      either way the FCC must isolate no healthy surface and refuse the replay and floods;
#   3. a real-time session at 100 Hz for 60 s held to a budget, with cansend injecting a
#      malformed frame, an unknown identifier and a replayed (repeated, hence old) measurement
#      frame at t = 20 s: each must be counted and rejected by the FCC and cause no isolation;
#   4. canplayer replaying two seconds of `ftc run --candump`'s bus log onto vcan0: candump
#      must see every frame, in order.
# Every figure is printed; the guest's summaries come back on the serial console between
# HIL-JSON markers and are saved in $HIL_VCAN_OUT (default target/hil-vcan).
#
# Usage: scripts/hil-vcan.sh [run.sh options, e.g. --timeout 900]
# Needs: apt-get install -y qemu-system-x86 linux-image-amd64 busybox-static can-utils cpio jq
# Exit status: 0 all checks passed; 1 a check failed; run.sh's codes otherwise (2 missing
# requirement, 124 timeout).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
cd "$repo"
command -v jq >/dev/null || { echo "hil-vcan: needs jq" >&2; exit 2; }
started=$(date +%s)
target=${CARGO_TARGET_DIR:-$repo/target}
out=${HIL_VCAN_OUT:-$target/hil-vcan}
rm -rf "$out" && mkdir -p "$out"
scenario=scenarios/fig7-stuck-aileron.toml
# The real-time session in the 2-vCPU TCG guest at 100 Hz (docs/hil.md) is held to a budget
# of at most half its 6,000 cycles missed (HIL_VCAN_MAX_MISSED; HIL_VCAN_MAX_P99_US adds a
# latency limit): a guard against a session that falls apart (an FCC left a cycle behind
# misses every cycle), not the aim of none, which the emulated guest keeps on a quiet host
# (five runs of six with the 200 Hz plant at load 0.5-1.2: none missed on either side) but
# not on a loaded or slow one. Its figures are what CI prints and docs/hil.md records. Before the
# sessions' warm-up, four runs at load 3-5: 23, 13, 4 and 18 missed; with it, four runs at
# load 3-8: 2, 15, 30 and 26 missed, p99 latency 4.5-5.3 ms; hours later on the same machine
# kind, idle but slow (JSBSim's B747 took 0.6-1.0 s for 600 s, 0.36 s on the reference
# machine): 326, 129, 41 and 2,043 missed, p99 10.3, 8.6, 7.2 and 13.1 ms, wake lateness up
# to 39 ms. The misses fall on the host's stalls (cyclictest at SCHED_FIFO 90 on it: up to
# 6.8 ms on a good day), which the guest cannot hide; a real target's budget is measured
# natively (docs/hil.md). The budget's exit status itself is tested in tests/hil_udp.rs.
realtime_budget=(--budget-missed-deadlines "${HIL_VCAN_MAX_MISSED:-3000}")
if [ -n "${HIL_VCAN_MAX_P99_US:-}" ]; then
    realtime_budget+=(--budget-latency-p99-us "$HIL_VCAN_MAX_P99_US")
fi

echo "hil-vcan: building (release)" >&2
cargo build --release -p ftc-host -p fcc-hil --bins
vcan_tests=$(cargo test -p hil-bridge --features socketcan --test vcan --no-run --message-format=json 2>/dev/null \
  | sed -n 's/.*"executable":"\([^"]*\)".*/\1/p' | tail -n 1)
[[ -n "$vcan_tests" ]] || { echo "hil-vcan: building the vcan tests failed" >&2; exit 1; }
ftc="$target/release/ftc"
fcc_hil="$target/release/fcc-hil"

echo "hil-vcan: the in-process reference (ftc run)" >&2
"$ftc" run "$scenario" --out "$out/run" >/dev/null
jq '{state_hash, faults}' "$out/run/summary.json" > "$out/reference.json"
# Two seconds of the same flight with its bus log, for canplayer in the guest.
sed 's/^duration_s = .*/duration_s = 2.0/' "$scenario" > "$out/short.toml"
"$ftc" run "$out/short.toml" --out "$out/short" --candump "$out/short/bus.log" >/dev/null

guest="$out/guest.sh"
cat > "$guest" <<GUEST
#!/bin/sh
# Runs inside the guest (chrooted into this machine's root, /run writable).
set -u
w=/run/hil && mkdir -p \$w
fail=0
check() { if [ "\$2" = "\$3" ]; then echo "HIL-CHECK ok   \$1: \$2"; else echo "HIL-CHECK FAIL \$1: got \$2, want \$3"; fail=1; fi; }
emit() { echo "HIL-JSON-BEGIN \$1"; cat "\$2"; echo "HIL-JSON-END \$1"; }

echo "== hil-bridge vcan tests"
"$vcan_tests" --ignored --test-threads=1 || fail=1

echo "== lockstep over vcan0, with injected unknown-id and malformed frames"
t0=\$(date +%s)
head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \\n' > \$w/link.key
"$fcc_hil" --scenario $scenario --can vcan0 --mode lockstep --link-key-file \$w/link.key --report \$w/fcc-lockstep.json > \$w/fcc-lockstep.txt 2>&1 &
fcc=\$!
( sleep 3; cansend vcan0 7FF#0011223344556677; cansend vcan0 136#0102; sleep 2; cansend vcan0 1F4#00 ) &
inject=\$!
# Replay (issue 20): one second of every frame on the bus, sent again 2.55 s after the
# recording began at its recorded pace, so that some of it carries the running cycle's code;
# then floods of random frames. Without the key a replayed frame that lands between the FCC's
# commands and the aircraft's answer is taken as genuine (CAN frames carry no MAC); with it,
# only the frames an authenticator verifies reach either end.
( sleep 7; timeout 1 candump -L vcan0 > \$w/recorded.log; sleep 1.55
  canplayer -I \$w/recorded.log vcan0=vcan0
  cangen vcan0 -I 7F0 -L 8 -D r -g 1 -n 500
  cangen vcan0 -I 136 -L 8 -D r -g 1 -n 500
  echo "replayed \$(wc -l < \$w/recorded.log) frames, flooded 2 x 500" ) &
replay=\$!
FTC_LINK_KEY=\$(cat \$w/link.key) "$ftc" hil $scenario --can vcan0 --mode lockstep --fcc-report \$w/fcc-lockstep.json --out \$w/lockstep || fail=1
wait \$fcc || fail=1
wait \$inject; wait \$replay
cat \$w/fcc-lockstep.txt
echo "HIL-TIME lockstep \$((\$(date +%s) - t0)) s"
jq '{timing, state_hash, faults, plant_state_hash}' \$w/lockstep/summary.json > \$w/lockstep.json
emit lockstep \$w/lockstep.json
emit fcc-lockstep \$w/fcc-lockstep.json
# A cycle whose genuine frames a replayed copy interleaved past the gate's search is lost whole
# (counted, docs/bus.md): with none lost the session must be `ftc run`'s to the bit; with some,
# it must still isolate the real fault and nothing else.
lost=\$(( \$(jq .timing.frames.unverified_cycles \$w/fcc-lockstep.json) + \$(jq .timing.frames.unverified_cycles \$w/lockstep/summary.json) ))
echo "HIL-FIGURE lockstep cycles lost to authentication: \$lost"
if [ "\$lost" = 0 ]; then
  check "lockstep state_hash" "\$(jq -r .state_hash \$w/lockstep/summary.json)" "$(jq -r .state_hash "$out/reference.json")"
  check "lockstep fault times" "\$(jq -c .faults \$w/lockstep/summary.json)" '$(jq -c .faults "$out/reference.json")'
  check "lockstep incomplete cycles" "\$(jq .timing.incomplete_cycles \$w/lockstep/summary.json)" 0
else
  check "lockstep real fault isolated" "\$(jq '.faults[0].t_isolate != null' \$w/lockstep/summary.json)" true
fi
check "lockstep FCC unknown ids (2 injected, and the flood)" "\$(jq '.timing.frames.unknown_id >= 2' \$w/fcc-lockstep.json)" true
# One injected by cansend, the rest the floods' random payloads (those queued: the receive
# thread drops an unreadable frame while its queue is half full).
check "lockstep FCC malformed (1 injected, and the floods)" "\$(jq '.timing.frames.malformed + .timing.frames.filtered >= 1' \$w/fcc-lockstep.json)" true
check "lockstep FCC false alarms under replay and floods" "\$(jq '.false_alarms | length' \$w/fcc-lockstep.json)" 0
check "lockstep FCC refused the replay unverified" "\$(jq '.timing.frames.unauthenticated > 0' \$w/fcc-lockstep.json)" true
echo "HIL-FIGURE lockstep FCC refused: \$(jq -c '.timing.frames | {unauthenticated, unverified_cycles, wrong_cycle, early, filtered, repeated, out_of_order, malformed, link_fault_cycles, queue_overflows}' \$w/fcc-lockstep.json)"
echo "HIL-FIGURE lockstep aircraft refused: \$(jq -c '.timing.frames | {unauthenticated, unverified_cycles, wrong_cycle, early, filtered}' \$w/lockstep/summary.json)"

echo "== real time at 100 Hz for 60 s, cansend injections at t = 20 s"
# QEMU's threads at a real-time priority for this session only (run.sh --rt-priority).
if [ -n "\${FTC_VM_REALTIME_ACK:-}" ]; then
  echo FTC_VM_REALTIME
  i=0; while [ ! -e "\$FTC_VM_REALTIME_ACK" ] && [ \$i -lt 100 ]; do sleep 0.1; i=\$((i + 1)); done
fi
# One vCPU each: on one, every frame the aircraft sends wakes the FCC's receive thread, which
# preempts the aircraft (0.1-0.3 ms a switch in the guest), so a cycle's measurement frames
# took 3 ms (p50) to 8 ms (p99) to cross and the FCC had to run 5 ms after the aircraft's
# release; now they are in 1.2 ms (p99) after it, and the FCC keeps its default phase (T/4).
pin_fcc=""; pin_ftc=""
if [ "\$(nproc)" -ge 2 ]; then pin_fcc="taskset -c 1"; pin_ftc="taskset -c 0"; fi
t0=\$(date +%s)
\$pin_fcc chrt -f 50 "$fcc_hil" --scenario $scenario --can vcan0 --mode realtime --duration-s 60 --report \$w/fcc-realtime.json > \$w/fcc-realtime.txt 2>&1 &
fcc=\$!
( sleep 20
  cansend vcan0 136#0102
  cansend vcan0 7FF#0011223344556677
  # A measurement frame replayed: a repeat of its counter, or older by the time it is back.
  frame=\$(candump -L -n 1 vcan0,136:7FF | cut -d' ' -f3)
  cansend vcan0 "\$frame"
  echo "injected 136#0102, 7FF#0011223344556677 and a replay of \$frame" ) &
inject=\$!
\$pin_ftc chrt -f 40 "$ftc" hil $scenario --can vcan0 --mode realtime --duration-s 60 --command-window 0.9 --fcc-report \$w/fcc-realtime.json --out \$w/realtime ${realtime_budget[*]}
status=\$?
wait \$fcc; wait \$inject
[ -n "\${FTC_VM_REALTIME_ACK:-}" ] && echo FTC_VM_NORMAL
cat \$w/fcc-realtime.txt
echo "HIL-TIME realtime \$((\$(date +%s) - t0)) s"
jq '{timing, faults, bus_fault_states}' \$w/realtime/summary.json > \$w/realtime.json
emit realtime \$w/realtime.json
emit fcc-realtime \$w/fcc-realtime.json
check "realtime budget (exit status)" \$status 0
check "realtime FCC unknown ids (1 injected)" "\$(jq .timing.frames.unknown_id \$w/fcc-realtime.json)" 1
check "realtime FCC malformed (1 injected)" "\$(jq .timing.frames.malformed \$w/fcc-realtime.json)" 1
# The replayed frame is refused as a repeat, as older than the last, as of another cycle, as
# too early, or before the queue; a late straggler of the session itself may add to them.
check "realtime FCC replay rejected" "\$(jq '.timing.frames | (.repeated + .out_of_order + .wrong_cycle + .early + .filtered) >= 1' \$w/fcc-realtime.json)" true
echo "HIL-FIGURE realtime false alarms \$(jq '.false_alarms | length' \$w/fcc-realtime.json)"

echo "== canplayer replays ftc run's bus log onto vcan0"
candump -L vcan0 > \$w/played.log &
listener=\$!
sleep 1
canplayer -g 1 -I $out/short/bus.log vcan0=ftc0
sleep 1
kill \$listener
check "canplayer: frames of the bus log on vcan0" "\$(wc -l < \$w/played.log)" "\$(wc -l < $out/short/bus.log)"
check "canplayer: the same frames in order" "\$(cut -d' ' -f3 \$w/played.log | md5sum | cut -c1-32)" "\$(cut -d' ' -f3 $out/short/bus.log | md5sum | cut -c1-32)"
exit \$fail
GUEST
chmod +x "$guest"

echo "hil-vcan: into the guest" >&2
set +e
# Two vCPUs (HIL_VCAN_SMP), one for each process. During the real-time session QEMU's
# threads run at SCHED_FIFO priority HIL_VCAN_CHRT (default 10; empty: normal scheduling): on
# a loaded machine an ordinary QEMU is descheduled for up to half a second, which the guest
# sees as a stalled clock. The kernel's RT throttling still leaves 5 % of each CPU to the rest.
# The guest's time limit (HIL_VCAN_TIMEOUT, default 600 s; run.sh's own is 300): on a machine
# at load 6-8 the lockstep session alone took 58-72 s and once the whole guest more than 300 s.
vm_options=(--smp "${HIL_VCAN_SMP:-2}" --timeout "${HIL_VCAN_TIMEOUT:-600}")
chrt_priority=${HIL_VCAN_CHRT-10}
[[ -n "$chrt_priority" ]] && vm_options+=(--rt-priority "$chrt_priority")
"$repo/hil-bridge/vcan-vm/run.sh" "${vm_options[@]}" "$@" -- /bin/sh "$guest" 2>&1 | tee "$out/console.log"
status=${PIPESTATUS[0]}
set -e
# The guest's summaries, back from the console.
for name in lockstep fcc-lockstep realtime fcc-realtime; do
  tr -d '\r' < "$out/console.log" | sed -n "/^HIL-JSON-BEGIN $name\$/,/^HIL-JSON-END $name\$/p" | sed '1d;$d' > "$out/$name.json" || true
done
grep -a "HIL-CHECK" "$out/console.log" | tr -d '\r' >&2 || true
echo "hil-vcan: $(( $(date +%s) - started )) s in all; results in $out" >&2
exit "$status"
