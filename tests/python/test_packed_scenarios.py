"""A scenario packed by `gait pack SCENARIO` runs unchanged in fmpy.ssp.simulate_ssp (the same
gait as the orchestrator's run of the scenario under fmpy's scheme: Jacobi, connected inputs
starting at 0) and in libcosim (libcosimpy, its own fixed-step master): the experiment's outcome
in both (normal walks; freezing stops and walks again)."""

import subprocess
import zipfile

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, GAIT, ROOT, compare_with_fmpy

RECORD = ["--record", "body.pelvis.tx", "--record", "body.pelvis.ty"]


def pack(scenario, tmp_path):
    ssp = tmp_path / f"{scenario}.ssp"
    subprocess.run([GAIT, "pack", scenario, "--out", str(ssp), "--fmu-dir", str(FMU_DIR), *RECORD],
                   check=True, cwd=ROOT)
    return ssp


def ours(scenario, tmp_path):
    out = tmp_path / f"{scenario}-run"
    subprocess.run([GAIT, "run", scenario, "--out", str(out), "--fmu-dir", str(FMU_DIR), "--quiet", "--no-plots",
                    "--scheme", "jacobi", "--zero-initial-inputs"], check=True, cwd=ROOT)
    return np.genfromtxt(out / "signals.csv", delimiter=",", names=True, deletechars="")


def speed(result, t0, t1):
    t, x = result["time"], result["body.pelvis.tx"]
    window = (t >= t0) & (t < t1)
    return (x[window][-1] - x[window][0]) / (t[window][-1] - t[window][0])


@pytest.mark.parametrize("scenario, stop", [("normal", 6.0), ("freezing", 12.0)])
def test_a_packed_scenario_runs_unchanged_in_fmpy(scenario, stop, tmp_path):
    ssp = pack(scenario, tmp_path)
    with zipfile.ZipFile(ssp) as z:
        z.extractall(tmp_path / "unpacked")
    for fmu in (tmp_path / "unpacked" / "resources").glob("*.fmu"):
        assert validate_fmu(str(fmu)) == [], fmu.name
    theirs = simulate_ssp(str(ssp), stop_time=stop, step_size=0.001)
    steps = int(round(stop / 0.001))
    # every connected output and the two recorded pelvis coordinates equal the orchestrator's
    # (which applies the schedules itself: it has no schedule.y1)
    assert compare_with_fmpy(theirs, ours(scenario, tmp_path), steps) == 16 + 2 + 16 + 4 + 1 + 26 + 3 + 2
    assert theirs["body.pelvis.ty"].min() > 0.75, "fell"
    if scenario == "normal":
        assert 0.8 <= speed(theirs, 2.0, 6.0) <= 1.4
    else:
        assert theirs["cpg.mlr.theta"][(theirs["time"] > 3.01) & (theirs["time"] < 6.99)].min() == 5.0
        assert abs(speed(theirs, 5.0, 7.0)) < 0.1
        assert speed(theirs, 9.0, 12.0) >= 0.7


def libcosim_pelvis(ssp, times):
    """Pelvis x and height at `times` (s), run by libcosim from the archive alone."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    execution = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=1_000_000)  # 1 ms in ns
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    body = execution.slave_index_from_instance_name("body")
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(body)}
    out = []
    for t in times:
        execution.simulate_until(target_time=int(round(t * 1e9)))
        out.append(observer.last_real_values(slave_index=body, variable_references=[refs["pelvis.tx"], refs["pelvis.ty"]]))
    return np.array(out)


# `freezing-seed`, not `freezing`: the freeze that stands restarts only marginally, and under
# libcosim's own master it stops and stands but falls after stepping off (docs/standing-freeze.md)
@pytest.mark.parametrize("scenario", ["normal", "freezing-seed"])
def test_a_packed_scenario_runs_unchanged_in_libcosim(scenario, tmp_path):
    ssp = pack(scenario, tmp_path)
    if scenario == "normal":
        x = libcosim_pelvis(ssp, [2.0, 6.0])
        assert x[:, 1].min() > 0.75, "fell"
        assert 0.8 <= (x[1, 0] - x[0, 0]) / 4.0 <= 1.4
    else:
        x = libcosim_pelvis(ssp, [3.0, 5.0, 7.0, 9.0, 12.0])
        assert x[:, 1].min() > 0.75, "fell"
        assert abs(x[2, 0] - x[1, 0]) / 2.0 < 0.1  # stopped over 5–7 s
        assert (x[4, 0] - x[3, 0]) / 3.0 >= 0.7  # walks again over 9–12 s


def test_fmutool_finds_every_fmu_and_every_packed_copy_compliant(tmp_path):
    """fmutool (FMU Manipulation Toolbox 2.0) checks conformity and semantics of the FMI 2.0 and
    3.0 FMUs and of the copies a packed scenario carries (their edited start values)."""
    import sys
    import pathlib
    fmutool = pathlib.Path(sys.executable).with_name("fmutool")
    ssp = pack("freezing", tmp_path)
    with zipfile.ZipFile(ssp) as z:
        z.extractall(tmp_path / "unpacked")
    fmus = sorted(FMU_DIR.glob("*.fmu")) + sorted((tmp_path / "unpacked" / "resources").glob("*.fmu"))
    assert {"cpg.fmu", "cpg3.fmu", "body.fmu", "schedule.fmu"} <= {f.name for f in fmus}
    for fmu in fmus:
        out = subprocess.run([str(fmutool), "-input", str(fmu), "-check"], capture_output=True, text=True)
        text = out.stdout + out.stderr
        version = "3.0" if fmu.name.endswith("3.fmu") else "2.0"
        assert f"seems to be compliant with FMI-{version}" in text, (fmu, text)
        assert "No semantic error" in text, (fmu, text)
