"""terramech.fit, drive, terrain_generate and terrain_stats: the CLI's commands from Python,
their JSON equal to the CLI's to the last bit, a NumPy height array as a DEM, and bad arguments
as one-line ValueErrors that name the keyword argument."""

import glob
import os
import pathlib

import numpy as np
import pytest

import terramech
from conftest import SOURCE_DIR, run_cli

DATA = os.path.join(SOURCE_DIR, "tests", "data", "ding2011-smooth.csv")
SITE = {"size": 8.0, "resolution": 0.1, "seed": 3, "rocks": "vl2"}
SITE_CLI = ["--size", "8", "--resolution", "0.1", "--seed", "3", "--rocks", "vl2"]


def float32(site):
    """The site with its heights rounded to Float32, as the CLI's GeoTIFF stores them."""
    return dict(site, heights=site["heights"].astype(np.float32).astype(np.float64))


def without(d, *keys):
    """`d` without the keys that differ between two runs of the same input (wall times) or
    that name the input (a file's path, the array's name)."""
    if isinstance(d, dict):
        return {k: without(v, *keys) for k, v in d.items() if k not in keys}
    if isinstance(d, list):
        return [without(v, *keys) for v in d]
    return d


def test_fit_equals_the_cli_to_the_last_bit():
    # docs/fit.md: Ding et al. (2011) smooth wheel, with the file's digitising accuracy as errors
    params = ["shear.friction_angle", "shear.shear_deformation_modulus"]
    errors = {"drawbar_pull": "1 N", "torque": "0.2 N m", "sinkage": "0.5 mm"}
    r = terramech.fit("ding2011-simulant", DATA, params, model="bekker", starts=2, error=errors,
                      fix={"shear.cohesion": "0.2 kPa"})
    cli = run_cli("fit", "--soil", "ding2011-simulant", "--data", DATA, "--params", ",".join(params),
                  "--model", "bekker", "--starts", "2", "--error", "drawbar_pull=1 N",
                  "--error", "torque=0.2 N m", "--error", "sinkage=0.5 mm",
                  "--fix", "shear.cohesion=0.2 kPa")
    assert r == cli
    # a loaded Soil and a comma-separated string name the same fit
    same = terramech.fit(terramech.load_soil("ding2011-simulant"), pathlib.Path(DATA),
                         ",".join(params), model="bekker", starts=2, error=errors,
                         fix={"shear.cohesion": "0.2 kPa"})
    assert same == r
    assert r["rmse_after"]["drawbar_pull"] < r["rmse_before"]["drawbar_pull"]


def test_terrain_generate_in_memory_is_the_cli_site_to_the_last_bit(tmp_path):
    dem = tmp_path / "site.tif"
    cli_summary = run_cli("terrain", "generate", *SITE_CLI, "-o", str(dem))
    site = terramech.terrain_generate(**SITE)
    rows, columns = site["heights"].shape
    assert (columns, rows) == (cli_summary["columns"], cli_summary["rows"]) == (80, 80)
    assert len(site["rocks"]) == cli_summary["rocks"]
    assert site["cell_size"] == cli_summary["cell_size"] and site["origin"] == (0.0, 0.0)
    # the CLI's GeoTIFF stores Float32 heights: the statistics of the array rounded so agree
    # with those of the file to the last bit, and the file read by the module gives the CLI's
    from_cli = run_cli("terrain", "stats", str(dem))
    from_array = terramech.terrain_stats(float32(site))
    assert without(from_array, "dem") == without(from_cli, "dem")
    assert terramech.terrain_stats(dem) == from_cli
    # unrounded, the heights differ from the file's by Float32 round-off alone
    exact = terramech.terrain_stats(site)
    assert exact["min_height"] == pytest.approx(from_cli["min_height"], rel=1e-7, abs=0)
    assert exact["min_height"] != from_cli["min_height"]
    # a bare array with its cell size is the same DEM as the site
    same = terramech.terrain_stats(site["heights"], cell_size=0.1)
    assert without(same, "dem") == without(exact, "dem")


def test_drive_over_a_height_array_equals_the_cli_over_the_same_dem(tmp_path):
    dem = tmp_path / "site.tif"
    run_cli("terrain", "generate", *SITE_CLI, "-o", str(dem))
    cli = run_cli("drive", "curiosity", "--terrain", str(dem), "--soil", "marssim-sand",
                  "--start", "2,2", "--heading", "0.3 rad", "--distance", "2")
    site = float32(terramech.terrain_generate(**SITE))
    r = terramech.drive("curiosity", site, soil="marssim-sand", start=(2.0, 2.0), heading=0.3,
                        distance=2.0)
    assert without(r, "wall_time") == without(cli, "wall_time")
    assert r["summary"]["distance"] > 1.9  # it drove
    # the array with its geometry, and a loaded vehicle and soil, drive the same traverse
    again = terramech.drive(terramech.load_vehicle("curiosity"), site["heights"],
                            soil=terramech.load_soil("marssim-sand"), cell_size=0.1,
                            origin=(0.0, 0.0), start=[2.0, 2.0], heading=0.3, distance=2.0)
    assert without(again, "wall_time") == without(r, "wall_time")


