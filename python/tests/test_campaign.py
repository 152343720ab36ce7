"""Campaigns (docs/campaigns.md, issue 35): the rows from threads in this process and from two
Dask workers are the same bytes, and the CLI's are too."""

import importlib.util
import json
import os
import re
import subprocess
import sys

import pytest

import terramech
from conftest import CLI, SOURCE_DIR

# 20 tasks: 10 gentle 16 m sites x Curiosity and Perseverance on marssim-sand.
CAMPAIGN = """id: twenty
sites: {count: 10, seed: 5, size: 16 m, resolution: 10 cm, rms: 5 cm, hurst: 0.8}
vehicles: [curiosity, perseverance]
soils: [marssim-sand]
task: {route: {from: [4 m, 4 m], to: [12 m, 12 m]}, drive: true}
"""


def write_campaign(tmp_path):
    path = tmp_path / "twenty.yaml"
    path.write_text(CAMPAIGN)
    return path


def test_a_campaign_in_process_summarises_its_rows(tmp_path):
    path = write_campaign(tmp_path)
    summary = terramech.campaign(path, threads=2, csv=tmp_path / "rows.csv")
    assert summary["tasks"] == 20
    assert [d["vehicle"] for d in summary["by_design"]] == ["curiosity", "perseverance"]
    for d in summary["by_design"]:
        assert d["tasks"] == 10
        lo, hi = d["success_interval"]
        assert 0.0 <= lo <= d["success_rate"] <= hi <= 1.0
    lines = (tmp_path / "rows.csv").read_text().splitlines()
    assert len(lines) == 21 and lines[0].startswith("task,site_seed,vehicle,soil,status")
    # Task K alone is row K.
    alone = terramech.campaign(path, only=7, csv=tmp_path / "seven.csv")
    assert alone["tasks"] == 1
    assert (tmp_path / "seven.csv").read_text().splitlines()[1] == lines[8]
    with pytest.raises(ValueError, match="--resume|resume"):
        terramech.campaign(path, csv=tmp_path / "rows.csv")


@pytest.mark.skipif(importlib.util.find_spec("distributed") is None,
                    reason="dask.distributed is not installed (python3-distributed)")
def test_two_dask_workers_write_the_rows_of_the_threads_and_of_the_cli(tmp_path):
    path = write_campaign(tmp_path)
    local = terramech.campaign(path, threads=2, csv=tmp_path / "threads.csv")
    # In a process of its own, its scratch files in tmp_path, bounded in time.
    env = dict(os.environ, TMPDIR=str(tmp_path), DASK_TEMPORARY_DIRECTORY=str(tmp_path),
               DASK_CONFIG=str(tmp_path / "dask-config"))
    script = ("import json, sys, terramech\n"
              "s = terramech.campaign(sys.argv[1], workers=2, csv=sys.argv[2])\n"
              "print(json.dumps(s))\n")
    done = subprocess.run([sys.executable, "-c", script, str(path), str(tmp_path / "dask.csv")],
                          capture_output=True, text=True, env=env, cwd=tmp_path, timeout=300)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "dask.csv").read_bytes() == (tmp_path / "threads.csv").read_bytes()
    assert json.loads(done.stdout.splitlines()[-1]) == local
    if CLI:
        cli = subprocess.run([CLI, "campaign", str(path), "--csv", str(tmp_path / "cli.csv")],
                             capture_output=True, text=True, timeout=300)
        assert cli.returncode == 0, cli.stderr
        assert (tmp_path / "cli.csv").read_bytes() == (tmp_path / "threads.csv").read_bytes()
        # The CLI on Dask: the same rows and the same summary, through this package's runner.
        on_dask = subprocess.run([CLI, "campaign", str(path), "--workers", "2", "--csv",
                                  str(tmp_path / "cli-dask.csv"), "--format", "json"],
                                 capture_output=True, text=True, env=env, cwd=tmp_path,
                                 timeout=300)
        assert on_dask.returncode == 0, on_dask.stderr
        assert (tmp_path / "cli-dask.csv").read_bytes() == (tmp_path / "threads.csv").read_bytes()
        assert json.loads(on_dask.stdout) == local


