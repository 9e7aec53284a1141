"""The committed .ssv parameter sets are valid SSP 1.0 for fmpy and drive cpg.fmu."""

import numpy as np
from fmpy import simulate_fmu
from fmpy.ssp.ssd import read_ssv

from conftest import ROOT


def number(x):
    """An SSV or model-description value as a float (Booleans as 0/1)."""
    s = str(x).lower()
    return {"true": 1.0, "false": 0.0}[s] if s in ("true", "false") else float(x)


def values(path):
    return {p.name: number(p.value) for p in read_ssv(str(path), validate=True).parameters}


def test_default_set_is_valid_ssp_and_equals_the_start_values(cpg):
    default = values(ROOT / "params/cpg/default.ssv")
    starts = {v.name: number(v.start) for v in cpg.md.modelVariables if v.causality == "parameter"}
    assert default == starts


def test_learning_set_makes_the_rhythm_follow_a_teaching_signal(cpg):
    learning = values(ROOT / "params/cpg/hebbian-learning.ssv")
    t = np.arange(0, 60.001, 0.01)
    signal = np.array(list(zip(t, np.sin(2 * np.pi * 0.7 * t))), dtype=[("time", float), ("mlr.rhythm", float)])
    r = simulate_fmu(str(cpg.path), stop_time=60, output_interval=0.01, start_values=learning, input=signal,
                     output=["rg.learned_frequency"])
    assert abs(r["rg.learned_frequency"][-1] / 0.7 - 1) < 0.02
