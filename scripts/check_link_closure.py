#!/usr/bin/env python3
"""Checks a library target's link closure as `cmake --graphviz` draws it: configures the
source tree into a temporary folder, reads the graph of TARGET and fails when any library
in it matches a forbidden name (case-insensitive substring).

Usage: check_link_closure.py SOURCE_DIR TARGET FORBIDDEN...
Example: check_link_closure.py . plenoscene_query embree plenoscene_trace plenoscene_irradiance
"""
import pathlib
import re
import subprocess
import sys
import tempfile

LABEL = re.compile(r'label\s*=\s*"([^"\\]*)')


def closure_of(source_dir, target):
    with tempfile.TemporaryDirectory(prefix="plenoscene-graphviz-") as build:
        graph = pathlib.Path(build) / "graph" / "deps.dot"
        graph.parent.mkdir()
        subprocess.run(["cmake", "-S", source_dir, "-B", build, f"--graphviz={graph}"],
                       check=True, stdout=subprocess.DEVNULL)
        target_graph = graph.with_name(f"deps.dot.{target}")
        if not target_graph.exists():
            raise SystemExit(f"cmake --graphviz wrote no graph for target '{target}' ({target_graph})")
        return sorted(set(LABEL.findall(target_graph.read_text())))


def main():
    if len(sys.argv) < 4:
        print(__doc__.strip().splitlines()[-2], file=sys.stderr)
        return 2
    source_dir, target, forbidden = sys.argv[1], sys.argv[2], [f.lower() for f in sys.argv[3:]]
    libraries = closure_of(source_dir, target)
    found = [lib for lib in libraries if any(f in lib.lower() for f in forbidden)]
    print(f"{target} links: {', '.join(libraries)}")
    for lib in found:
        print(f"{target} must not link '{lib}'")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
