"""Shared fixtures: the built CLI and the source tree, from the environment ctest sets."""

import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get(
    "TERRAMECH_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
)
CLI = os.environ.get("TERRAMECH_CLI", "")


def run_cli(*args):
    """Runs the built `terramech` with `args` and returns its JSON output, parsed."""
    if not CLI:
        pytest.skip("TERRAMECH_CLI is not set (ctest sets it)")
    done = subprocess.run([CLI, *args, "--format", "json"], capture_output=True, text=True)
    assert done.returncode == 0, f"terramech {' '.join(args)}: {done.stderr}"
    return json.loads(done.stdout)


def number(x):
    """A figure as Python compares it: the CLI's null (no figure) is NaN in the arrays."""
    return float("nan") if x is None else float(x)
