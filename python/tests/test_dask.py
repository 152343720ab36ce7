"""examples/python/dask_sweep.py: a sweep on two LocalCluster workers equals the one-process one."""

import csv
import importlib.util
import itertools
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import CLI, SOURCE_DIR

SCRIPT = os.path.join(SOURCE_DIR, "examples", "python", "dask_sweep.py")
# 6 x 5 x 3 x 5 = 450 points in 7 chunks (of 65 and 64 points: uneven on purpose)
GRID = ["--diameter", "0.4:0.9/6", "--width", "0.1:0.3/5", "--load", "100:300:100",
        "--slip", "0:0.6/5", "--soil", "lunar-regolith", "--gravity", "moon"]
AXES = [np.linspace(0.4, 0.9, 6), np.linspace(0.1, 0.3, 5), np.linspace(100.0, 300.0, 3),
        np.linspace(0.0, 0.6, 5)]


def run(tmp_path, *args):
    """The example in tmp_path (the workers' scratch space too), bounded in time."""
    env = dict(os.environ, TMPDIR=str(tmp_path), DASK_TEMPORARY_DIRECTORY=str(tmp_path),
               DASK_CONFIG=str(tmp_path / "dask-config"))
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True,
                          env=env, cwd=tmp_path, timeout=120)


def processes_of(tmp_path):
    """The processes still running with TMPDIR = tmp_path: the cluster's, if not shut down."""
    import psutil  # a dependency of python3-distributed

    left = []
    for p in psutil.process_iter():
        try:
            if p.environ().get("TMPDIR") == str(tmp_path):
                left.append(" ".join(p.cmdline()))
        except (psutil.AccessDenied, psutil.NoSuchProcess, psutil.ZombieProcess):
            pass
    return left


def rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(line for line in f if not line.startswith("#")))


@pytest.mark.skipif(importlib.util.find_spec("distributed") is None,
                    reason="dask.distributed is not installed (python3-distributed)")
def test_the_sweep_on_two_workers_equals_the_one_process_sweep(tmp_path):
    done = run(tmp_path, *GRID, "--workers", "2", "--chunks", "7", "-o", "dask.csv")
    assert done.returncode == 0 and done.stderr == "" and done.stdout == "", done.stderr
    assert processes_of(tmp_path) == []  # the scheduler and workers are gone
    done = run(tmp_path, *GRID, "--local", "-o", "local.csv")
    assert done.returncode == 0 and done.stderr == "", done.stderr
    # every figure to the last bit, in the same order
    assert (tmp_path / "dask.csv").read_bytes() == (tmp_path / "local.csv").read_bytes()
    table = rows(tmp_path / "dask.csv")
    assert table[0][:4] == ["diameter_m", "width_m", "load_N", "slip"]
    assert len(table) - 1 == 6 * 5 * 3 * 5
    for row, point in zip(table[1:], itertools.product(*AXES)):  # C order: slip fastest
        assert [float(x) for x in row[:4]] == list(point)


@pytest.mark.skipif(not CLI, reason="TERRAMECH_CLI is not set (ctest sets it)")
def test_a_row_of_the_sweep_equals_the_clis_csv(tmp_path):
    done = run(tmp_path, *GRID, "--local", "-o", "local.csv")
    assert done.returncode == 0, done.stderr
    table = rows(tmp_path / "local.csv")
    header, row = table[0], dict(zip(table[0], table[1 + 337]))
    cli = subprocess.run([CLI, "wheel", "--soil", "lunar-regolith", "--diameter", row["diameter_m"],
                          "--width", row["width_m"], "--load", row["load_N"], "--slip",
                          row["slip"], "--body", "moon", "--format", "csv"],
                         capture_output=True, text=True, check=True, timeout=60)
    cli_table = list(csv.reader(x for x in cli.stdout.splitlines() if not x.startswith("#")))
    cli_row = dict(zip(*cli_table))
    figures = [name for name in cli_row if name != "slip"]
    assert len(figures) == 13 and set(figures) <= set(header)  # the CLI's names and units
    for name in figures:  # the CLI writes 0 where the sweep may write -0: compare numbers
        assert (cli_row[name] == row[name] == "") or float(cli_row[name]) == float(row[name]), name


@pytest.mark.parametrize("args, word", [(["--chunks", "0"], "--chunks"),
                                        (["--chunks", "451"], "450"),
                                        (["--diameter", "0.5:1"], "--diameter"),
                                        (["--slip", "1.5"], "slip"),
                                        (["--local", "--workers", "2"], "--workers")])
def test_bad_arguments_exit_2_with_one_line(tmp_path, args, word):
    done = run(tmp_path, *GRID, *args, "-o", "out.csv")
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and word in done.stderr, done.stderr
    assert not (tmp_path / "out.csv").exists()


def test_the_csv_follows_the_umask(tmp_path):
    # The CSV was written by tempfile (mode 0600) and renamed: under umask 022 every other
    # writer's output is 0644.
    old = os.umask(0o022)
    try:
        done = run(tmp_path, *GRID, "--local", "-o", "local.csv")
    finally:
        os.umask(old)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "local.csv").stat().st_mode & 0o777 == 0o644
