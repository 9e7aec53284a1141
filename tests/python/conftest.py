"""Shared helpers of the cross-tool tests: the packaged FMUs and fmpy's low-level API with the
FMU's log messages captured."""

import contextlib
import os
import pathlib
import shutil
import signal
import socket
import subprocess
import sys
import time
from ctypes import byref

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy
from ctypes import cdll, c_void_p

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("GAIT_FMU_DIR", ROOT / "target" / "fmu"))
# the release `gait` (`cargo xtask test` builds it and says where)
GAIT = os.environ.get("GAIT_BIN", str(ROOT / "target" / "release" / "gait"))

_libc = cdll.LoadLibrary("libc.so.6")
_libc.calloc.restype = c_void_p
_libc.free.argtypes = [c_void_p]


@contextlib.contextmanager
def local_ray_head(cpus, temp):
    """A Ray head on 127.0.0.1 with `cpus` worker slots, its address while the block runs. It
    runs `--block` in its own process group, so that stopping it stops only this cluster,
    never another Ray on the machine."""
    ray = os.path.join(os.path.dirname(sys.executable), "ray")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    head = subprocess.Popen([ray, "start", "--head", "--block", "--node-ip-address=127.0.0.1", f"--port={port}",
                             f"--num-cpus={cpus}", "--include-dashboard=false", "--disable-usage-stats",
                             f"--temp-dir={temp}"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.time() + 60
        while subprocess.run([ray, "status", f"--address=127.0.0.1:{port}"], capture_output=True).returncode != 0:
            assert head.poll() is None and time.time() < deadline, "the Ray head did not start"
            time.sleep(0.5)
        yield f"127.0.0.1:{port}"
    finally:
        os.killpg(head.pid, signal.SIGTERM)
        try:
            head.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(head.pid, signal.SIGKILL)


def compare_with_fmpy(theirs, ours, steps, tolerance=1e-9):
    """How many of fmpy's recorded connectors equal our signals of the same name (each checked
    to `tolerance`): fmpy labels a row with the time its step started, so its row k is our row
    k + 1; it also records input connectors, which we do not."""
    checked = 0
    for name in theirs.dtype.names[1:]:
        if name not in ours.dtype.names:
            continue
        a, b = ours[name][1:steps + 1], theirs[name][:steps]
        assert np.max(np.abs(a - b)) <= tolerance, name
        checked += 1
    return checked


def fmu_path(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo xtask package {name}` first")
    return path


class Fmu:
    """An extracted FMU whose instances log into `self.messages`."""

    def __init__(self, name, tmp):
        self.path = fmu_path(name)
        self.md = read_model_description(str(self.path))
        self.dir = extract(str(self.path), unzipdir=str(tmp / f"{name}-unzipped"))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []
        self._instances = []

        def log(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self._logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(_libc.calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(_libc.free)
        addLoggerProxy(byref(self.callbacks))

    def slave(self, name="instance", initialize=True, start_values=None, logging_on=False):
        s = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        s.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        self._instances.append(s)
        if initialize:
            s.setupExperiment(startTime=0.0)
            if start_values:
                s.setReal([self.vr[k] for k in start_values], list(start_values.values()))
            s.enterInitializationMode()
            s.exitInitializationMode()
        return s

    def last_message(self):
        return self.messages[-1][2] if self.messages else ""

    def close(self):
        for s in self._instances:
            try:
                s.freeInstance()
            except Exception:
                pass
        shutil.rmtree(self.dir, ignore_errors=True)


@pytest.fixture
def cpg(tmp_path):
    f = Fmu("cpg", tmp_path)
    yield f
    f.close()


@pytest.fixture
def body(tmp_path):
    f = Fmu("body", tmp_path)
    yield f
    f.close()


@pytest.fixture(params=["cpg", "body"])
def any_fmu(request, tmp_path):
    """Each of the project's FMUs, for the checks every FMU must pass."""
    f = Fmu(request.param, tmp_path)
    yield f
    f.close()
