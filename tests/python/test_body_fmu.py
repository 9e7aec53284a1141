"""body.fmu specifics through fmpy 0.3.32: refused excitations, a pose through the floor."""

import pytest
from fmpy.fmi1 import FMICallException

from test_fmi_conformance import H, expect_error


def test_excitations_outside_zero_one_are_refused_by_name(body):
    s = body.slave()
    for bad in (-0.2, 1.5, float("nan")):
        expect_error(body, lambda: s.setReal([body.vr["muscle.vaslat_l.excitation"]], [bad]), "muscle.vaslat_l.excitation")
    s.doStep(0.0, H)


def test_feet_through_the_floor_fail_initialization_with_the_depth(body):
    s = body.slave(initialize=False)
    s.setupExperiment(startTime=0.0)
    s.setBoolean([body.vr["init.on_ground"]], [False])
    s.setReal([body.vr["init.pelvis_ty"]], [0.85])
    s.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    assert "through the floor" in body.last_message()
