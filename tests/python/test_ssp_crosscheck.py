"""Two masters on one wiring: the orchestrator in Jacobi mode and fmpy.ssp.simulate_ssp on the
same gait.ssp give the same trajectories (2 s of the real coupled system)."""

import subprocess

import numpy as np
from fmpy.ssp.simulation import simulate_ssp

from conftest import FMU_DIR, GAIT, ROOT, compare_with_fmpy

def test_orchestrator_jacobi_equals_fmpy_simulate_ssp(tmp_path):
    ssp = tmp_path / "gait.ssp"
    subprocess.run([GAIT, "pack", "--out", str(ssp), "--fmu-dir", str(FMU_DIR),
                    "--system", str(ROOT / "system/SystemStructure.ssd")], check=True)
    scenario = tmp_path / "crosscheck.toml"
    scenario.write_text('name = "crosscheck"\nduration = 2.0\nstep = 0.001\nscheme = "jacobi"\n')
    out = tmp_path / "run"
    subprocess.run([GAIT, "run", str(scenario), "--out", str(out), "--fmu-dir", str(FMU_DIR), "--quiet",
                    "--system", str(ROOT / "system/SystemStructure.ssd"), "--zero-initial-inputs"], check=True)
    ours = np.genfromtxt(out / "signals.csv", delimiter=",", names=True, deletechars="")
    theirs = simulate_ssp(str(ssp), stop_time=2.0, step_size=0.001)
    n = 2000
    checked = compare_with_fmpy(theirs, ours, n)
    # every output with a connection: 16 group excitations and 2 of BFSH; 16 fiber velocities, 4 foot
    # forces, tilt, and the reflex sensors (10 forces, 6 fiber lengths, 4 knee and 4 hip signals,
    # tilt rate, speed; centre of mass and 2 ankles)
    assert checked == 16 + 2 + 16 + 4 + 1 + 26 + 3
    assert np.ptp(ours["body.pelvis.ty"][: n + 1]) > 1e-3  # the system moved
