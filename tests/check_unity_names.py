#!/usr/bin/env python3
"""The library and the tool are compiled in unity batches (TERRAMECH_UNITY_BUILD): the .cpp
files of a batch share one translation unit, so a name one file defines in its anonymous
namespace is visible to the files after it. Two such names collide (a redefinition) or, worse,
overload each other (a call in one file picking the other's function). Which files share a batch
changes as files are added, so no two .cpp files of one target may define the same name at the
top of an anonymous namespace. Run by ctest:
    check_unity_names.py SOURCE_DIR        (exit 1 and the clashes when there are any)
    check_unity_names.py --self-test       (the check finds a planted clash)
"""
import collections
import pathlib
import re
import sys
import tempfile

# A definition at the start of a line: a type, an alias, or a variable or function (the last
# identifier before "(", "=", "[", "{" or ";").
_TYPE = re.compile(r"^(?:struct|class|enum class|enum|union)\s+(\w+)")
_ALIAS = re.compile(r"^using\s+(\w+)\s*=")
_VALUE = re.compile(
    r"^(?:template\s*<[^>]*>\s*)?(?:(?:static|inline|constexpr|const|thread_local|"
    r"\[\[nodiscard\]\])\s+)*[\w:<>,\s*&]+?[\s*&](\w+)\s*(?:\(|=|\[|\{|;)")


def anonymous_names(path):
    """The names defined at the top level of the anonymous namespaces of one file."""
    names = set()
    inside = False
    for line in path.read_text(encoding="utf-8").splitlines():
        if re.match(r"^namespace \{", line):
            inside = True
            continue
        if re.match(r"^\}  // namespace$", line):
            inside = False
            continue
        if not inside or not line or line[0] in " }/#":
            continue
        m = _TYPE.match(line) or _ALIAS.match(line) or _VALUE.match(line)
        if m:
            names.add(m.group(1))
    return names


def clashes(folder):
    """{name: [files]} for every name defined in more than one .cpp file under `folder`."""
    where = collections.defaultdict(list)
    for f in sorted(pathlib.Path(folder).rglob("*.cpp")):
        for name in anonymous_names(f):
            where[name].append(str(f))
    return {n: fs for n, fs in where.items() if len(fs) > 1}


def self_test():
    with tempfile.TemporaryDirectory() as d:
        a = pathlib.Path(d, "a.cpp")
        b = pathlib.Path(d, "b.cpp")
        a.write_text("namespace x {\nnamespace {\nconstexpr double kInf = 1.0;\n"
                     "std::string cell(double v) {\n  return {};\n}\n}  // namespace\n}\n")
        b.write_text("namespace {\nstruct Table {};\nstd::string cell(int v) {\n  return {};\n"
                     "}\n}  // namespace\nint kInf = 0;\n")
        found = clashes(d)
        if set(found) != {"cell"}:
            print(f"check_unity_names: self-test expected the clash 'cell', found {sorted(found)}")
            return 1
    print("check_unity_names: self-test found the planted clash")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print("usage: check_unity_names.py SOURCE_DIR | --self-test", file=sys.stderr)
        return 2
    status = 0
    for target in ("lib/src", "cli"):
        for name, files in sorted(clashes(pathlib.Path(argv[1], target)).items()):
            print(f"{target}: '{name}' is defined in the anonymous namespace of {', '.join(files)}"
                  " (one unity batch may hold them all: rename or share it)")
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
