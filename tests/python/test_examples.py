"""The examples in examples/ do what they say (on the packaged FMUs and the release `gait`)."""

import importlib.util
import subprocess
import sys

import numpy as np

from conftest import FMU_DIR, GAIT, ROOT

def load_example(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_cpg_fmu_alone_in_fmpy_replays_the_coupled_run_exactly(tmp_path):
    run = tmp_path / "normal"
    subprocess.run([GAIT, "run", "normal", "--out", str(run), "--fmu-dir", str(FMU_DIR), "--quiet", "--no-plots"],
                   check=True, cwd=ROOT)
    example = load_example("cpg_open_loop")
    names, replayed, recorded, t = example.replay(FMU_DIR / "cpg.fmu", run, ROOT / "params/cpg/walk-freeze.ssv")
    assert len(t) == 6000 and len(names) > 100
    assert "r.hip1.flex.excitation" in names and "rg.learned_frequency" in names
    # open loop on the recorded body, the controller does exactly what it did in the loop
    assert np.array_equal(replayed, recorded)
    # and the comparison can tell: the seed's default values drive another controller
    _, default, _, _ = example.replay(FMU_DIR / "cpg.fmu", run)
    assert np.abs(default - recorded).max() > 0.1


def test_the_packed_normal_gait_runs_in_fmpy_and_its_speed_is_plotted(tmp_path):
    ssp = tmp_path / "normal.ssp"
    subprocess.run([GAIT, "pack", "normal", "--out", str(ssp), "--fmu-dir", str(FMU_DIR)], check=True, cwd=ROOT)
    png = tmp_path / "speed.png"
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "run_packed_ssp.py"), str(ssp), "--stop", "3",
                          "--plot", str(png)], check=True, capture_output=True, text=True).stdout
    # the gait gets going: over 1–3 s the pelvis moves forward at walking speed
    mean = float(out.split("s: ")[1].split(" m/s")[0])
    assert 0.6 < mean < 1.4, out
    assert png.stat().st_size > 10_000
