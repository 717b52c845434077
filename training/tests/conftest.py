"""Shared test support: the reference packages the simulator is checked against.

Pinocchio and MuJoCo are in requirements.txt; a test that needs one asks `require_reference`.
Under CI (the environment variable CI set to anything but "", "0" or "false", as .ci/run sets
it) a missing package fails the test, naming it, so the references cannot drop out of a run
unnoticed; outside CI the test is skipped with the same reason."""

import importlib
import os

import pytest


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
