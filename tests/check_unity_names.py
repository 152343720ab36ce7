#!/usr/bin/env python3
"""The library and the tool are compiled in unity batches (TERRAMECH_UNITY_BUILD): the .cpp
files of a batch share one translation unit, so a name one file defines in its anonymous
namespace is visible to the files after it. Two such names collide (a redefinition) or, worse,
overload each other (a call in one file picking the other's function). Which files share a batch
changes as files are added, so no two .cpp files of one target may define the same name at the
top of an anonymous namespace (or as a file-scope static), nor bring in by a using-declaration a
name another file defines so. Run by ctest:
    check_unity_names.py SOURCE_DIR        (exit 1 and the clashes when there are any)
    check_unity_names.py --self-test       (the check finds a planted clash)
"""
import collections
import pathlib
import re
import sys
import tempfile

# A definition at the start of a line: a type, an alias, or a variable or function (the last
# identifier before "(", "=", "[", "{" or ";"), after any attributes and specifiers.
_TYPE = re.compile(r"^(?:struct|class|enum class|enum|union)\s+(\w+)")
_ALIAS = re.compile(r"^using\s+(\w+)\s*=")
_VALUE = re.compile(
    r"^(?:template\s*<[^>]*>\s*)?(?:(?:static|inline|constexpr|const|thread_local|"
    r"\[\[[^\]]*\]\])\s+)*[\w:<>,\s*&]+?[\s*&](\w+)\s*(?:\(|=|\[|\{|;)")
# A using-declaration (`using detail::Table;`), which brings a name into its namespace for every
# later file of the batch.
_USING = re.compile(r"^using\s+(?!namespace\b)[\w:]*::(\w+)\s*;")
# A raw string literal (embedded scripts), not code.
_RAW = re.compile(r'R"([^(\s]*)\(.*?\)\1"', re.S)


def names_of(path):
    """(defined, imported) names of one file: those defined at the top of its anonymous
    namespaces or as file-scope `static` functions and variables, and those its using-declarations
    bring in, with what they name."""
    defined = set()
    imported = {}
    inside = False
    text = _RAW.sub('""', path.read_text(encoding="utf-8"))
    for line in text.splitlines():
        if re.match(r"^namespace \{", line):
            inside = True
            continue
        if re.match(r"^\}  // namespace$", line):
            inside = False
            continue
        if not line or line[0] in " }/#":
            continue
        m = _USING.match(line)
        if m:
            imported[m.group(1)] = line.strip()
            continue
        if not inside and not line.startswith("static "):
            continue
        m = _TYPE.match(line) or _ALIAS.match(line) or _VALUE.match(line)
        if m:
            defined.add(m.group(1))
    return defined, imported


def clashes(folder):
    """{name: [files]} for every name that one .cpp file under `folder` defines in its anonymous
    namespace (or file-scope static) and another defines too or brings in by a using-declaration.
    Raises FileNotFoundError when `folder` holds no .cpp file."""
    files = sorted(pathlib.Path(folder).rglob("*.cpp"))
    if not files:
        raise FileNotFoundError(f"no .cpp file under {folder}")
    defined = collections.defaultdict(list)
    imported = collections.defaultdict(list)
    for f in files:
        d, u = names_of(f)
        for name in d:
            defined[name].append(str(f))
        for name in u:
            imported[name].append(str(f))
    out = {}
    for name, where in defined.items():
        others = [f for f in imported.get(name, []) if f not in where]
        if len(where) + len(others) > 1:
            out[name] = where + others
    return out


def self_test():
    """Plants one clash of each kind the check claims to find, and names that must not clash."""
    files = {
        "a.cpp": "namespace x {\nnamespace {\nconstexpr double kInf = 1.0;\n"
                 "std::string cell(double v) {\n  return {};\n}\nstruct Table {};\n"
                 "template <class F>\nvoid guarded(F&& f) {}\n"
                 "[[noreturn]] void damaged(const char* why) {}\n}  // namespace\n"
                 "static int counter(int k) { return k; }\n}\n",
        "b.cpp": "namespace {\nconstexpr double kInf = 2.0;\nstd::string cell(int v) {\n"
                 "  return {};\n}\ntemplate <class F>\nint guarded(F&& f) {\n  return 0;\n}\n"
                 "[[noreturn]] void damaged(int code) {}\n}  // namespace\n"
                 "static int counter(double k) { return 0; }\nusing detail::Table;\n"
                 "int kShared = 0;\nconst char* kScript = R\"(\nint sdir = 0;\n)\";\n",
        "c.cpp": "namespace {\nint sdir = 1;\n}  // namespace\nint kShared = 1;\n",
    }
    expected = {"kInf", "cell", "Table", "guarded", "damaged", "counter"}
    with tempfile.TemporaryDirectory() as d:
        for name, text in files.items():
            pathlib.Path(d, name).write_text(text)
        found = set(clashes(d))
        try:
            clashes(pathlib.Path(d, "empty"))
            empty_refused = False
        except FileNotFoundError:
            empty_refused = True
    if found != expected or not empty_refused:
        print(f"check_unity_names: self-test expected the clashes {sorted(expected)}, found "
              f"{sorted(found)}; a folder with no .cpp file refused: {empty_refused}")
        return 1
    print(f"check_unity_names: self-test found the {len(expected)} planted clashes")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print("usage: check_unity_names.py SOURCE_DIR | --self-test", file=sys.stderr)
        return 2
    status = 0
    for target in ("lib/src", "cli"):
        try:
            found = clashes(pathlib.Path(argv[1], target))
        except FileNotFoundError as e:
            print(f"check_unity_names: {e}")
            return 1
        for name, files in sorted(found.items()):
            print(f"{target}: '{name}' is defined in the anonymous namespace of {', '.join(files)}"
                  " (one unity batch may hold them all: rename or share it)")
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
