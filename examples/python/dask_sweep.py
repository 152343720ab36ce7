#!/usr/bin/env python3
"""A wheel design sweep split into chunks on a Dask cluster, gathered into one CSV.

  PYTHONPATH=build/release/python /usr/bin/python3 examples/python/dask_sweep.py -o sweep.csv
  ... dask_sweep.py --scheduler tcp://head:8786 -o sweep.csv     # a running cluster
  ... dask_sweep.py --local -o sweep.csv                          # one process, no Dask

The grid is wheel diameter [m] x width [m] x load [N] x slip [-], each given as one number,
START:STOP:STEP (as the CLI's ranges) or START:STOP/COUNT (COUNT values from START to STOP
inclusive, numpy.linspace). It is flattened
in C order (diameter slowest, slip fastest) and split into --chunks contiguous chunks; each
chunk is one terramech.wheel call (the loop in C++) in a dask.distributed worker
(python3-distributed): a LocalCluster of --workers processes (one thread each) by default, the
scheduler at --scheduler otherwise. The chunks are gathered in grid order, so the CSV is the
same, byte for byte, as with --local (the whole grid in one call in this process) and does
not depend on the chunks or the workers.

The CSV has the CLI's conventions (terramech wheel --format csv): '#' comment lines, then a
header whose names carry the unit (diameter_m, load_N, sinkage_m, torque_N_m, ...), numbers as
the shortest decimals that read back exactly, an empty cell for a figure the model does not
give (NaN), and valid/immobilised as true/false. A progress bar goes to stderr when stderr is
a terminal. Bad arguments: one line on stderr, exit status 2; a failure while running: one
line, exit status 1.

A worker needs terramech importable (cmake --install on every worker host, or PYTHONPATH) and
the soil: an id is looked up on the worker as the CLI does ($TERRAMECH_SOIL_DIR, the installed
soils), a path must name the same file there. docs/python.md, "Scale-out on Dask".
"""

import argparse
import importlib
import logging
import math
import os
import sys
import tempfile

import numpy as np

import terramech

AXES = (("diameter", "m", "0.3:1.2/46"), ("width", "m", "0.1:0.5/21"), ("load", "N", "100:400/7"),
        ("slip", "", "0:0.8/17"))
# The unit of each result key, as the CLI's CSV names them (empty: dimensionless); angles are in
# degrees in every CSV, as in the CLI's (the Python results are in radians).
UNITS = {"sinkage": "m", "entry_angle": "deg", "max_stress_angle": "deg", "exit_angle": "deg",
         "contact_length": "m", "compaction_resistance": "N", "bulldozing_resistance": "N",
         "soil_thrust": "N", "max_soil_thrust": "N", "drawbar_pull": "N", "torque": "N_m",
         "tractive_efficiency": "", "vertical_force_residual": "", "valid": "",
         "immobilised": ""}


