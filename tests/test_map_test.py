"""The map of sources to their tests (docs/testing.md) is true: every tracked source under src/ and
apps/ has a test file of its name or a row of the map, every test file a row names exists, and
every row's source matches a tracked file.

Usage: test_map_test.py ROOT [MAP]   (MAP: default ROOT/docs/testing.md). Prints one line per
problem and exits 1, or exits 0 in silence."""
import os
import re
import subprocess
import sys

SOURCE_ENDINGS = (".cpp", ".hpp", ".h", ".py")


def tracked_files(root):
    """The files git tracks that are in the working tree; every file below root outside a git
    checkout."""
    try:
        out = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True, check=True).stdout
        return sorted(f for f in out.splitlines() if os.path.exists(os.path.join(root, f)))
    except (OSError, subprocess.CalledProcessError):
        return sorted(os.path.relpath(os.path.join(d, f), root).replace(os.sep, "/")
                      for d, _, names in os.walk(root) for f in names)


def expand(pattern):
    """`a/cli.{hpp,cpp}` -> [a/cli.hpp, a/cli.cpp]; anything else as it is."""
    m = re.fullmatch(r"(.*)\{([^}]*)\}(.*)", pattern)
    return [m.group(1) + e + m.group(3) for e in m.group(2).split(",")] if m else [pattern]


def read_map(path):
    """The rows: (line number, the source patterns, the test files; [] for "none")."""
    rows = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if not line.startswith("| `") or len(cells) != 3:
                continue
            sources = [p for c in re.findall(r"`([^`]+)`", cells[0]) for p in expand(c)]
            tests = re.findall(r"`([^`]+)`", cells[1])
            rows.append((number, sources, tests))
    return rows


def names_of(source):
    """The names a source's own test file may have: its stem, and for a file of an experiment's
    folder src/experiments/<name>/, the folder's name."""
    parts = source.split("/")
    names = [os.path.splitext(parts[-1])[0]]
    if parts[:2] == ["src", "experiments"] and len(parts) == 4:
        names.append(parts[2])
    return names


def covers(pattern, source):
    return source.startswith(pattern) if pattern.endswith("/") else source == pattern


def problems(root, map_path):
    files = tracked_files(root)
    present = set(files)
    rows = read_map(map_path)
    out = []
    if not rows:
        out.append(f"{map_path}: no rows")
    for number, sources, tests in rows:
        for t in tests:
            if t not in present:
                out.append(f"{map_path}:{number}: the test file {t} does not exist")
        for p in sources:
            if not any(covers(p, f) for f in files):
                out.append(f"{map_path}:{number}: the source {p} matches no tracked file")
    for f in files:
        if not f.startswith(("src/", "apps/")) or not f.endswith(SOURCE_ENDINGS):
            continue
        if any(f"tests/{n}_test.cpp" in present or f"tests/python/test_{n}.py" in present for n in names_of(f)):
            continue
        if not any(covers(p, f) for _, sources, _ in rows for p in sources):
            out.append(f"{f}: no test file of its name (tests/<name>_test.cpp, tests/python/test_<name>.py) "
                       f"and no row in {os.path.relpath(map_path, root)}")
    return out


def main():
    if len(sys.argv) not in (2, 3):
        print("test_map_test.py: usage: test_map_test.py ROOT [MAP]", file=sys.stderr)
        return 2
    root = sys.argv[1]
    map_path = sys.argv[2] if len(sys.argv) == 3 else os.path.join(root, "docs", "testing.md")
    if not os.path.isfile(map_path):
        print(f"test_map_test.py: the map {map_path} is not a file", file=sys.stderr)
        return 2
    found = problems(root, map_path)
    for p in found:
        print(p)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
