"""Open-loop run of cpg.fmu in fmpy (the main job until body.fmu and the orchestrator exist).

12 s without a body: no sensory input, θMLR = 5 from 3 s to 7 s (the seed's freezing window).
Writes the right leg's RG, PF and MN signals as CSV and a PNG plot in the spirit of the seed's
Fig. 5. Usage: python tools/open_loop.py <cpg.fmu> <output folder>
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402

CPGS = ("hip1", "hip2", "knee", "ankle")
LAYERS = ("rg", "pf", "mn")
FREEZE = (3.0, 7.0)


def main(fmu, out):
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    # every input at its start value, θMLR stepping (a step is two rows at one time)
    inputs = [v for v in read_model_description(str(fmu)).modelVariables if v.causality == "input"]
    t_in = np.array([0.0, FREEZE[0], FREEZE[0], FREEZE[1], FREEZE[1], 12.0])
    signal = np.zeros(len(t_in), dtype=[("time", float)] + [(v.name, float) for v in inputs])
    signal["time"] = t_in
    for v in inputs:
        signal[v.name] = float(v.start)
    signal["mlr.theta"] = [0.0, 0.0, 5.0, 5.0, 0.0, 0.0]
    names = [f"r.{c}.{h}.{layer}" for c in CPGS for h in ("flex", "ext") for layer in LAYERS]
    print(f"simulating {fmu} open loop for 12 s (θMLR = 5 on [3, 7] s) ...")
    r = simulate_fmu(str(fmu), stop_time=12.0, output_interval=0.001, input=signal, output=names + ["rg.learned_frequency"])
    csv = out / "cpg_open_loop.csv"
    header = ",".join(r.dtype.names)
    np.savetxt(csv, np.column_stack([r[n] for n in r.dtype.names]), delimiter=",", header=header, comments="")

    fig, axes = plt.subplots(len(CPGS), len(LAYERS), figsize=(14, 9), sharex=True)
    for i, c in enumerate(CPGS):
        for j, layer in enumerate(LAYERS):
            ax = axes[i, j]
            ax.axvspan(*FREEZE, color="0.85", label="θMLR = 5" if (i, j) == (0, 0) else None)
            ax.plot(r["time"], r[f"r.{c}.flex.{layer}"], color="tab:red", lw=1, label="flex")
            ax.plot(r["time"], r[f"r.{c}.ext.{layer}"], color="tab:blue", lw=1, label="ext")
            if i == 0:
                ax.set_title({"rg": "RG (membrane potential V)", "pf": "PF", "mn": "MN"}[layer])
            if j == 0:
                ax.set_ylabel(f"right {c}")
            if i == len(CPGS) - 1:
                ax.set_xlabel("time (s)")
    axes[0, 0].legend(loc="upper right", fontsize=8)
    fig.suptitle(f"cpg.fmu open loop, right leg (RG at {r['rg.learned_frequency'][-1]:.2f} Hz; no body: sensory inputs at 0)")
    fig.tight_layout()
    png = out / "cpg_open_loop_right_leg.png"
    fig.savefig(png, dpi=110)
    print(f"wrote {csv}\nwrote {png}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: open_loop.py <cpg.fmu> <output folder>")
    main(sys.argv[1], sys.argv[2])
