"""Run a scenario packed by `gait pack` in fmpy and plot the pelvis' forward speed: the
experiment as one file that another SSP tool runs, without this project installed.

    target/release/gait pack normal --out out/normal.ssp
    python examples/run_packed_ssp.py out/normal.ssp --stop 6 --plot out/normal_ssp_speed.png

fmpy's `simulate_ssp` steps every component from the same start values (Jacobi, connected
inputs at 0 before the first step); the scenario's parameter sets and schedules travel inside
the archive. Prints the mean speed over the last two thirds of the run.
"""

import argparse
import sys

import numpy as np
from fmpy.ssp.simulation import simulate_ssp


def pelvis_speed(ssp, stop, step=0.001):
    """(time, forward speed of the pelvis in m/s) of the packed scenario run by fmpy."""
    result = simulate_ssp(str(ssp), stop_time=stop, step_size=step)
    return result["time"], result["body.pelvis.vx"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("ssp", help="an archive `gait pack SCENARIO` wrote")
    ap.add_argument("--stop", type=float, default=6.0, help="simulated seconds")
    ap.add_argument("--plot", help="draw the speed and its 1-s moving average into this PNG")
    a = ap.parse_args()
    t, v = pelvis_speed(a.ssp, a.stop)
    late = t >= a.stop / 3
    print(f"{a.ssp}: mean forward speed over {a.stop / 3:.1f}–{a.stop:.1f} s: {v[late].mean():.3f} m/s")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        window = max(1, int(round(1.0 / (t[1] - t[0]))))
        average = np.convolve(v, np.ones(window) / window, mode="valid")
        fig, ax = plt.subplots(figsize=(9, 3.5))
        ax.plot(t, v, lw=0.8, label="pelvis forward speed")
        ax.plot(t[window - 1:], average, lw=2, label="1 s moving average")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("m/s")
        ax.set_title(f"{a.ssp} in fmpy.ssp.simulate_ssp")
        ax.legend(loc="lower right")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=100)
        print(a.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
