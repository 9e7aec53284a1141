"""cpg3.fmu, the controller as an FMI 3.0 Co-Simulation FMU (the same library as cpg.fmu beside
an FMI 3.0 model description), in fmpy 0.3.32: valid, equal to cpg.fmu step for step, its state
serialized and restored, bad calls refused with a logged reason."""

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave, fmi3LogMessageCallback
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import fmu_path, ROOT

H = 0.001
PARAMS = ROOT / "params" / "cpg" / "walk-freeze.ssv"


def fmi3_slave(tmp_path, messages, name="cpg3"):
    path = fmu_path("cpg3")
    md = read_model_description(str(path))
    slave = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(path), unzipdir=str(tmp_path / name)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)

    def log(env, status, category, message):
        messages.append(message.decode())

    slave.instantiate(logMessage=log)
    return md, slave


def fmi2_slave(tmp_path):
    path = fmu_path("cpg")
    md = read_model_description(str(path))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path), unzipdir=str(tmp_path / "cpg2")),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cpg2")
    slave.instantiate()
    return md, slave


def test_fmpy_validates_the_fmi3_controller():
    assert validate_fmu(str(fmu_path("cpg3"))) == []
    md = read_model_description(str(fmu_path("cpg3")))
    assert md.fmiVersion == "3.0" and md.coSimulation is not None


def test_cpg3_equals_cpg_step_for_step_and_restores_its_state(tmp_path):
    from fmpy.ssp.ssd import read_ssv
    messages = []
    md3, s3 = fmi3_slave(tmp_path, messages)
    md2, s2 = fmi2_slave(tmp_path)
    v3 = {v.name: v for v in md3.modelVariables}
    v2 = {v.name: v for v in md2.modelVariables}
    # the same names, types and references
    assert {n: (v.valueReference, v.causality) for n, v in v2.items()} == \
        {n: (v.valueReference, v.causality) for n, v in v3.items() if n != "time"}
    s3.enterInitializationMode(startTime=0.0)
    s2.setupExperiment(startTime=0.0)
    s2.enterInitializationMode()
    # the walking set: Reals and the reflex layer's Boolean switch
    for p in read_ssv(str(PARAMS)).parameters:
        var = v2[p.name]
        if var.type == "Boolean":
            s3.setBoolean([var.valueReference], [float(p.value) != 0])
            s2.setBoolean([var.valueReference], [float(p.value) != 0])
        else:
            s3.setFloat64([var.valueReference], [float(p.value)])
            s2.setReal([var.valueReference], [float(p.value)])
    s3.exitInitializationMode()
    s2.exitInitializationMode()
    inputs = [v.valueReference for v in md2.modelVariables if v.causality == "input" and v.type == "Real"]
    outputs = [v.valueReference for v in md2.modelVariables if v.causality == "output" and v.type == "Real"]
    rng = np.random.default_rng(7)
    t, worst, saved, at_save = 0.0, 0.0, None, None
    for k in range(3000):
        # body-like inputs: forces, lengths and angles around a gait's values
        u = list(300 + 300 * np.sin(6 * t + np.arange(len(inputs))) * rng.uniform(0.9, 1.0))
        s3.setFloat64(inputs, u)
        s2.setReal(inputs, u)
        s3.doStep(t, H)
        s2.doStep(t, H)
        t += H
        a, b = np.array(s3.getFloat64(outputs)), np.array(s2.getReal(outputs))
        worst = max(worst, np.abs(a - b).max())
        if k == 1000:
            saved, at_save = s3.serializeFMUState(s3.getFMUState()), (t, a)
    assert worst <= 1e-12
    assert np.ptp(np.array(s3.getFloat64(outputs))) > 0.1  # it did something
    # a serialized FMI 3.0 state restored in the same instance gives the saved outputs back
    state = s3.deserializeFMUState(saved)
    s3.setFMUState(state)
    assert np.array_equal(np.array(s3.getFloat64(outputs)), at_save[1])
    # a bad call is refused with a reason, and the instance stays usable
    with pytest.raises(Exception):
        s3.getFloat64([99999])
    assert any("unknown value reference 99999" in m for m in messages), messages
    with pytest.raises(Exception):
        s3.getInt8([outputs[0]])
    assert any("is not a Int8" in m for m in messages), messages
    # the messages name the FMI 3.0 functions the importer called
    with pytest.raises(Exception):
        s3.doStep(at_save[0] + 1.0, H)
    assert any("fmi3DoStep: step starts at currentCommunicationPoint" in m for m in messages), messages
    fixed = next(v for v in md3.modelVariables if v.causality == "parameter" and v.variability == "fixed")
    with pytest.raises(Exception):
        s3.setFloat64([fixed.valueReference], [1.0])
    assert any("settable only before fmi3ExitInitializationMode" in m for m in messages), messages
    s3.doStep(at_save[0], H)
    s3.terminate()
    s3.freeInstance()
    s2.terminate()
    s2.freeInstance()


def test_a_wrong_instantiation_token_is_refused_with_a_reason(tmp_path):
    path = fmu_path("cpg3")
    md = read_model_description(str(path))
    messages = []
    slave = FMU3Slave(guid="{not-this-fmu}", unzipDirectory=extract(str(path), unzipdir=str(tmp_path / "x")),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="x")
    with pytest.raises(Exception):
        slave.instantiate(logMessage=lambda env, status, category, message: messages.append(message.decode()))
    assert any("instantiationToken" in m for m in messages), messages
