"""terramech: vehicle-terrain mechanics (Bekker-Wong) for Python.

SI units and radians throughout, as in the CLI's JSON (docs/python.md). The figures come from
the same C++ library calls as the `terramech` command's, bit for bit.
"""

# The project's one version (CMakeLists.txt, through terramech/version.hpp), as the CLI's
# `terramech --version` (python/tests/test_commands.py checks).
from ._terramech import __version__

from ._terramech import (  # noqa: F401
    Soil,
    Vehicle,
    compare,
    drive,
    fit,
    mfp,
    report,
    route,
    terrain_generate,
    terrain_info,
    terrain_stats,
    terrain_traversability,
)
from .campaign import campaign, campaign_task_page  # noqa: F401
from ._signatures import load_soil, load_vehicle, synth, track, wheel  # noqa: F401

from .dataframe import to_dataframe  # noqa: E402,F401  (pandas is imported when it is called)

__all__ = [
    "Soil",
    "Vehicle",
    "load_soil",
    "load_vehicle",
    "wheel",
    "track",
    "report",
    "mfp",
    "synth",
    "compare",
    "fit",
    "drive",
    "route",
    "campaign",
    "campaign_task_page",
    "terrain_generate",
    "terrain_info",
    "terrain_stats",
    "terrain_traversability",
    "to_dataframe",
]
