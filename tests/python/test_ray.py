"""`gait optimize --ray`: a search on a local Ray cluster (a head on 127.0.0.1 with two worker
processes) gives the local search's checkpoint and best.ssv byte for byte, also when a worker
is killed during a generation, and a search resumes across executors."""

import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import FMU_DIR, GAIT, ROOT, local_ray_head

SEARCH = ["optimize", "normal", "--population", "4", "--params", "cpg.ankle.w_m,cpg.knee.w_m",
          "--fmu-dir", str(FMU_DIR)]


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    with local_ray_head(2, tmp_path_factory.mktemp("ray")) as address:
        yield address


def search(out, generations, ray=None, resume=False, background=False):
    args = [GAIT, *SEARCH, "--generations", str(generations), "--out", str(out), "--workers", "2"]
    if ray:
        args += ["--ray", ray]
    if resume:
        args.append("--resume")
    env = {**os.environ, "GAIT_PYTHON": sys.executable}
    if background:
        return subprocess.Popen(args, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    run = subprocess.run(args, cwd=ROOT, env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    return run


def same_search(a, b):
    for name in ("checkpoint.json", "best.ssv", "history.csv"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name


def test_a_search_on_ray_is_the_local_search(cluster, tmp_path):
    search(tmp_path / "local", 2)
    search(tmp_path / "ray", 2, ray=cluster)
    same_search(tmp_path / "local", tmp_path / "ray")


def test_a_worker_killed_mid_generation_is_retried_to_the_same_result(cluster, tmp_path):
    search(tmp_path / "local", 2)
    run = search(tmp_path / "ray", 2, ray=cluster, background=True)
    killed = None
    deadline = time.time() + 120
    while killed is None and run.poll() is None and time.time() < deadline:
        # a Ray worker process running one of the search's tasks
        found = subprocess.run(["pgrep", "-f", "ray::evaluate"], capture_output=True, text=True).stdout.split()
        if found:
            killed = int(found[0])
            os.kill(killed, signal.SIGKILL)
        time.sleep(0.05)
    output = run.communicate(timeout=300)[0]
    assert killed is not None, "no task was seen running: " + output
    assert run.returncode == 0, output
    same_search(tmp_path / "local", tmp_path / "ray")


def test_a_search_resumes_across_executors(cluster, tmp_path):
    search(tmp_path / "local", 2)
    search(tmp_path / "mixed", 1)
    search(tmp_path / "mixed", 2, ray=cluster, resume=True)
    same_search(tmp_path / "local", tmp_path / "mixed")
