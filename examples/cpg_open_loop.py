"""Drive cpg.fmu alone, in fmpy, with body signals recorded by a `gait run`: the controller FMU
as another simulator would import it, fed open loop from a body it does not own.

    python examples/cpg_open_loop.py target/fmu/cpg.fmu out/normal --params params/cpg/walk-freeze.ssv

Every cpg input that the system structure connects to a body output is set, at each 1 ms step,
from that output's column of the run's signals.csv; the cpg's outputs are compared with the ones
the coupled run recorded. With the run's own parameter set the replay is exact: the coupled run
(Gauss–Seidel, controller first) handed the controller exactly these values. Prints the largest
deviation and, with --plot, draws the right hip's rhythm generator and excitations.
"""

import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import read_ssv

ROOT = pathlib.Path(__file__).resolve().parents[1]
SSD_NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}


def connections_into(component, ssd):
    """(source `component.variable`, input name) of every connection ending at `component`."""
    root = ET.parse(ssd).getroot()
    return [(f"{c.get('startElement')}.{c.get('startConnector')}", c.get("endConnector"))
            for c in root.iterfind(".//ssd:Connection", SSD_NS) if c.get("endElement") == component]


def set_value(slave, variable, value):
    """Set a variable by its FMI type (a parameter set may write a Boolean as 1/0)."""
    vr = [variable.valueReference]
    if variable.type == "Real":
        slave.setReal(vr, [float(value)])
    elif variable.type in ("Integer", "Enumeration"):
        slave.setInteger(vr, [int(float(value))])
    elif variable.type == "Boolean":
        slave.setBoolean(vr, [str(value).lower() in ("true", "1", "1.0")])
    else:
        raise ValueError(f"{variable.name}: cannot set a {variable.type}")


def replay(cpg_fmu, run_folder, params=None, ssd=ROOT / "system" / "SystemStructure.ssd", values=()):
    """Run cpg.fmu on the recorded body signals; returns (names, replayed, recorded) with one row
    per step after the first (the outputs at t_1 … t_n)."""
    signals = np.genfromtxt(pathlib.Path(run_folder) / "signals.csv", delimiter=",", names=True, deletechars="")
    time = signals["time"]
    md = read_model_description(str(cpg_fmu))
    variables = {v.name: v for v in md.modelVariables}
    wires = connections_into("cpg", ssd)
    missing = [source for source, _ in wires if source not in signals.dtype.names]
    if missing:
        raise SystemExit(f"{run_folder}/signals.csv lacks the body outputs {missing[:3]}…")
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"
               and f"cpg.{v.name}" in signals.dtype.names]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(cpg_fmu)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cpg")
    slave.instantiate()
    slave.setupExperiment(startTime=float(time[0]))
    if params is not None:
        for p in read_ssv(str(params)).parameters:
            set_value(slave, variables[p.name], p.value)
    for name, value in values:
        set_value(slave, variables[name], value)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    input_vrs = [variables[name].valueReference for _, name in wires]
    output_vrs = [variables[name].valueReference for name in outputs]
    # the master's grid: t_k = t_0 + k·h exactly (differences of the written times are off by ulps)
    t0, h = float(time[0]), float(np.round(time[1] - time[0], 12))
    replayed = []
    for k in range(len(time) - 1):
        slave.setReal(input_vrs, [float(signals[source][k]) for source, _ in wires])
        slave.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
        replayed.append(slave.getReal(output_vrs))
    slave.terminate()
    slave.freeInstance()
    recorded = np.column_stack([signals[f"cpg.{name}"][1:] for name in outputs])
    return outputs, np.array(replayed), recorded, time[1:]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cpg_fmu")
    ap.add_argument("run_folder", help="a folder `gait run` wrote")
    ap.add_argument("--params", help="the run's cpg parameter set (.ssv)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a cpg value the run's scenario set on top of the parameter set")
    ap.add_argument("--system", default=str(ROOT / "system" / "SystemStructure.ssd"))
    ap.add_argument("--plot", help="draw the right hip's signals into this PNG")
    a = ap.parse_args()
    values = [tuple(s.split("=", 1)) for s in a.set]
    names, replayed, recorded, t = replay(a.cpg_fmu, a.run_folder, a.params, a.system, values)
    deviation = np.abs(replayed - recorded).max(axis=0)
    worst = int(np.argmax(deviation))
    print(f"{len(t)} steps, {len(names)} outputs: largest deviation from the coupled run "
          f"{deviation[worst]:.3g} ({names[worst]})")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 1, sharex=True, figsize=(9, 5))
        for name in ("r.hip1.flex.rg", "r.hip1.ext.rg"):
            ax[0].plot(t, replayed[:, names.index(name)], label=name)
        for name in ("r.hip1.flex.excitation", "r.hip1.ext.excitation"):
            ax[1].plot(t, replayed[:, names.index(name)], label=name)
        ax[0].set_ylabel("rhythm generator")
        ax[1].set_ylabel("excitation")
        ax[1].set_xlabel("time (s)")
        for x in ax:
            x.legend(loc="upper right")
        fig.suptitle("cpg.fmu in fmpy, driven by a recorded body")
        fig.savefig(a.plot, dpi=100)
        print(a.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
