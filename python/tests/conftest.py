"""Shared helpers of the uuvsmc Python tests (run by ctest, label python: PYTHONPATH, UUVSMC_CLI, UUVSMC_SOURCE_DIR
and UUVSMC_PYTHON are set there; python/CMakeLists.txt)."""

import json
import os
import subprocess
import sys

import pytest

CLI = os.environ.get("UUVSMC_CLI", "")
SOURCE_DIR = os.environ.get("UUVSMC_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
PYTHON = os.environ.get("UUVSMC_PYTHON", sys.executable)


def python_env():
    """The environment of a child interpreter: PYTHONPATH with the folder this uuvsmc was imported from, absolute
    (the child runs in another working directory)."""
    import uuvsmc

    env = dict(os.environ)
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(uuvsmc.__file__)))
    env["PYTHONPATH"] = os.pathsep.join([package_parent] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    return env


def run_cli(*args, check=True, cwd=None):
    """Runs the uuvsmc executable; returns the CompletedProcess (text)."""
    if not CLI:
        pytest.skip("UUVSMC_CLI is not set (run through ctest)")
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=240, cwd=cwd)
    if check and p.returncode != 0:
        raise AssertionError(f"uuvsmc {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def without_wall_time(metrics: dict) -> dict:
    """metrics.json without its only run-dependent member, wall_time_s."""
    m = dict(metrics)
    m.pop("wall_time_s", None)
    return m


def load_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)