@pytest.mark.skipif(not CLI, reason="the CLI is not built")
def test_the_cli_on_dask_refuses_what_it_cannot_do_in_one_line(tmp_path):
    path = write_campaign(tmp_path)
    env = dict(os.environ, TMPDIR=str(tmp_path), DASK_TEMPORARY_DIRECTORY=str(tmp_path),
               DASK_CONFIG=str(tmp_path / "dask-config"),
               DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT="2s")

    def refused(*args, match):
        done = subprocess.run([CLI, "campaign", str(path), *args], capture_output=True,
                              text=True, env=env, cwd=tmp_path, timeout=120)
        assert done.returncode == 2, done.stderr
        assert done.stdout == ""
        assert done.stderr.startswith("terramech: ") and done.stderr.count("\n") == 1
        assert re.search(match, done.stderr), done.stderr

    refused("--workers", "2", match="give --csv")
    refused("--workers", "2", "--scheduler", "tcp://127.0.0.1:9", "--csv", "r.csv",
            match="give one of them")
    refused("--workers", "2", "--threads", "2", "--csv", "r.csv", match="--threads")
    refused("--workers", "0", "--csv", "r.csv", match="workers")
    (tmp_path / "old.csv").write_text("task\n")
    refused("--workers", "2", "--csv", "old.csv", match="exists; give --resume")
    assert (tmp_path / "old.csv").read_text() == "task\n"  # left as it was
    if importlib.util.find_spec("distributed") is not None:
        # A scheduler nobody runs: one line, and no rows file left behind.
        refused("--scheduler", "tcp://127.0.0.1:9", "--csv", "none.csv", match="connect")
        assert not (tmp_path / "none.csv").exists()
    # An interpreter that is not there: one line naming it and how to give another.
    missing = subprocess.run([CLI, "campaign", str(path), "--workers", "2", "--csv", "x.csv"],
                             capture_output=True, text=True, cwd=tmp_path, timeout=120,
                             env=dict(env, TERRAMECH_PYTHON=str(tmp_path / "no-python")))
    assert missing.returncode == 2
    assert "no-python" in missing.stderr and "TERRAMECH_PYTHON" in missing.stderr
    assert not (tmp_path / "x.csv").exists()


def test_a_task_page_is_the_cli_s_and_its_drive_is_the_row_s(tmp_path):
    path = write_campaign(tmp_path)
    page = terramech.campaign_task_page(path, 3)
    assert page.startswith("<!DOCTYPE html>")
    assert "<title>terramech drive: perseverance" in page
    summary = terramech.campaign(path, only=3)
    assert summary["tasks"] == 1
    # The page's drive is the row's: its energy cell is the row's energy (4 digits, as written).
    energy = summary["by_design"][1]["energy"]["p50"]
    cell = re.search(r'<tr data-quantity="energy"><th>energy</th><td>([^ ]+) J</td>', page)
    assert cell is not None
    assert float(cell.group(1)) == pytest.approx(energy, rel=5e-4)
    if CLI:
        out = tmp_path / "task3.html"
        subprocess.run([CLI, "campaign", str(path), "--only", "3", "-o", str(out)], check=True)
        assert out.read_text() == page


def test_a_dask_campaign_is_checked_by_the_library_before_anything_starts(tmp_path):
    path = write_campaign(tmp_path)
    with pytest.raises(ValueError, match="give csv"):
        terramech.campaign(path, workers=2)
    with pytest.raises(ValueError, match="scheduler names a running cluster"):
        terramech.campaign(path, workers=2, scheduler="tcp://127.0.0.1:9", csv=tmp_path / "r.csv")
    with pytest.raises(ValueError, match="threads is the in-process runner's"):
        terramech.campaign(path, workers=2, threads=2, csv=tmp_path / "r.csv")
    with pytest.raises(ValueError, match="only runs one task"):
        terramech.campaign(path, workers=2, only=1, resume=True, csv=tmp_path / "r.csv")
    assert not (tmp_path / "r.csv").exists()
