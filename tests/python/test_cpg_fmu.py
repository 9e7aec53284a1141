"""cpg.fmu specifics through fmpy 0.3.32: `fmpy simulate` with an input file and the freezing
window, debug-logging categories, out-of-range parameters. The checks every FMU passes are in
test_fmi_conformance.py."""

import subprocess
import sys

import numpy as np
import pytest

from test_fmi_conformance import H, expect_error

def test_fmpy_simulate_runs_10_s_with_an_input_file(cpg, tmp_path):
    # θMLR = 5 on [3, 7): a step is two rows at the same time (fmpy interpolates linearly otherwise)
    t = np.concatenate([np.arange(0, 3, 0.1), [3, 3], np.arange(3.1, 7, 0.1), [7, 7], np.arange(7.1, 10.01, 0.1)])
    theta = np.where((t >= 3) & (t < 7), 5.0, 0.0)
    theta[np.flatnonzero(t == 3)[0]] = 0.0  # 0 up to 3 s, then 5
    theta[np.flatnonzero(t == 7)[0]] = 5.0  # 5 up to 7 s, then 0
    heel = 300 + 200 * np.sin(t)
    inputs = tmp_path / "inputs.csv"
    np.savetxt(inputs, np.column_stack([t, theta, heel]), delimiter=",", header='"time","mlr.theta","r.heel.force"', comments="")
    result = tmp_path / "result.csv"
    out = subprocess.run(
        [sys.executable, "-m", "fmpy", "simulate", str(cpg.path), "--stop-time", "10",
         "--output-interval", str(H), "--input-file", str(inputs), "--output-file", str(result),
         "--output-variables", "r.hip1.flex.pf", "r.gb", "r.ankle.ext.excitation"],
        capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    data = np.genfromtxt(result, delimiter=",", names=True)
    assert len(data) == 10001 and data["time"][-1] == pytest.approx(10.0)
    frozen = (data["time"] > 3.1) & (data["time"] < 6.9)
    assert data["rhip1flexpf"][frozen].max() < 0.01
    assert data["rhip1flexpf"][data["time"] > 7.5].max() > 0.5
    assert 0.0 < data["rgb"].min() < data["rgb"].max() < 1.0


def test_debug_logging_categories_filter_the_messages(cpg):
    quiet = cpg.slave("quiet")
    quiet.doStep(0.0, H)
    assert not any("initialized" in m for _, _, m in cpg.messages)
    loud = cpg.slave("loud", initialize=False, logging_on=True)
    loud.setDebugLogging(True, ["logEvents"])
    loud.setupExperiment(startTime=0.0)
    loud.enterInitializationMode()
    loud.exitInitializationMode()
    events = [(c, m) for _, c, m in cpg.messages if c == "logEvents"]
    assert any("RG limit cycle: period" in m for _, m in events), events
    assert any("initialized at t = 0" in m for _, m in events), events
    expect_error(cpg, lambda: loud.setDebugLogging(True, ["logEverything"]), "unknown log category \"logEverything\"")


def test_out_of_range_parameter_is_refused(cpg):
    s = cpg.slave()
    expect_error(cpg, lambda: s.setReal([cpg.vr["knee.mn.alpha"]], [50.0]), "knee.mn.alpha", "outside its range [2, 20]")
    s.setReal([cpg.vr["hip1.pf.alpha"]], [6.0])  # tunable and in range: fine
