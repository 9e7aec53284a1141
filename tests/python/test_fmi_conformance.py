"""What every FMU of the project must do in fmpy 0.3.32: validate, run, restore a serialized
state bit-exactly in a fresh instance, keep instances apart, repeat itself bit-exactly, and
answer bad calls with fmi2Error (or fmi2Discard) and a logged reason instead of crashing."""

import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

H = 0.001

# per FMU: an input with a value to drive it, a fixed parameter, a tunable-or-input Real, outputs
SPEC = {
    "cpg": dict(input="r.heel.force", drive=lambda t: 350 + 300 * np.sin(5 * t), fixed="rg.tau_m",
                outputs=["r.hip1.flex.pf", "l.ankle.ext.excitation", "rg.learned_frequency"], steps=5000),
    "body": dict(input="muscle.soleus_r.excitation", drive=lambda t: 0.5 + 0.4 * np.sin(9 * t),
                 fixed="harness.stiffness", outputs=["pelvis.ty", "joint.ankle_r.angle", "muscle.soleus_r.force",
                                                     "foot_r.toe.force"], steps=500),
}


def spec(fmu):
    return SPEC[fmu.md.coSimulation.modelIdentifier]


def run(fmu, slave, t0, n):
    s = spec(fmu)
    vr_in = fmu.vr[s["input"]]
    outs = [fmu.vr[o] for o in s["outputs"]]
    rows, t = [], t0
    for _ in range(n):
        slave.setReal([vr_in], [float(s["drive"](t))])
        slave.doStep(t, H)
        t += H
        rows.append(slave.getReal(outs))
    return np.array(rows), t


def test_fmpy_validate_finds_no_problem(any_fmu):
    assert validate_fmu(str(any_fmu.path)) == []
    out = subprocess.run([sys.executable, "-m", "fmpy", "validate", str(any_fmu.path)], capture_output=True, text=True)
    assert out.returncode == 0 and "No problems found" in out.stdout, out.stdout + out.stderr


def test_fmpy_simulate_runs(any_fmu):
    r = simulate_fmu(str(any_fmu.path), stop_time=0.5, output_interval=H, output=spec(any_fmu)["outputs"])
    assert len(r) == 501 and all(np.isfinite(r[o]).all() for o in spec(any_fmu)["outputs"])


def test_serialized_state_restored_in_a_fresh_instance_continues_bit_exactly(any_fmu):
    n = spec(any_fmu)["steps"]
    a = any_fmu.slave("a")
    _, t = run(any_fmu, a, 0.0, n)
    blob = a.serializeFMUstate(a.getFMUstate())
    tail_a, _ = run(any_fmu, a, t, n)
    b = any_fmu.slave("b", initialize=False)
    state = b.deSerializeFMUstate(blob)
    b.setFMUstate(state)
    b.freeFMUstate(state)
    tail_b, _ = run(any_fmu, b, t, n)
    assert tail_a.tobytes() == tail_b.tobytes()


def test_two_instances_in_one_process_do_not_disturb_each_other(any_fmu):
    n = spec(any_fmu)["steps"] // 2
    ref, _ = run(any_fmu, any_fmu.slave("alone"), 0.0, n)
    a = any_fmu.slave("a")
    b = any_fmu.slave("b")
    s = spec(any_fmu)
    rows, t = [], 0.0
    for _ in range(n):
        b.setReal([any_fmu.vr[s["input"]]], [0.0])
        b.doStep(t, H)
        a.setReal([any_fmu.vr[s["input"]]], [float(s["drive"](t))])
        a.doStep(t, H)
        t += H
        rows.append(a.getReal([any_fmu.vr[o] for o in s["outputs"]]))
    assert np.array(rows).tobytes() == ref.tobytes()


def test_two_runs_are_bit_identical(any_fmu):
    def once():
        return simulate_fmu(str(any_fmu.path), stop_time=0.3, output_interval=H, output=spec(any_fmu)["outputs"]).tobytes()

    assert once() == once()


def expect_error(fmu, call, *needles):
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status in (2, 3), e.value
    msg = fmu.last_message()
    for n in needles:
        assert n in msg, msg


def test_unknown_value_reference(any_fmu):
    s = any_fmu.slave()
    expect_error(any_fmu, lambda: s.getReal([99999]), "unknown value reference 99999")
    expect_error(any_fmu, lambda: s.setReal([99999], [1.0]), "unknown value reference 99999")


def test_do_step_before_initialization(any_fmu):
    s = any_fmu.slave(initialize=False)
    expect_error(any_fmu, lambda: s.doStep(0.0, H), "fmi2DoStep", "initialize first")


def test_fixed_parameter_after_initialization(any_fmu):
    s = any_fmu.slave()
    name = spec(any_fmu)["fixed"]
    expect_error(any_fmu, lambda: s.setReal([any_fmu.vr[name]], [1.0]), name, "fixed parameter")


def test_zero_negative_and_misplaced_steps(any_fmu):
    s = any_fmu.slave()
    expect_error(any_fmu, lambda: s.doStep(0.0, 0.0), "communicationStepSize 0")
    expect_error(any_fmu, lambda: s.doStep(0.0, -H), "communicationStepSize -0.001")
    expect_error(any_fmu, lambda: s.doStep(0.5, H), "currentCommunicationPoint 0.5", "at time 0")
    s.doStep(0.0, H)  # still usable


def test_nan_and_infinite_inputs(any_fmu):
    s = any_fmu.slave()
    name = spec(any_fmu)["input"]
    expect_error(any_fmu, lambda: s.setReal([any_fmu.vr[name]], [float("nan")]), name, "not a finite number")
    expect_error(any_fmu, lambda: s.setReal([any_fmu.vr[name]], [float("inf")]), name)
    s.doStep(0.0, H)
    assert np.isfinite(s.getReal([any_fmu.vr[o] for o in spec(any_fmu)["outputs"]])).all()


def test_truncated_or_corrupted_serialized_state(any_fmu):
    s = any_fmu.slave()
    s.doStep(0.0, H)
    blob = bytes(s.serializeFMUstate(s.getFMUstate()))
    fresh = any_fmu.slave("fresh", initialize=False)
    expect_error(any_fmu, lambda: fresh.deSerializeFMUstate(blob[: len(blob) // 2]), "truncated or corrupted")
    bad = bytearray(blob)
    bad[len(bad) // 3] ^= 0xFF
    expect_error(any_fmu, lambda: fresh.deSerializeFMUstate(bytes(bad)), "checksum")
    expect_error(any_fmu, lambda: fresh.deSerializeFMUstate(b"garbage"), "too short")
    fresh.setupExperiment(startTime=0.0)
    fresh.enterInitializationMode()
    fresh.exitInitializationMode()
    fresh.doStep(0.0, H)
