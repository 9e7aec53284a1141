"""Benchmark: cost of one 1 ms DoStep of cpg.fmu through fmpy's low-level API (prints numbers)."""

import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def main(path):
    md = read_model_description(path)
    unzipped = extract(path)
    inputs = [v.valueReference for v in md.modelVariables if v.causality == "input"]
    excitations = [v.valueReference for v in md.modelVariables if v.name.endswith(".excitation")]
    for label, traffic in (("DoStep only", False), ("DoStep + set 27 inputs + get 16 excitations", True)):
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="cpg", instanceName="bench")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        n = 20000
        values = [1.0] + [0.1] * (len(inputs) - 1)
        start = time.perf_counter()
        t = 0.0
        for _ in range(n):
            if traffic:
                s.setReal(inputs, values)
            s.doStep(t, 0.001)
            if traffic:
                s.getReal(excitations)
            t += 0.001
        elapsed = time.perf_counter() - start
        print(f"cpg.fmu via fmpy, {label}: {elapsed / n * 1e6:.2f} µs per 1 ms step ({n} steps)")
        s.terminate()
        s.freeInstance()


if __name__ == "__main__":
    main(sys.argv[1])
