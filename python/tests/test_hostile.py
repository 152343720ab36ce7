"""Hostile Python data: cycles, deep nesting, huge shared trees and odd arrays give a one-line
ValueError (or TypeError) that names the argument, never a crash, a hang or a silent guess.

A case that crashed the interpreter once runs in a child Python, so that a segfault is this
test's failure and not the end of the test run."""

import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import terramech


def run_child(code, timeout=60):
    """Runs `code` in a child Python; returns its exit status and its output. A crash is a
    negative status (the signal), a hang a failed test."""
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=timeout, env=os.environ)
    return done.returncode, done.stdout + done.stderr


def value_error_of(code):
    """The one-line message of the ValueError that `code` (after `import terramech`) raises in
    a child Python."""
    body = textwrap.indent(textwrap.dedent(code).strip(), "    ")
    rc, out = run_child("import terramech\ntry:\n" + body + "\nexcept ValueError as e:\n"
                        "    print('ValueError:', e)\nelse:\n    print('no error')\n")
    assert rc == 0, f"rc {rc}: {out}"
    lines = out.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("ValueError: "), out
    return lines[0][len("ValueError: "):]


def test_a_study_that_contains_itself_is_refused_naming_where():
    message = value_error_of("d = {'id': 'x'}; d['variables'] = {'inner': d}; terramech.synth(d)")
    assert message == ("study: variables.inner: a dict that contains itself (it is study); "
                       "give a tree")
    message = value_error_of("s = ['0 deg']; s.append(s); terramech.synth({'slopes': s})")
    assert message == "study: slopes[1]: a list that contains itself (it is slopes); give a tree"


def test_a_study_nested_30000_deep_is_refused_at_64_levels():
    message = value_error_of("""
d = {}
for _ in range(30000):
    d = {"a": d}
terramech.synth(d)""")
    assert message.startswith("study: a.a.a.") and message.endswith(
        ": nested deeper than 64 levels of dicts and lists")


def test_64_levels_are_converted_and_65_are_not():
    def nested(levels):
        d = "leaf"
        for _ in range(levels - 1):
            d = [d]
        return {"id": d}

    # 64 levels reach the study's own checks (which refuse the id for another reason).
    with pytest.raises(ValueError) as e:
        terramech.synth(nested(64))
    assert "nested deeper" not in str(e.value)
    with pytest.raises(ValueError) as e:
        terramech.synth(nested(65))
    path = "id" + "[0]" * 63  # the 65th level, cut to 80 characters in the message
    assert str(e.value) == (f"study: {path[:38]}...{path[-39:]}: nested deeper than 64 levels "
                            "of dicts and lists")


def test_a_list_shared_at_every_level_is_refused_by_its_size_not_expanded():
    # 2^40 values if expanded: the old converter never returned.
    message = value_error_of("""
x = [0]
for _ in range(40):
    x = [x, x]
terramech.synth({"slopes": x})""")
    assert message.startswith("study: slopes[0][0]") and message.endswith(
        ": more than 1000000 values")


def test_a_shared_but_acyclic_list_is_not_a_cycle():
    shared = ["0 deg", "10 deg"]
    with pytest.raises(ValueError) as e:
        terramech.synth({"slopes": shared, "soils": [shared]})
    assert "contains itself" not in str(e.value)


@pytest.mark.parametrize("key, given", [((1, 2), "a tuple"), (None, "a NoneType"),
                                        (1.5, "a float")])
def test_a_study_key_must_be_a_string(key, given):
    with pytest.raises(ValueError) as e:
        terramech.synth({"variables": {key: 1}})
    assert str(e.value) == f"study: variables: a key must be a string, got {given}"


def test_a_huge_whole_number_in_a_study_is_named_not_printed():
    with pytest.raises(ValueError) as e:
        terramech.synth({"id": 10 ** 5000})
    assert str(e.value) == ("study: id: the whole number of more than 4300 digits is out of "
                            "range (at most 19 digits)")


def test_a_key_that_empties_its_dict_when_named_is_refused_unread():
    # The old converter called str() on the key while iterating the dict over borrowed
    # references: the key's __str__ freed the value it was about to read.
    message = value_error_of("""
class Key:
    def __str__(self):
        victim.clear()
        return "k"
victim = {Key(): [object()]}
terramech.synth({"variables": victim})""")
    assert message == "study: variables: a key must be a string, got a Key"


FLAT = np.zeros((40, 40))
DRIVE = dict(soil="marssim-sand", cell_size=0.1, start=(2.0, 2.0), distance=0.2)


def one_line_value_error(call):
    with pytest.raises(ValueError) as e:
        call()
    assert "\n" not in str(e.value)
    return str(e.value)


def test_an_empty_option_value_is_refused_not_read_as_the_next_option():
    # Before, `--model=` took the module's own `--format=json` as its value: the text output
    # was then read as JSON.
    assert one_line_value_error(lambda: terramech.drive("curiosity", FLAT, **DRIVE, model="")) \
        == "model: must not be an empty string (None leaves it unset)"
    assert one_line_value_error(lambda: terramech.mfp(diagonal="")) == \
        "diagonal: must not be an empty string (None leaves it unset)"
    assert one_line_value_error(lambda: terramech.fit(
        "ding2011-simulant", "x.csv", ["shear.cohesion"], fix={"shear.friction_angle": ""})) == \
        "fix: must not be an empty string (None leaves it unset)"
    # The arguments the module passes as options itself: an empty path or id.
    assert one_line_value_error(lambda: terramech.compare("ding2011-simulant", "")) == \
        'data: must be a path, got ""'
    assert one_line_value_error(
        lambda: terramech.drive("curiosity", FLAT, **dict(DRIVE, soil=""))) == \
        'soil: must be a Soil (terramech.load_soil), an id or a path, got ""'
    assert one_line_value_error(lambda: terramech.terrain_traversability(FLAT, "", soil="x",
                                                                         cell_size=0.1)) == \
        'vehicle: must be a Vehicle (terramech.load_vehicle), an id or a path, got ""'


