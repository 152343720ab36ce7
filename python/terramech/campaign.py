"""Campaigns (docs/campaigns.md): one route-and-drive task per site, vehicle and soil.

`campaign(file)` runs them in this process on threads (the library releases the GIL); with
`scheduler=` (a dask.distributed scheduler's address) or `workers=` (a LocalCluster of that
many processes) each task runs on a Dask worker instead. Either way each task's row is the same
bytes (a task is a pure function of the file and its index), the rows go to `csv` in task
order as they arrive, and `resume=True` continues an interrupted `csv`.
"""

import os

from . import _terramech


def campaign(file, *, threads=None, only=None, csv=None, resume=False, scheduler=None,
             workers=None, vehicle_dir=None, soil_dir=None):
    """The campaign's summary, as `terramech campaign FILE --format json` gives it.

    file: the campaign YAML; threads: tasks at once in this process; only: one task index;
    csv: the rows file (written as rows arrive); resume: continue `csv` from its complete rows;
    scheduler: a Dask scheduler address ("tcp://host:8786"); workers: a LocalCluster of this
    many worker processes (with neither, the tasks run in this process).
    """
    if scheduler is None and workers is None:
        options = {"threads": threads, "only": only, "csv": csv, "resume": resume or None,
                   "vehicle_dir": vehicle_dir, "soil_dir": soil_dir}
        return _terramech._campaign(file, **{k: v for k, v in options.items() if v is not None})
    # The library's checks, the CLI's too (ValueError, in this face's words).
    _terramech._campaign_check_dask(threads=threads is not None, csv=csv is not None,
                                    resume=bool(resume), only=only is not None,
                                    scheduler=scheduler is not None,
                                    workers=workers is not None)
    return _on_dask(os.fspath(file), only, os.fspath(csv), resume, scheduler, workers,
                    vehicle_dir, soil_dir)


def campaign_task_page(file, task, *, vehicle_dir=None, soil_dir=None):
    """Task `task`'s own page, as `terramech campaign FILE --only K -o task.html` writes it: the
    HTML of its drive (the site in 3-D, the path, the per-wheel plots), or of its route when the
    task plans a route only or finds none. The summary's `worst_task` is the one to open."""
    return _terramech._campaign_task_page(os.fspath(file), task, vehicle_dir=vehicle_dir,
                                          soil_dir=soil_dir)


def _row(file, task, vehicle_dir, soil_dir):
    # On a worker: the module is imported there, as on the client.
    from terramech import _terramech as core

    return core._campaign_row(file, task, vehicle_dir, soil_dir)


def _on_dask(file, only, csv, resume, scheduler, workers, vehicle_dir, soil_dir):
    from distributed import Client, LocalCluster

    total = _terramech._campaign_task_count(file, vehicle_dir, soil_dir)
    if only is not None and not 0 <= only < total:
        raise ValueError(f"campaign: only must be a task of the campaign, 0 to {total - 1}, "
                         f"got {only}")
    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
    try:
        client = Client(scheduler if scheduler is not None else cluster)
    except BaseException:
        if cluster is not None:
            cluster.close()
        raise
    try:
        # Once the cluster answers (a scheduler that cannot be reached leaves no rows file):
        # new, or resumed from its complete rows (each checked to be this campaign's), as the
        # CLI's --csv: the same library call.
        done = set(_terramech._campaign_open_csv(file, csv, bool(resume), vehicle_dir, soil_dir))
        tasks = [only] if only is not None else [k for k in range(total) if k not in done]
        futures = client.map(_row, [file] * len(tasks), tasks, [vehicle_dir] * len(tasks),
                             [soil_dir] * len(tasks), pure=False)
        # In task order, each appended as soon as it and every earlier one are in.
        # The library's bytes (UTF-8), whatever the locale.
        with open(csv, "ab") as f:
            for future in futures:
                f.write(future.result().encode("utf-8"))
                f.flush()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return _terramech._campaign_summary(file, csv, vehicle_dir, soil_dir)
