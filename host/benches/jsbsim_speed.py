"""JSBSim's B747 flown for a given simulated time at its default 120 Hz, wall time printed.

The reference point for `host/examples/plant_speed.rs`: `python3 host/benches/jsbsim_speed.py
3600` prints `jsbsim_wall_s=<seconds>`. Needs the `jsbsim` Python package (which ships the
`B747` aircraft), installed with `pip install jsbsim`.
"""

import sys
import time

import jsbsim


def main() -> None:
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 3600.0
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model("B747")
    fdm["ic/h-sl-ft"] = 32808.0  # 10,000 m, as the plant's run
    fdm["ic/vt-fps"] = 787.0  # 240 m/s
    fdm["ic/gamma-deg"] = 0.0
    fdm.run_ic()
    for engine in range(4):
        fdm[f"propulsion/engine[{engine}]/set-running"] = 1
        fdm[f"fcs/throttle-cmd-norm[{engine}]"] = 0.8
    try:
        fdm.do_trim(1)
    except RuntimeError:
        pass  # an untrimmed start costs the same per step, which is what is measured
    steps = int(round(seconds / fdm.get_delta_t()))
    start = time.perf_counter()
    for _ in range(steps):
        fdm.run()
    wall = time.perf_counter() - start
    print(
        f"jsbsim: B747, {steps * fdm.get_delta_t():.0f} s simulated at "
        f"{1.0 / fdm.get_delta_t():.0f} Hz in {wall:.3f} s wall: "
        f"{steps * fdm.get_delta_t() / wall:.0f} simulated s per wall s, "
        f"{wall / steps * 1e6:.2f} us a step (altitude {fdm['position/h-sl-ft'] * 0.3048:.0f} m)"
    )
    print(f"jsbsim_wall_s={wall}")


if __name__ == "__main__":
    main()
