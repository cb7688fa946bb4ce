#!/usr/bin/env python3
"""Checks that the folders include one another as their CMake libraries link.

Each folder of C++ code is one library `hexcp_<folder>` in CMakeLists.txt. A
file of folder X may include a header of folder Y only if X's library links
Y's, directly or through another of hexcp's libraries: an include the build
does not allow (an upward one, or one across rooms) is an error here, as a call
would be at link time. Eigen may be included in geometry/ only; Gecode not in
mesh/, geometry/, symmetry/, shelling/ or construct/.

  scripts/layering.py SOURCE_DIR      exit 0 if every include is allowed
"""
import re
import sys
from pathlib import Path

LINK = re.compile(r"target_link_libraries\(\s*(hexcp_\w+)\s+([^)]*)\)", re.S)
INCLUDE = re.compile(r'^\s*#\s*include\s+[<"]([^>"]+)[>"]', re.M)
NO_GECODE = {"mesh", "geometry", "symmetry", "shelling", "construct"}


def library_links(cmake_text):
    """hexcp_<x> -> the hexcp libraries it links (any visibility)."""
    links = {}
    for target, args in LINK.findall(cmake_text):
        deps = {a for a in args.split() if a.startswith("hexcp_")}
        links.setdefault(target, set()).update(deps)
    return links


def closure(target, links):
    seen, todo = set(), [target]
    while todo:
        t = todo.pop()
        for d in links.get(t, ()):
            if d not in seen:
                seen.add(d)
                todo.append(d)
    return seen


def check(root):
    links = library_links((root / "CMakeLists.txt").read_text())
    folders = {t[len("hexcp_"):] for t in links if (root / t[len("hexcp_"):]).is_dir()}
    errors = []
    for folder in sorted(folders):
        allowed = {folder} | {d[len("hexcp_"):] for d in closure("hexcp_" + folder, links)}
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in (".cpp", ".hpp", ".hh", ".h"):
                continue
            text = path.read_text(errors="replace")
            for line_no, inc in ((text[: m.start()].count("\n") + 1, m.group(1)) for m in INCLUDE.finditer(text)):
                where = f"{path.relative_to(root)}:{line_no}"
                top = inc.split("/")[0]
                if top in folders and top not in allowed:
                    errors.append(f"{where}: includes {inc}, but hexcp_{folder} does not link hexcp_{top}")
                if top == "Eigen" and folder != "geometry":
                    errors.append(f"{where}: includes {inc}: Eigen is private to geometry/")
                if top == "gecode" and folder in NO_GECODE:
                    errors.append(f"{where}: includes {inc}: {folder}/ has no Gecode")
    return folders, errors


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = Path(sys.argv[1])
    folders, errors = check(root)
    for e in errors:
        print(e)
    if not folders:
        print(f"{root}/CMakeLists.txt: no hexcp_<folder> library found")
        return 1
    print(f"layering: {len(folders)} folders, {len(errors)} includes their libraries do not allow")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