def test_the_origin_shifts_the_map_coordinates():
    # a tilted plane: z = 0.05 x; shifted by origin (100, 50), the same start in shifted
    # coordinates drives the same traverse over the same cells (to the round-off of the
    # larger coordinates)
    x = (np.arange(60) + 0.5) * 0.1
    heights = np.tile(0.05 * x, (60, 1))
    a = terramech.drive("curiosity", heights, soil="marssim-sand", cell_size=0.1,
                        start=(2.0, 3.0), distance=1.0)
    b = terramech.drive("curiosity", heights, soil="marssim-sand", cell_size=0.1,
                        origin=(100.0, 50.0), start=(102.0, 53.0), distance=1.0)
    for key in ("distance", "energy", "mean_slip", "max_torque"):
        assert b["summary"][key] == pytest.approx(a["summary"][key], rel=1e-9)
    assert a["summary"]["distance"] > 0.99


def one_line_error(f, *words):
    with pytest.raises(ValueError) as e:
        f()
    message = str(e.value)
    assert "\n" not in message
    for w in words:
        assert w in message, message
    return message


def test_bad_arguments_raise_one_line_errors_that_name_the_keyword():
    site = terramech.terrain_generate(size=2.0, resolution=0.1)
    drive = terramech.drive
    one_line_error(lambda: drive("curiosity", np.zeros((10, 10)), soil="marssim-sand",
                                 start=(0.5, 0.5), distance=0.1), "cell_size")
    one_line_error(lambda: drive("curiosity", np.zeros(10), cell_size=0.1, soil="marssim-sand",
                                 start=(0.5, 0.5), distance=0.1), "2-D")
    bad = np.zeros((10, 10))
    bad[3, 4] = np.nan
    one_line_error(lambda: drive("curiosity", bad, cell_size=0.1, soil="marssim-sand",
                                 start=(0.5, 0.5), distance=0.1), "row 3, column 4")
    one_line_error(lambda: drive("curiosity", site, soil="marssim-sand", start=(1, 1)),
                   "distance, duration", "waypoints")
    one_line_error(lambda: drive("curiosity", site, soil="marssim-sand", start=(1, 1),
                                 distance=1, no_multipass=1), "no_multipass", "True or False")
    message = one_line_error(lambda: drive("curiosity", site, soil="marssim-sand",
                                           start=(1, 1), distance=1, speeed=1),
                             'unknown option "speeed"', "speed")
    assert "--" not in message
    one_line_error(lambda: drive("curiosity", site, soil="marssim-sand", start=(1, 1),
                                 distance=1, output="x.json"), 'unknown option "output"')
    one_line_error(lambda: drive("curiosity", site, soil="marssim-sand", start=(1, 1),
                                 distance=1, dt=-1), "dt")
    one_line_error(lambda: terramech.terrain_generate(size=8, rocks_csv="r.csv"),
                   "terrain_generate", 'unknown option "rocks_csv"')
    one_line_error(lambda: terramech.terrain_generate(size=-8), "size")
    one_line_error(lambda: terramech.terrain_stats(site, cell_size=0.0), "cell_size")
    one_line_error(lambda: terramech.terrain_stats("no/such/dem.tif"), "no/such/dem.tif")
    one_line_error(lambda: terramech.fit("ding2011-simulant", DATA, 3), "params")
    one_line_error(lambda: terramech.fit("ding2011-simulant", DATA, ["shear.nope"]),
                   "shear.nope", "shear.friction_angle")
    one_line_error(lambda: terramech.fit("ding2011-simulant", DATA, ["shear.friction_angle"],
                                         error={"drawbar_pull": "1 kg"}), "error")
    one_line_error(lambda: terramech.mfp("curiosity", diagonal=3.0), "vehicle", "diagonal")
    one_line_error(lambda: terramech.mfp(None, diagonal=3.0, heights="vl3"), "heights", "vl3")
    one_line_error(lambda: terramech.compare("ding2011-simulant", DATA, model=3), "model")


def test_errors_name_keyword_arguments_not_command_line_flags():
    message = one_line_error(lambda: terramech.report("curiosity", "marssim-sand", 0.1,
                                                      slip_limit="abc"), "slip_limit")
    assert "--" not in message
    message = one_line_error(lambda: terramech.report("curiosity", "marssim-sand", 0.1,
                                                      rocks="zz"), "rocks")
    assert "RockSite" not in message and "--" not in message
    one_line_error(lambda: terramech.report("curiosity", "marssim-sand", 0.1, bulldozing=3),
                   "bulldozing", "must be a string, got an int")
    one_line_error(lambda: terramech.wheel("marssim-sand", 0.5, 0.2, 100.0, model=3), "model")
    one_line_error(lambda: terramech.wheel("marssim-sand", 0.5, 0.2, 100.0, n_slip="x"),
                   "n_slip")
    one_line_error(lambda: terramech.wheel("marssim-sand", 0.5, 0.2, 100.0, soil_dir=3),
                   "soil_dir")
    one_line_error(lambda: terramech.wheel("marssim-sand", 0.5, 0.2, 100.0, gravity="pluto"),
                   "gravity", "pluto")


def test_a_soils_dict_is_the_clis_soil_show_json_for_every_shipped_soil():
    files = sorted(glob.glob(os.path.join(SOURCE_DIR, "soils", "*.yaml")))
    assert len(files) >= 10
    for f in files:
        soil_id = os.path.splitext(os.path.basename(f))[0]
        assert terramech.load_soil(soil_id).to_dict() == run_cli("soil", "show", soil_id), soil_id
