#!/usr/bin/env python3
"""Decodes a run's candump log with cantools and the bus's DBC, and holds every decoded value
that log.csv also records against the log's row of the same cycle.

    candump_vs_log.py DBC CANDUMP LOG_CSV

The decoder is cantools' (nobody in this project wrote it), the layout the DBC's: so a frame
the project encodes differently from what its DBC says fails here. Frames are matched to rows
by time: a run stamps every frame of cycle k, both directions, with t_k (in microseconds), and
log.csv's row k has t = t_k.

Per cycle, what is checked and how closely:
- ACT_CMD_* (commands) against `<input>.u`: within half the signal's step (the encoder rounds);
- ACT_POS_* (measured positions) against `<input>.u_ac`: the log holds the FCC's decode of the
  same raw value, so to f32 precision (1e-6);
- FCC_FAULT_STATES against each `<input>.state` (unmonitored: no channel; failed: isolated or
  identified; suspected: detected; healthy otherwise);
- FCC_STATUS's cycle counter against the row's index;
- FDD_EVALUATION (one input a cycle): its state, stage and decision against `.state`, `.stage`,
  `.i`, and log10 of `.theta` and `.j_th` within half the step of 0.001;
- FDD_SENSOR_MONITOR (one sensor a cycle): state, synthetic, fault type and value against
  `<sensor>.state`, `.synthetic`, `.fault`, `.value` (an IEEE 754 float: to f32 precision).

Prints one JSON line of counts on success; exits 1 with the first mismatches otherwise, 2 when
cantools is missing.
"""

import csv
import json
import math
import struct
import sys
from collections import defaultdict

try:
    import cantools
except ImportError:
    print("cantools is not installed (pip install cantools)", file=sys.stderr)
    sys.exit(2)

# f32 precision of values of at most a few units.
F32 = 1e-6


def f32(value):
    return struct.unpack("<f", struct.pack("<f", value))[0]


def read_candump(path):
    """Frames by timestamp (microseconds): a list of (id, data) in the log's order."""
    frames = defaultdict(list)
    with open(path) as log:
        for line in log:
            line = line.strip()
            if not line:
                continue
            stamp, _interface, frame = line.split()
            seconds, micros = stamp.strip("()").split(".")
            ident, data = frame.split("#")
            frames[int(seconds) * 1_000_000 + int(micros)].append(
                (int(ident, 16), bytes.fromhex(data))
            )
    return frames


def number(text):
    return float(text) if text != "" else math.nan


class Checker:
    def __init__(self):
        self.counts = defaultdict(int)
        self.failures = []
        # The decoded names seen, so the caller can tell the flight went through its states.
        self.seen = defaultdict(set)

    def check(self, what, ok, detail):
        self.counts[what] += 1
        if not ok and len(self.failures) < 20:
            self.failures.append(f"{what}: {detail}")
        elif not ok:
            self.failures.append(None)


def fault_state(state):
    if state == "":
        return "unmonitored"
    if state in ("isolated", "identified"):
        return "failed"
    if state == "detected":
        return "suspected"
    return "healthy"


def check_cycle(db, checker, k, row, frames):
    for ident, data in frames:
        message = db.get_message_by_frame_id(ident)
        signals = db.decode_message(ident, data, decode_choices=True, scaling=True)
        raw = db.decode_message(ident, data, decode_choices=False, scaling=False)
        name = message.name
        if name.startswith("ACT_CMD_") or name.startswith("ACT_POS_"):
            column = "u" if name.startswith("ACT_CMD_") else "u_ac"
            for signal in message.signals[2:]:
                logged = number(row[f"{signal.name}.{column}"])
                bus = signals[signal.name]
                bound = signal.scale / 2 + F32 if column == "u" else F32
                checker.check(
                    f"{name[:7]}.{column}",
                    abs(bus - logged) <= bound,
                    f"cycle {k} {signal.name}: bus {bus}, log {logged}, bound {bound}",
                )
        elif name == "FCC_FAULT_STATES":
            for signal in message.signals[2:]:
                expected = fault_state(row[f"{signal.name}.state"])
                checker.seen["fault_states"].add(str(signals[signal.name]))
                checker.check(
                    "FCC_FAULT_STATES",
                    str(signals[signal.name]) == expected,
                    f"cycle {k} {signal.name}: bus {signals[signal.name]}, log {expected}",
                )
        elif name == "FCC_STATUS":
            checker.check(
                "FCC_STATUS.cycle_counter",
                signals["cycle_counter"] == k,
                f"row {k}: bus cycle {signals['cycle_counter']}",
            )
        elif name == "FDD_EVALUATION":
            check_evaluation(checker, k, row, signals, raw)
        elif name == "FDD_SENSOR_MONITOR":
            check_sensor(checker, k, row, signals)


