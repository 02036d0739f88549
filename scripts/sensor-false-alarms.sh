#!/usr/bin/env bash
# The flight-sensor monitoring's false-alarm exposure: fault-free flights of HOURS each (default
# 5) at four flight conditions in moderate turbulence with wind, each with the plant's
# parameters off nominal (mass, centre of gravity, inertia, aerodynamic derivatives, actuator
# time constants; the FCC's models stay nominal), and turns and climbs every few minutes.
# Prints each flight's false alarms and, for the flight sensors and the actuator channels
# apart, the rate per flight hour with its 95 % upper confidence bound (Poisson; 3.0/T with
# none). A benchmark, not a CI step (4 × 5 h take a few
# minutes on two cores): bash scripts/sensor-false-alarms.sh [HOURS]
set -euo pipefail
cd "$(dirname "$0")/.."
hours="${1:-5}"
duration=$(python3 -c "print(float($hours) * 3600.0)")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cargo build --release --bin ftc >/dev/null
conditions=(
  "cruise|altitude_m = 10000.0\nairspeed_mps = 240.0|mass_scale = 1.08\ncg_shift_m = 0.4\ninertia_scale = [1.1, 0.92, 1.05]\nactuator_tau_scale = 1.2\n[uncertainty.aero_scale]\ncm_alpha = 0.85\ncn_beta = 1.15\ncontrol_effectiveness = 0.9"
  "low|altitude_m = 1500.0\nairspeed_mps = 130.0\nflaps_deg = 20.0|mass_scale = 0.93\ncg_shift_m = -0.3\ninertia_scale = [0.9, 1.1, 0.95]\nactuator_tau_scale = 0.85\n[uncertainty.aero_scale]\ncm_q = 1.2\ncl_p = 0.85\ncontrol_effectiveness = 1.1"
  "high|altitude_m = 12000.0\nairspeed_mps = 250.0|mass_scale = 1.05\ncg_shift_m = 0.2\ninertia_scale = [1.05, 1.05, 1.1]\nactuator_tau_scale = 1.15\n[uncertainty.aero_scale]\ncm_alpha = 1.15\ncl_beta = 0.85\ncn_r = 0.85"
  "approach|altitude_m = 800.0\nairspeed_mps = 100.0\nflaps_deg = 25.0\nweight_kg = 250000.0|mass_scale = 1.0\ncg_shift_m = -0.4\ninertia_scale = [1.1, 0.95, 1.1]\nactuator_tau_scale = 1.25\n[uncertainty.aero_scale]\ncm_q = 0.85\ncn_beta = 0.85"
)
seed=100
for entry in "${conditions[@]}"; do
  IFS='|' read -r name initial uncertainty <<<"$entry"
  seed=$((seed + 1))
  file="$work/$name.toml"
  {
    printf 'name = "sensor-false-alarms-%s"\nseed = %d\nduration_s = %s\nmax_duration_s = %s\nfcc_rate_hz = 100\n' \
      "$name" "$seed" "$duration" "$duration"
    printf '[initial]\n%b\nheading_deg = 0.0\n' "$initial"
    printf '[environment]\nturbulence = "moderate"\nwind_ned_mps = [8.0, -5.0, 0.0]\n'
    printf '[uncertainty]\n%b\n' "$uncertainty"
    # A turn every 4 minutes, alternating sides.
    python3 - "$duration" <<'PY'
import sys
d = float(sys.argv[1])
t, k = 60.0, 0
while t + 30 < d:
    h = 30.0 if k % 2 == 0 else 0.0
    print(f"[[mission]]\nt_s = {t}\nheading_deg = {h}")
    t += 240.0
    k += 1
PY
  } >"$file"
  mkdir -p "$work/out-$name"
  # The log of hours of flight is not wanted here: it goes nowhere.
  ln -s /dev/null "$work/out-$name/log.csv"
done
pids=()
for entry in "${conditions[@]}"; do
  name="${entry%%|*}"
  timeout $((${hours%.*} * 600 + 900)) target/release/ftc run "$work/$name.toml" --out "$work/out-$name" \
    >"$work/$name.txt" 2>&1 &
  pids+=($!)
  # Two at a time on this machine's two cores.
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
wait
python3 - "$work" "$hours" <<'PY'
import json, sys, math
work, hours = sys.argv[1], float(sys.argv[2])
total_alarms, total_sensor, exposure = 0, 0, 0.0
for name in ["cruise", "low", "high", "approach"]:
    s = json.load(open(f"{work}/out-{name}/summary.json"))
    alarms = s["false_alarms"]
    sensor = [a for a in alarms if "sensor" in a]
    print(f"{name:9s} {s['duration_s'] / 3600:.1f} h: {len(alarms)} false alarms "
          f"({len(sensor)} flight sensors), loss of control {s['loss_of_control']}")
    for a in alarms:
        print(f"    {a.get('sensor') or a.get('actuator')} at {a['t']:.2f} s")
    total_alarms += len(alarms)
    total_sensor += len(sensor)
    exposure += s["duration_s"] / 3600
# 95 % upper bound of a Poisson rate with k events in T hours: the mu with P(N <= k) = 0.05,
# by bisection, the sum in logarithms so that large k does not underflow.
def upper(k, t):
    def p_le(mu):  # P(N <= k) for N ~ Poisson(mu)
        logs = [-mu + i * math.log(mu) - math.lgamma(i + 1) for i in range(k + 1)]
        top = max(logs)
        return math.exp(top) * sum(math.exp(x - top) for x in logs)
    lo, hi = 1e-9, 10.0 * (k + 3)
    for _ in range(200):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if p_le(mid) > 0.05 else (lo, mid)
    return hi / t
for what, k in [("flight sensors", total_sensor), ("actuator channels", total_alarms - total_sensor)]:
    print(f"{what}: {k} false alarms in {exposure:.1f} flight hours: {k / exposure:.3g} per hour, "
          f"95 % upper bound {upper(k, exposure):.3g} per hour")
PY