class Parser(argparse.ArgumentParser):
    """argparse whose errors are one line on stderr (exit status 2), without the usage."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def axis(text):
    """A number, START:STOP:STEP or START:STOP/COUNT (the CLI's ranges), as a 1-D float array."""
    try:
        if "/" in text:
            span, count = text.split("/")
            start, stop = span.split(":")
            if int(count) >= 1 and float(stop) >= float(start):
                return np.linspace(float(start), float(stop), int(count))
        elif ":" in text:
            start, stop, step = (float(p) for p in text.split(":"))
            if step > 0 and stop >= start:
                steps = np.floor((stop - start) / step + 1e-9)
                return start + step * np.arange(steps + 1)
        else:
            return np.array([float(text)])
    except ValueError:
        pass
    raise argparse.ArgumentTypeError(
        f"expected a number, START:STOP:STEP or START:STOP/COUNT, got {text!r}")


def positive_int(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {text!r}")
    return value


def gravity(text):
    """A body's name (earth, moon, mars) or an acceleration [m/s^2], as terramech.wheel takes."""
    try:
        return float(text)
    except ValueError:
        return text


def parse(argv):
    p = Parser(prog="dask_sweep.py", description="A wheel design sweep on a Dask cluster.")
    for name, unit, default in AXES:
        p.add_argument(f"--{name}", type=axis, default=axis(default),
                       help=f"[{unit or '-'}] a number, START:STOP:STEP or START:STOP/COUNT "
                            f"(default {default})")
    p.add_argument("--soil", default="lunar-regolith", help="soil id or path (default %(default)s)")
    p.add_argument("--soil-dir", help="soil directory for an id, as the CLI's --soil-dir")
    p.add_argument("--gravity", type=gravity, default="moon",
                   help="earth, moon, mars or [m/s^2] (default %(default)s)")
    p.add_argument("--model", choices=("bekker", "wong-reece"), default="wong-reece",
                   help="the wheel model (default %(default)s)")
    p.add_argument("--chunks", type=positive_int, default=16, help="chunks (default %(default)s)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="a running scheduler, e.g. tcp://host:8786")
    where.add_argument("--workers", type=positive_int,
                       help="processes of the LocalCluster (default 2)")
    where.add_argument("--local", action="store_true", help="the whole grid in this process")
    p.add_argument("-o", "--output", default="-", help="the CSV (default: standard output)")
    args = p.parse_args(argv)
    size = math.prod(getattr(args, name).size for name, _, _ in AXES)
    if args.chunks > size:
        p.error(f"argument --chunks: must be at most the grid's {size} points, got {args.chunks}")
    if args.soil_dir is not None:
        args.soil_dir = os.path.abspath(args.soil_dir)
    if "/" in args.soil or args.soil.endswith(".yaml"):  # a path, as the CLI tells them apart:
        args.soil = os.path.abspath(args.soil)  # the same absolute path on every worker
    try:  # the library's own checks, once per axis value, before any worker starts
        soil = terramech.load_soil(args.soil, soil_dir=args.soil_dir)
        for name, _, _ in AXES:
            point = {n: getattr(args, n)[0] for n, _, _ in AXES}
            point[name] = getattr(args, name)
            terramech.wheel(soil, **point, gravity=args.gravity, model=args.model)
    except ValueError as e:
        p.error(str(e))
    return args


def grid(args):
    """The grid's four flattened coordinates, C order (diameter slowest, slip fastest)."""
    mesh = np.meshgrid(*(getattr(args, name) for name, _, _ in AXES), indexing="ij")
    return [m.ravel() for m in mesh]


def evaluate(soil, soil_dir, gravity, model, diameter, width, load, slip):
    """terramech.wheel over 1-D arrays (one chunk); runs in a worker. Soil by id or path, as a
    Soil object does not pickle."""
    soil = terramech.load_soil(soil, soil_dir=soil_dir)
    return terramech.wheel(soil, diameter, width, load, slip, gravity=gravity, model=model)


def imports_terramech():
    """Whether terramech imports on the worker this runs on."""
    try:
        importlib.import_module("terramech")
    except ImportError:
        return False
    return True


def progress(done, total):
    """A progress bar on stderr, when stderr is a terminal."""
    if sys.stderr.isatty():
        bar = "#" * (30 * done // total)
        sys.stderr.write(f"\r[{bar:<30}] {done}/{total} chunks" + ("\n" if done == total else ""))
        sys.stderr.flush()


def run_on_dask(args, columns):
    """The chunks on the cluster, gathered in grid order into one dict of 1-D arrays."""
    from dask.distributed import Client, LocalCluster, as_completed

    if args.scheduler:
        client, cluster = Client(args.scheduler, timeout="30s"), None
        try:
            client.wait_for_workers(1, timeout=60)
        except TimeoutError:
            client.close()
            raise OSError(f"no worker joined the scheduler at {args.scheduler} "
                          "within 60 s") from None
        missing = [w for w, ok in client.run(imports_terramech).items() if not ok]
        if missing:
            client.close()
            raise ImportError(f"terramech does not import on the workers {', '.join(missing)}")
    else:
        cluster = LocalCluster(n_workers=args.workers or 2, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        client = Client(cluster)
    try:
        starts = np.array_split(np.arange(columns[0].size), args.chunks)
        futures = [client.submit(evaluate, args.soil, args.soil_dir, args.gravity, args.model,
                                 *(c[s[0]:s[-1] + 1] for c in columns), pure=False)
                   for s in starts]
        for done, _ in enumerate(as_completed(futures), start=1):
            progress(done, len(futures))
        chunks = client.gather(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return {key: np.concatenate([c[key] for c in chunks]) for key in chunks[0]}


def text(value):
    """A figure as the CLI writes it: the shortest decimal that reads back exactly, 250 not
    250.0, an empty cell for NaN, true/false."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    value = float(value)
    if math.isnan(value):
        return ""
    s = repr(value)
    return s[:-2] if s.endswith(".0") else s


def write_csv(args, columns, result, out):
    out.write(f"# dask_sweep.py: terramech.wheel ({args.model}) on {args.soil}, gravity "
              f"{args.gravity}\n")
    names = [f"{n}_{u}" if u else n for n, u, _ in AXES]
    for key in result:
        if key not in UNITS:
            raise ValueError(f"no unit known for the result key {key!r}")
        names.append(f"{key}_{UNITS[key]}" if UNITS[key] else key)
    out.write(",".join(names) + "\n")
    table = list(columns) + [np.degrees(v) if UNITS[k] == "deg" else v for k, v in result.items()]
    for k in range(columns[0].size):
        out.write(",".join(text(c[k]) for c in table) + "\n")


def current_umask():
    """The process's umask (read by setting it and setting it back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def main(argv=None):
    args = parse(argv)
    columns = grid(args)
    try:
        if args.local:
            result = evaluate(args.soil, args.soil_dir, args.gravity, args.model, *columns)
        else:
            result = run_on_dask(args, columns)
        if args.output == "-":
            write_csv(args, columns, result, sys.stdout)
            return 0
        folder = os.path.dirname(os.path.abspath(args.output))
        with tempfile.NamedTemporaryFile("w", dir=folder, suffix=".csv", delete=False) as f:
            try:
                write_csv(args, columns, result, f)
                f.flush()
                # mkstemp makes the file 0600; an output follows the umask like every other
                # writer's (the CLI's -o: 0644 under umask 022).
                os.chmod(f.fileno(), 0o666 & ~current_umask())
                os.fsync(f.fileno())
            except BaseException:
                os.unlink(f.name)
                raise
        os.replace(f.name, args.output)  # atomically: no half-written CSV
    except (ValueError, OSError, ImportError) as e:
        message = str(e).splitlines()[0] if str(e) else type(e).__name__
        print(f"dask_sweep.py: {message}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