def check_evaluation(checker, k, row, signals, raw):
    input_name = str(signals["input"])
    state = row[f"{input_name}.state"]
    checker.seen["monitoring_states"].add(str(signals["monitoring_state"]))
    checker.check(
        "FDD_EVALUATION.state",
        str(signals["monitoring_state"]) == (state or "unmonitored"),
        f"cycle {k} {input_name}: bus {signals['monitoring_state']}, log {state!r}",
    )
    checker.check(
        "FDD_EVALUATION.stage",
        str(signals["reconfiguration_stage"]) == row[f"{input_name}.stage"],
        f"cycle {k} {input_name}: bus {signals['reconfiguration_stage']}",
    )
    if state == "":
        return
    checker.check(
        "FDD_EVALUATION.decision",
        signals["decision"] == number(row[f"{input_name}.i"]),
        f"cycle {k} {input_name}: bus {signals['decision']}",
    )
    for signal, column in (("theta_log10", "theta"), ("threshold_log10", "j_th")):
        logged = number(row[f"{input_name}.{column}"])
        if raw[signal] == -32767:
            ok, detail = logged < 10 ** -32.766, f"bus 0, log {logged}"
        else:
            # The encoder takes log10 in f32 and rounds to the step of 0.001.
            ok = abs(signals[signal] - math.log10(logged)) <= 0.0005 + F32
            detail = f"bus {signals[signal]}, log10 of log {math.log10(logged)}"
        checker.check(f"FDD_EVALUATION.{column}", ok, f"cycle {k} {input_name}: {detail}")


def check_sensor(checker, k, row, signals):
    sensor = str(signals["sensor"])
    checker.check(
        "FDD_SENSOR_MONITOR.state",
        str(signals["sensor_state"]) == row[f"{sensor}.state"],
        f"cycle {k} {sensor}: bus {signals['sensor_state']}",
    )
    checker.check(
        "FDD_SENSOR_MONITOR.synthetic",
        signals["synthetic"] == number(row[f"{sensor}.synthetic"]),
        f"cycle {k} {sensor}: bus {signals['synthetic']}",
    )
    fault = str(signals["fault_type"])
    checker.seen["sensor_faults"].add(fault)
    logged_fault = row[f"{sensor}.fault"] or "none"
    checker.check(
        "FDD_SENSOR_MONITOR.fault",
        fault == logged_fault,
        f"cycle {k} {sensor}: bus {fault}, log {logged_fault}",
    )
    if fault != "none":
        logged = number(row[f"{sensor}.value"])
        checker.check(
            "FDD_SENSOR_MONITOR.value",
            f32(signals["value"]) == f32(logged),
            f"cycle {k} {sensor}: bus {signals['value']}, log {logged}",
        )


def main():
    dbc, candump, log_csv = sys.argv[1:4]
    db = cantools.database.load_file(dbc)
    frames = read_candump(candump)
    checker = Checker()
    rows = 0
    with open(log_csv, newline="") as log:
        for k, row in enumerate(csv.DictReader(log)):
            stamp = round(float(row["t"]) * 1e6)
            cycle_frames = frames.pop(stamp, [])
            checker.check("cycle has frames", bool(cycle_frames), f"row {k} at t = {row['t']}")
            check_cycle(db, checker, k, row, cycle_frames)
            rows += 1
    checker.check("every frame has a row", not frames, f"{len(frames)} timestamps without a row")
    failures = [f for f in checker.failures if f is not None]
    if failures:
        print(f"{len(checker.failures)} mismatches; the first:", file=sys.stderr)
        print("\n".join(failures), file=sys.stderr)
        sys.exit(1)
    seen = {what: sorted(names) for what, names in checker.seen.items()}
    print(json.dumps({"rows": rows, "checked": dict(checker.counts), "seen": seen}))


if __name__ == "__main__":
    main()
