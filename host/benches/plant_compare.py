"""Largest differences between two traces of the same flight, against the sensors' resolution.

`python3 host/benches/plant_compare.py A.csv B.csv [--from T0] [--to T1]` reads two CSV files
with a `t` column (traces of `host/examples/plant_speed.rs --trace`, or two `log.csv` of
`ftc run`), pairs their rows by time and prints, for every column they share, the largest
absolute difference, where it happens, and, for the columns a sensor measures, the ratio of that
difference to the sensor's noise standard deviation and quantum (`SensorConfig::default`).
With `--statistics` it prints instead, for every shared column, the standard deviations of A
and B over the samples and of their differences from sample to sample, and B's relative to A's:
the comparison for flights in turbulence, whose realisations differ. Only the standard library
is needed.
"""

import csv
import math
import sys

# Noise standard deviation and quantisation step of the default sensors (host/src/plant/
# sensors.rs), in the traces' units, for the columns a sensor measures.
SENSOR = {
    "p": (5e-4, 1e-5),
    "q": (5e-4, 1e-5),
    "r": (5e-4, 1e-5),
    "roll": (5e-4, 1e-5),
    "pitch": (5e-4, 1e-5),
    "yaw": (5e-4, 1e-5),
    "tas": (0.3, 0.01),
    "cas": (0.3, 0.01),
    "mach": (0.001, 1e-4),
    "alt": (1.0, 0.1),
    "alpha": (0.002, 1e-4),
    "beta": (0.002, 1e-4),
    "aileron_il": (5e-4, 1e-5),
    "elevator_l": (5e-4, 1e-5),
    "rudder": (5e-4, 1e-5),
    "sensed_p": (5e-4, 1e-5),
    "sensed_q": (5e-4, 1e-5),
    "sensed_r": (5e-4, 1e-5),
    "sensed_ax": (0.01, 1e-3),
    "sensed_ay": (0.01, 1e-3),
    "sensed_az": (0.01, 1e-3),
}
# The closed loop's log.csv names (angles in degrees there): (trace name, scale to its units).
ALIASES = {
    "phi_deg": ("roll", math.pi / 180),
    "theta_deg": ("pitch", math.pi / 180),
    "psi_deg": ("yaw", math.pi / 180),
    "p_deg_s": ("p", math.pi / 180),
    "q_deg_s": ("q", math.pi / 180),
    "r_deg_s": ("r", math.pi / 180),
    "alpha_deg": ("alpha", math.pi / 180),
    "beta_deg": ("beta", math.pi / 180),
    "alt_m": ("alt", 1.0),
    "tas_mps": ("tas", 1.0),
    "cas_mps": ("cas", 1.0),
}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    columns = {name: [] for name in header}
    for row in rows[1:]:
        for name, cell in zip(header, row):
            try:
                columns[name].append(float(cell))
            except ValueError:
                columns[name].append(math.nan)
    return header, columns


def main() -> None:
    args = sys.argv[1:]
    t0 = float(args[args.index("--from") + 1]) if "--from" in args else -math.inf
    t1 = float(args[args.index("--to") + 1]) if "--to" in args else math.inf
    paths = [
        a
        for i, a in enumerate(args)
        if not a.startswith("--") and (i == 0 or args[i - 1] not in ("--from", "--to"))
    ]
    (ha, a), (hb, b) = read(paths[0]), read(paths[1])
    index_b = {round(t, 6): i for i, t in enumerate(b["t"])}
    pairs = [
        (i, index_b[round(t, 6)])
        for i, t in enumerate(a["t"])
        if round(t, 6) in index_b and t0 <= t <= t1
    ]
    first, last = a["t"][pairs[0][0]], a["t"][pairs[-1][0]]
    print(f"{len(pairs)} common samples from t = {first:.3f} to {last:.3f} s")
    if "--statistics" in args:
        statistics(ha, a, b, pairs)
        return
    print(
        f"{'column':<28} {'max |A - B|':>12} {'at t':>9} {'range of A':>12}"
        f" {'/ sensor σ':>11} {'/ quantum':>10}"
    )
    for name in ha:
        if name == "t" or name not in b:
            continue
        worst, at = 0.0, math.nan
        lo, hi = math.inf, -math.inf
        for i, j in pairs:
            x, y = a[name][i], b[name][j]
            if math.isnan(x) and math.isnan(y):
                continue
            d = abs(x - y) if not (math.isnan(x) or math.isnan(y)) else math.inf
            if name == "yaw" and d > math.pi:
                d = abs(d - 2 * math.pi)
            if name == "psi_deg" and d > 180.0:
                d = abs(d - 360.0)
            if d > worst:
                worst, at = d, a["t"][i]
            lo, hi = min(lo, x), max(hi, x)
        alias, scale = ALIASES.get(name, (name, 1.0))
        sensor = SENSOR.get(alias)
        ratio = ""
        if sensor:
            ratio = f"{worst * scale / sensor[0]:>11.2e} {worst * scale / sensor[1]:>10.2e}"
        print(f"{name:<28} {worst:>12.3e} {at:>9.2f} {hi - lo:>12.3e} {ratio}")


def deviation(values):
    """Standard deviation of the finite `values` (nan for fewer than two)."""
    finite = [v for v in values if not math.isnan(v)]
    if len(finite) < 2:
        return math.nan
    mean = sum(finite) / len(finite)
    return math.sqrt(sum((v - mean) ** 2 for v in finite) / (len(finite) - 1))


def statistics(header, a, b, pairs):
    """Per shared column: σ of A and B and of their sample-to-sample differences."""
    print(f"{'column':<28} {'σ A':>11} {'σ B':>11} {'B/A - 1':>8} {'σ ΔA':>11} {'σ ΔB':>11} {'B/A - 1':>8}")
    for name in header:
        if name == "t" or name not in b:
            continue
        xa = [a[name][i] for i, _ in pairs]
        xb = [b[name][j] for _, j in pairs]
        row = []
        for series in (xa, xb):
            row.append(deviation(series))
        for series in (xa, xb):
            row.append(deviation([y - x for x, y in zip(series, series[1:])]))
        sa, sb, da, db = row
        rel = lambda p, q: (q / p - 1.0) if p else math.nan
        print(f"{name:<28} {sa:>11.3e} {sb:>11.3e} {rel(sa, sb):>+8.3f} {da:>11.3e} {db:>11.3e} {rel(da, db):>+8.3f}")


if __name__ == "__main__":
    main()
