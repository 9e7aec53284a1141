"""The Ray executor of `gait optimize --ray ADDRESS` (started by it; not for direct use).

Connects to the Ray cluster at ADDRESS with the job's bundle (the `gait` binary, FMUs, system,
reference data, scenarios, parameter sets and the search's recipe) as the tasks' working
directory, says `ready`, then for every line {"candidates": [[x...], ...]} on standard input
runs one task per candidate (`gait evaluate recipe.toml` on the worker) and answers one line:
the JSON list of the results in the candidates' order. Values pass through as JSON text, so
they read back bit for bit. A task whose worker dies, or whose evaluation process is killed,
is retried by Ray. End of input ends the driver; the cluster keeps running.
"""

import argparse
import json
import os
import subprocess
import sys

import ray

RETRIES = 5


@ray.remote(num_cpus=1, max_retries=RETRIES, retry_exceptions=True)
def evaluate(candidate_json):
    os.chmod("gait", 0o755)  # the bundle's permissions do not always survive the upload
    run = subprocess.run(
        ["./gait", "evaluate", "recipe.toml", "--system", "system/SystemStructure.ssd", "--fmu-dir", "fmu",
         "--reference", "data/gait/kinematics_winter_normal_cadence.csv"],
        input=candidate_json + "\n", capture_output=True, text=True,
        env={**os.environ, "GAIT_FMU_CACHE": os.path.join(os.getcwd(), ".fmu-cache")},
    )
    lines = run.stdout.splitlines()
    if run.returncode != 0 or len(lines) != 1:
        raise RuntimeError(f"gait evaluate failed ({run.returncode}): {run.stderr.strip()[-2000:]}")
    return lines[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--address", required=True)
    ap.add_argument("--bundle", required=True)
    a = ap.parse_args()
    # the answers get their own copy of standard output; anything Ray writes there (a dead
    # worker's notice, even from C) goes to standard error instead
    answers = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    ray.init(address=a.address, runtime_env={"working_dir": a.bundle}, log_to_driver=False,
             logging_level="ERROR", configure_logging=False)
    answers.write("ready\n")
    answers.flush()
    for line in sys.stdin:
        if not line.strip():
            continue
        candidates = json.loads(line)["candidates"]
        # re-serialized with repr: every float reads back as the same double
        tasks = [evaluate.remote(json.dumps(x)) for x in candidates]
        results = ray.get(tasks)
        answers.write("[" + ",".join(results) + "]\n")
        answers.flush()


if __name__ == "__main__":
    main()
