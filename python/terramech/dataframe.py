"""terramech.to_dataframe: the module's results as pandas DataFrames (pandas is optional).

Two inputs are understood (docs/python.md, "Results as DataFrames"):

- the dict of arrays of `terramech.wheel` or `terramech.track`: one row per element of the
  broadcast shape, flattened in C order (the last axis fastest), one column per key in the
  dict's order, with the arrays' units (SI, radians); the optional `inputs` dict adds the
  arguments as the first columns, broadcast to the same shape;
- the JSON of `terramech.report` (one case, a dict, or several, a list): one row per case (a
  soil and a slope, in the report's order), with every number, string and boolean of the case;
  nested objects are flattened with dotted names (`totals.max_drawbar_pull`,
  `operating_point.slip`), arrays (`elements`, `statuses`, `warnings`) are left out, and null
  is NaN. SI units and radians, as in the JSON (docs/json.md);
- the JSON of `terramech.drive`: one row per step of the traverse (`t` [s], `x`, `y`, `z` [m],
  `roll`, `pitch`, `yaw` [rad], `speed` [m/s], `slip`, `power` [W], `energy` [J], ...), with
  each wheel's figures as `wheels.K.KEY` (K from 0 in the vehicle file's order:
  `wheels.0.normal_load` [N], `wheels.0.sinkage` [m], `wheels.0.soil`, ...)
  (docs/traverse.md).
"""

import numpy as np

_ARRAY_KEYS = ("valid", "immobilised")
_CASE_KEYS = ("vehicle", "soil", "slope", "totals", "operating_point")


def _pandas():
    try:
        import pandas
    except ImportError:
        raise ImportError("terramech.to_dataframe needs pandas (Debian: python3-pandas)") from None
    return pandas


def _is_array_result(result):
    return (isinstance(result, dict) and all(k in result for k in _ARRAY_KEYS)
            and all(isinstance(v, np.ndarray) for v in result.values()))


def _is_report_case(case):
    return isinstance(case, dict) and all(k in case for k in _CASE_KEYS)


def _is_drive_result(result):
    return (isinstance(result, dict) and isinstance(result.get("summary"), dict)
            and isinstance(result.get("steps"), list)
            and all(isinstance(s, dict) and "t" in s for s in result["steps"]))


def _step_row(step):
    """A step's scalars, and each wheel's under wheels.K.KEY."""
    row = _flatten(step, "", {})
    for k, wheel in enumerate(step.get("wheels", [])):
        _flatten(wheel, f"wheels.{k}.", row)
    return row


_MAX_DEPTH = 64  # dicts within dicts, as the module's converter allows (docs/python.md)


def _flatten(obj, prefix, row, within=()):
    """Adds obj's scalars to row, nested objects under dotted names; arrays are left out. A dict
    inside itself, or more than _MAX_DEPTH deep, is a ValueError naming where."""
    if len(within) >= _MAX_DEPTH:
        where = prefix.rstrip(".")[:80]
        raise ValueError(f"terramech.to_dataframe: result: {where}: nested deeper than "
                         f"{_MAX_DEPTH} levels")
    within = within + (id(obj),)
    for key, value in list(obj.items()):
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            if id(value) in within:
                raise ValueError(f"terramech.to_dataframe: result: {name[:80]}: a dict that "
                                 "contains itself")
            _flatten(value, name + ".", row, within)
        elif not isinstance(value, list):
            row[name] = np.nan if value is None else value
    return row


def _array_frame(pandas, result, inputs):
    shape = next(iter(result.values())).shape
    if any(v.shape != shape for v in result.values()):
        raise ValueError("terramech.to_dataframe: the result's arrays differ in shape")
    if inputs is not None and not isinstance(inputs, dict):
        raise ValueError("terramech.to_dataframe: inputs must be a dict of argument names to "
                         f"values, got {type(inputs).__name__}")
    columns = {}
    for name, value in (inputs or {}).items():
        if name in result:
            raise ValueError(f"terramech.to_dataframe: input {name!r} is also a result key")
        try:
            columns[name] = np.broadcast_to(np.asarray(value), shape).ravel()
        except ValueError:
            raise ValueError(f"terramech.to_dataframe: input {name!r} of shape "
                             f"{np.shape(value)} does not broadcast to the result's shape "
                             f"{shape}") from None
    for name, value in result.items():
        columns[name] = value.ravel()
    return pandas.DataFrame(columns)


def to_dataframe(result, inputs=None):
    """A pandas DataFrame of a `wheel`/`track` result, a `report`'s JSON or a `drive`'s.

    result: the dict of arrays that terramech.wheel or terramech.track returns (one row per
    element of the broadcast shape, C order), or what terramech.report returns (a dict or a
    list of dicts: one row per case), or what terramech.drive returns (one row per step, each
    wheel's figures as wheels.K.KEY). Units as in the result: SI and radians (sinkage [m],
    drawbar_pull [N], torque [N m], slope [rad], ...).
    inputs: for an array result only, an optional dict of the arguments to add as the first
    columns, e.g. {"diameter": d, "slip": slip} [m, -]; each must broadcast to the result's
    shape, and a name may not be one of the result's keys.
    Raises ImportError when pandas is missing and ValueError (one line) for anything else.
    """
    pandas = _pandas()
    if _is_array_result(result):
        return _array_frame(pandas, result, inputs)
    if _is_drive_result(result):
        if inputs is not None:
            raise ValueError("terramech.to_dataframe: inputs= applies to wheel and track "
                             "results only, not to a traverse")
        return pandas.DataFrame([_step_row(s) for s in result["steps"]])
    cases = [result] if isinstance(result, dict) else result
    if isinstance(cases, list) and cases and all(_is_report_case(c) for c in cases):
        if inputs is not None:
            raise ValueError("terramech.to_dataframe: inputs= applies to wheel and track "
                             "results only, not to a report")
        return pandas.DataFrame([_flatten(c, "", {}) for c in cases])
    raise ValueError("terramech.to_dataframe: expected the dict of terramech.wheel or "
                     "terramech.track, or what terramech.report or terramech.drive returns; got "
                     f"{type(result).__name__}")
