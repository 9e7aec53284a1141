"""cpg.fmu through fmpy 0.3.32: validation, simulation with an input file, state round trip,
independent instances, determinism, and bad input through the low-level API."""

import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

H = 0.001
PF = [f"{s}.{c}.{h}.pf" for s in "rl" for c in ("hip1", "hip2", "knee", "ankle") for h in ("flex", "ext")]


def test_fmpy_validate_finds_no_problem(cpg):
    assert validate_fmu(str(cpg.path)) == []
    out = subprocess.run([sys.executable, "-m", "fmpy", "validate", str(cpg.path)], capture_output=True, text=True)
    assert out.returncode == 0 and "No problems found" in out.stdout, out.stdout + out.stderr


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


def run(slave, vr, t0, n, out_vrs, inputs=None):
    """n steps of H from t0; returns the outputs after each step."""
    rows = []
    t = t0
    for _ in range(n):
        if inputs:
            names, f = inputs
            slave.setReal([vr[k] for k in names], f(t))
        slave.doStep(t, H)
        t += H
        rows.append(slave.getReal(out_vrs))
    return np.array(rows), t


def teaching(t):
    return [np.sin(2 * np.pi * 0.7 * t), 350 + 300 * np.sin(5 * t)]


INPUTS = (["mlr.rhythm", "l.toe.force"], teaching)


def test_serialized_state_at_5_s_restored_in_a_fresh_instance_reproduces_the_last_5_s(cpg):
    outs = [cpg.vr[n] for n in PF + ["rg.learned_frequency", "l.gf"]]
    a = cpg.slave("a", start_values={"rg.epsilon": 0.5})
    _, t = run(a, cpg.vr, 0.0, 5000, outs, INPUTS)
    blob = a.serializeFMUstate(a.getFMUstate())
    tail_a, _ = run(a, cpg.vr, t, 5000, outs, INPUTS)

    b = cpg.slave("b", initialize=False)
    state = b.deSerializeFMUstate(blob)
    b.setFMUstate(state)
    b.freeFMUstate(state)
    tail_b, _ = run(b, cpg.vr, t, 5000, outs, INPUTS)
    assert tail_a.tobytes() == tail_b.tobytes()


def test_two_instances_in_one_process_do_not_disturb_each_other(cpg):
    outs = [cpg.vr[n] for n in PF]
    alone = cpg.slave("alone")
    ref, _ = run(alone, cpg.vr, 0.0, 3000, outs)
    a = cpg.slave("a")
    b = cpg.slave("b", start_values={"rg.frequency": 1.7, "hip1.phase": 0.4})
    rows, t = [], 0.0
    for _ in range(3000):
        b.setReal([cpg.vr["mlr.theta"]], [5.0])
        b.doStep(t, H)
        a.doStep(t, H)
        t += H
        rows.append(a.getReal(outs))
    assert np.array(rows).tobytes() == ref.tobytes()


def test_two_runs_are_bit_identical(cpg):
    def once():
        r = simulate_fmu(str(cpg.path), stop_time=3.0, output_interval=H, start_values={"rg.epsilon": 0.5}, output=PF)
        return r.tobytes()

    assert once() == once()


# ---- bad input through the low-level API: fmi2Error (or Discard) and a message, no crash ----

def expect_error(cpg, call, *needles):
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status in (2, 3), e.value
    msg = cpg.last_message()
    for n in needles:
        assert n in msg, msg


def test_unknown_value_reference(cpg):
    s = cpg.slave()
    expect_error(cpg, lambda: s.getReal([9999]), "unknown value reference 9999")
    expect_error(cpg, lambda: s.setReal([9999], [1.0]), "unknown value reference 9999")
    expect_error(cpg, lambda: s.getBoolean([cpg.vr["mlr.alpha"]]), "mlr.alpha", "is Real, not Boolean")


def test_do_step_before_initialization(cpg):
    s = cpg.slave(initialize=False)
    expect_error(cpg, lambda: s.doStep(0.0, H), "fmi2DoStep", "initialize first")


def test_fixed_parameter_after_initialization(cpg):
    s = cpg.slave()
    expect_error(cpg, lambda: s.setReal([cpg.vr["rg.tau_m"]], [0.5]), "rg.tau_m", "fixed parameter")
    s.setReal([cpg.vr["hip1.pf.alpha"]], [6.0])  # tunable: fine


def test_zero_negative_and_misplaced_steps(cpg):
    s = cpg.slave()
    expect_error(cpg, lambda: s.doStep(0.0, 0.0), "communicationStepSize 0")
    expect_error(cpg, lambda: s.doStep(0.0, -H), "communicationStepSize -0.001")
    expect_error(cpg, lambda: s.doStep(0.5, H), "currentCommunicationPoint 0.5", "at time 0")
    s.doStep(0.0, H)  # still usable


def test_nan_and_inf_inputs_and_out_of_range_parameters(cpg):
    s = cpg.slave()
    expect_error(cpg, lambda: s.setReal([cpg.vr["trunk.pitch"]], [float("nan")]), "trunk.pitch", "not a finite number")
    expect_error(cpg, lambda: s.setReal([cpg.vr["r.heel.force"]], [float("inf")]), "r.heel.force")
    expect_error(cpg, lambda: s.setReal([cpg.vr["knee.mn.alpha"]], [50.0]), "knee.mn.alpha", "outside its range [2, 20]")
    s.doStep(0.0, H)
    assert np.isfinite(s.getReal([cpg.vr[n] for n in PF])).all()


def test_truncated_or_corrupted_serialized_state(cpg):
    s = cpg.slave()
    s.doStep(0.0, H)
    blob = bytes(s.serializeFMUstate(s.getFMUstate()))
    fresh = cpg.slave("fresh", initialize=False)
    expect_error(cpg, lambda: fresh.deSerializeFMUstate(blob[: len(blob) // 2]), "truncated or corrupted")
    bad = bytearray(blob)
    bad[len(bad) // 3] ^= 0xFF
    expect_error(cpg, lambda: fresh.deSerializeFMUstate(bytes(bad)), "checksum")
    expect_error(cpg, lambda: fresh.deSerializeFMUstate(b"garbage"), "too short")
    # the instance is untouched and still works
    fresh.setupExperiment(startTime=0.0)
    fresh.enterInitializationMode()
    fresh.exitInitializationMode()
    fresh.doStep(0.0, H)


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
