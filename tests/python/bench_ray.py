"""Benchmark: episodes per hour of `gait optimize` locally and through Ray on this machine, in
one run (a local head with as many worker processes as cores), and the overhead per episode.
Prints numbers only. `python tests/python/bench_ray.py` (after `cargo xtask package` and a
release build of `gait`)."""

import os
import subprocess
import sys
import tempfile
import time

from conftest import GAIT, ROOT, local_ray_head

GENERATIONS, POPULATION = 3, 8


def run(out, ray=None):
    args = [GAIT, "optimize", "normal", "--population", str(POPULATION), "--generations", str(GENERATIONS),
            "--params", "cpg.ankle.w_m,cpg.knee.w_m", "--out", out]
    if ray:
        args += ["--ray", ray]
    start = time.time()
    subprocess.run(args, cwd=ROOT, check=True, capture_output=True, env={**os.environ, "GAIT_PYTHON": sys.executable})
    return time.time() - start


def main():
    cores = os.cpu_count() or 1
    episodes = GENERATIONS * POPULATION + 1
    with tempfile.TemporaryDirectory() as tmp, local_ray_head(cores, tmp) as address:
        local = run(os.path.join(tmp, "local"))
        ray = run(os.path.join(tmp, "ray"), address)
    print(f"{episodes} seven-second episodes on {cores} cores: local {local:.1f} s ({episodes / local * 3600:.0f} per hour), "
          f"Ray {ray:.1f} s ({episodes / ray * 3600:.0f} per hour), {ray / local:.2f}× the local time, "
          f"{(ray - local) / episodes:.2f} s more per episode (Ray's job start included)")


if __name__ == "__main__":
    main()
