"""counter.fmu, the master's test FMU with Integer and Boolean ports, as fmpy 0.3.32 sees it:
valid, and its Integer and Boolean outputs what its model says."""

from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import fmu_path


def test_fmpy_validates_the_counter():
    assert validate_fmu(str(fmu_path("counter"))) == []


def test_its_integer_and_boolean_outputs_count_in_fmpy():
    r = simulate_fmu(str(fmu_path("counter")), start_time=0.0, stop_time=1.0, output_interval=0.125,
                     start_values={"start_count": 3, "increment": 2, "level": 4.0},
                     output=["count", "odd", "total"])
    assert list(r["count"]) == [3 + 2 * k for k in range(9)]
    assert list(r["odd"]) == [True] * 9
    assert abs(r["total"][-1] - 4.0) < 1e-12