@pytest.mark.parametrize("dtype, given", [(bool, "bools"), (complex, "complex numbers"),
                                          (str, "strings"), (object, "dtype object")])
def test_heights_must_be_real_numbers(dtype, given):
    heights = FLAT.astype(dtype)
    message = f"heights must be real numbers [m] (an integer or float array), got {given}"
    assert one_line_value_error(lambda: terramech.drive("curiosity", heights, **DRIVE)) == \
        "terrain: " + message
    assert one_line_value_error(lambda: terramech.terrain_stats(heights, cell_size=0.1)) == \
        "dem: " + message
    assert one_line_value_error(lambda: terramech.terrain_stats(
        {"heights": heights, "cell_size": 0.1})) == "dem: " + message
    assert one_line_value_error(lambda: terramech.terrain_traversability(
        heights, "curiosity", soil="marssim-sand", cell_size=0.1)) == "dem: " + message


def test_integer_heights_are_heights():
    ints = np.zeros((64, 64), dtype=np.int16)
    assert terramech.terrain_stats(ints, cell_size=0.1) == terramech.terrain_stats(
        ints.astype(float), cell_size=0.1)


def test_a_2d_slope_array_is_refused_not_flattened():
    for slope, shape in ((np.zeros((2, 3)), "(2, 3)"), ([[0.1], [0.2]], "(2, 1)")):
        assert one_line_value_error(
            lambda: terramech.report("apollo-lrv", "lunar-regolith", slope=slope)) == \
            f"slope: must be a number or a 1-D list of numbers [rad], got the shape {shape}"
    cases = terramech.report("apollo-lrv", "lunar-regolith", slope=np.array([0.1, 0.2]))
    assert [c["slope"] for c in cases] == [0.1, 0.2]


def test_a_list_inside_an_option_list_is_refused_not_joined():
    assert one_line_value_error(lambda: terramech.drive(
        "curiosity", FLAT, **dict(DRIVE, start=np.array([[2.0, 2.0]])))) == \
        "start: each value must be a number or a string, got a list"


def test_a_list_that_contains_itself_is_refused_wherever_a_list_is_read():
    looped = [0.1]
    looped.append(looped)
    for call, name in (
            (lambda: terramech.report("apollo-lrv", "lunar-regolith", slope=looped), "slope"),
            (lambda: terramech.wheel("lunar-regolith", looped, 0.2, 100.0), "diameter"),
            (lambda: terramech.terrain_stats(looped, cell_size=0.1), "dem"),
            (lambda: terramech.drive("curiosity", FLAT, **dict(DRIVE, start=looped)), "start")):
        assert one_line_value_error(call).startswith(name + ": ")


def test_to_dataframe_refuses_a_report_case_that_contains_itself(monkeypatch):
    # No pandas needed: the rows are checked before a DataFrame is made.
    import terramech.dataframe as dataframe
    monkeypatch.setattr(dataframe, "_pandas", lambda: type("pandas", (), {
        "DataFrame": staticmethod(lambda rows: rows)}))
    case = terramech.report("apollo-lrv", "lunar-regolith")
    assert terramech.to_dataframe(case)[0]["totals.max_drawbar_pull"] == \
        case["totals"]["max_drawbar_pull"]
    case["totals"]["again"] = case
    assert one_line_value_error(lambda: terramech.to_dataframe(case)) == \
        "terramech.to_dataframe: result: totals.again: a dict that contains itself"
    deep = terramech.report("apollo-lrv", "lunar-regolith")
    inner = deep["totals"]
    for _ in range(100):
        inner["x"] = {}
        inner = inner["x"]
    assert one_line_value_error(lambda: terramech.to_dataframe(deep)).endswith(
        ": nested deeper than 64 levels")


def test_a_study_path_too_long_or_with_a_nul_is_a_value_error():
    # The fuzz of test_fuzz_conversions.py found the first: a RuntimeError (filesystem_error).
    assert one_line_value_error(lambda: terramech.synth("a" * 300)) == \
        'study: no study file "' + "a" * 300 + '"'
    assert one_line_value_error(lambda: terramech.synth("examples/x.yaml\0junk")) == \
        "study: a path cannot hold a NUL character"


def test_a_list_shared_at_every_level_is_refused_where_numbers_are_read():
    shared = [0.5]
    for _ in range(40):
        shared = [shared, shared]
    for call, name in (
            (lambda: terramech.wheel("lunar-regolith", shared, 0.2, 100.0), "diameter"),
            (lambda: terramech.track("lunar-regolith", 1.0, shared, 100.0), "width"),
            (lambda: terramech.report("apollo-lrv", "lunar-regolith", slope=shared), "slope"),
            (lambda: terramech.terrain_stats(shared, cell_size=0.1), "dem")):
        assert one_line_value_error(call) == f"{name}: lists nested deeper than 32 levels"
    wide = [0.5]
    for _ in range(30):
        wide = [wide, wide]  # 30 levels of 2: 2^30 values
    assert one_line_value_error(lambda: terramech.wheel("lunar-regolith", wide, 0.2, 100.0)) == \
        "diameter: more than 67108864 values in its lists"
