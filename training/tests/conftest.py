"""Shared test support: the reference packages the simulator is checked against, and the
tiny pipeline's output.

Pinocchio and MuJoCo are in requirements.txt; a test that needs one asks `require_reference`.
Under CI (the environment variable CI set to anything but "", "0" or "false", as .ci/run sets
it) a missing package fails the test, naming it, so the references cannot drop out of a run
unnoticed; outside CI the test is skipped with the same reason.

`tiny` runs `python -m training all --config tiny` once per session, for test_pipeline.py
(what it makes) and test_kill_resume.py (the uninterrupted run a killed one must match)."""

import importlib
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

TRAINING = Path(__file__).resolve().parents[1]


def under_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false")


def import_reference(module: str, package: str):
    """The module `module` (pip package `package`); fails under CI, else skips, when it is missing."""
    try:
        return importlib.import_module(module)
    except ImportError as e:
        error = e
    reason = f"reference package {package!r} (import {module}) is missing: {error}; install training/requirements.txt"
    if under_ci():
        pytest.fail(f"{reason} (CI is set, so this is a failure, not a skip)", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="session")
def require_reference():
    """import_reference, for tests and fixtures of any scope: require_reference("mujoco")."""
    packages = {"pinocchio": "pin", "mujoco": "mujoco"}
    return lambda module: import_reference(module, packages.get(module, module))


def run_training(*args, timeout=900, env=None):
    """`python -m training *args` to its end (its CompletedProcess, output captured)."""
    return subprocess.run([sys.executable, "-m", "training", *args], cwd=TRAINING, capture_output=True, text=True, timeout=timeout,
                          env=env)


@pytest.fixture(scope="session")
def tiny(tmp_path_factory):
    """(OUT, its manifest, the run's CompletedProcess) of the tiny pipeline, work under
    OUT/work. HOMUNCULUS_TINY_OUT, when set, keeps the output (the test layer then runs the
    onnxruntime-web parity test on it). Tests read it; those that write copy it first."""
    out = Path(os.environ.get("HOMUNCULUS_TINY_OUT") or tmp_path_factory.mktemp("tiny"))
    started = time.time()
    r = run_training("all", "--config", "tiny", "--out", str(out), "--fresh")
    seconds = time.time() - started
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    # A figure, not a test: the suite's time is watched in CI, not asserted (run_training's timeout stops a hang).
    print(f"\ntiny pipeline: {seconds:.0f} s")
    return out, json.loads((out / "manifest.json").read_text()), r
