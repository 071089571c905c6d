#!/usr/bin/env python3
"""Runs the bad-input corpus (tests/corpus/cases.json) against the command line.

Each case runs `plenoscene <run...>` in the corpus folder and must exit with its `exit` code
and, when it names a `message`, print that fragment on stderr; a case with `"stdout"` prints
that fragment on stdout, and one with `"silent": true` prints nothing on stderr. Every file a case writes is
scanned: text files must hold no nan, inf or JSON null where a number belongs, and binary PLY
files no non-finite float. Usage: run_corpus.py PLENOSCENE CORPUS_FOLDER
"""
import json
import os
import re
import struct
import subprocess
import sys
import tempfile

TEXT_SUFFIXES = (".csv", ".json", ".txt", ".md", ".hdr", ".obj")
NON_FINITE = re.compile(r"(?<![A-Za-z_])(-?nan|-?inf|infinity|null)(?![A-Za-z_])", re.IGNORECASE)
PLY_TYPES = {"float": "f", "float32": "f", "double": "d", "uchar": "B", "uint8": "B", "char": "b", "int8": "b",
             "ushort": "H", "uint16": "H", "short": "h", "int16": "h", "uint": "I", "uint32": "I", "int": "i",
             "int32": "i"}


def scan_text(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            if line.lstrip().startswith("#") and not path.endswith(".json"):
                continue  # comment lines carry provenance text, not values
            match = NON_FINITE.search(line)
            if match:
                return f"{path}:{number}: '{match.group(1)}' where a value belongs"
    return None


def scan_ply(path):
    """Checks every float property of a binary little-endian PLY for finiteness."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header\n")
    if end < 0:
        return f"{path}: no PLY header"
    elements = []
    for line in data[:end].decode("ascii", "replace").splitlines():
        words = line.split()
        if words[:1] == ["element"]:
            elements.append((words[1], int(words[2]), []))
        elif words[:1] == ["property"]:
            elements[-1][2].append(words[1:])
    offset = end + len(b"end_header\n")
    for name, count, properties in elements:
        for item in range(count):
            for prop in properties:
                if prop[0] == "list":
                    (n,) = struct.unpack_from("<" + PLY_TYPES[prop[1]], data, offset)
                    offset += struct.calcsize(PLY_TYPES[prop[1]]) + n * struct.calcsize(PLY_TYPES[prop[2]])
                    continue
                code = PLY_TYPES[prop[0]]
                (value,) = struct.unpack_from("<" + code, data, offset)
                offset += struct.calcsize(code)
                if code in "fd" and (value != value or value in (float("inf"), float("-inf"))):
                    return f"{path}: {name} {item}, property {prop[1]} is {value}"
    return None


def scan_file(path):
    if path.endswith(".ply"):
        return scan_ply(path)
    return scan_text(path) if path.endswith(TEXT_SUFFIXES) else None


def scan_outputs(paths):
    """The first problem in the files at or under `paths`, or None."""
    for top in paths:
        files = [top] if os.path.isfile(top) else [os.path.join(r, n) for r, _, ns in os.walk(top) for n in ns]
        for path in files:
            problem = scan_file(path)
            if problem:
                return problem
    return None


def main():
    cli, corpus = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    with open(os.path.join(corpus, "cases.json"), encoding="utf-8") as f:
        cases = json.load(f)["cases"]
    failures = 0
    with tempfile.TemporaryDirectory(prefix="plenoscene_corpus_") as shared:
        for index, case in enumerate(cases):
            out = os.path.join(shared, f"case_{index:02d}")
            os.makedirs(out)
            args = [a.replace("{out}", out).replace("{shared}", shared) for a in case["run"]]
            result = subprocess.run([cli] + args, cwd=corpus, capture_output=True, text=True, timeout=600)
            problems = []
            if result.returncode != case["exit"]:
                problems.append(f"exit {result.returncode}, expected {case['exit']}")
            if "message" in case and case["message"] not in result.stderr:
                problems.append(f"stderr lacks {case['message']!r}")
            if "stdout" in case and case["stdout"] not in result.stdout:
                problems.append(f"stdout lacks {case['stdout']!r}")
            if case.get("silent") and result.stderr:
                problems.append("stderr is not empty")
            scanned = scan_outputs([out] + [a for a in args if a.startswith(shared)])
            if scanned:
                problems.append(scanned)
            status = "ok  " if not problems else "FAIL"
            print(f"{status} {case['name']}: plenoscene {' '.join(case['run'])}")
            if problems:
                failures += 1
                for p in problems:
                    print(f"     {p}")
                print("     stderr: " + result.stderr.strip().replace("\n", "\n             "))
    print(f"{len(cases) - failures} of {len(cases)} corpus cases behave as documented")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
