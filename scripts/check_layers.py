#!/usr/bin/env python3
"""Checks that every file of a layer of lib/ includes only headers of its own layer and of
the layers it depends on, directly or through others, as lib/CMakeLists.txt declares them
with plenoscene_layer(<folder> LAYERS <lower layers> ...). Also checks that the declared
layers form no cycle and that every folder of lib/ is a declared layer.

Usage: check_layers.py LIB_DIR   (exit 0: all includes allowed; 1: a list of violations)
"""
import pathlib
import re
import sys

LAYER_CALL = re.compile(r"^plenoscene_layer\((\w+)([^)]*)\)", re.MULTILINE)
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"/]+)/[^"]+"', re.MULTILINE)
KEYWORDS = {"LAYERS", "PUBLIC", "PRIVATE"}


def declared_layers(cmake_text):
    """{layer: [layers it names after LAYERS]} in declaration order."""
    layers = {}
    for name, arguments in LAYER_CALL.findall(cmake_text):
        words = arguments.split()
        lower = []
        if "LAYERS" in words:
            for word in words[words.index("LAYERS") + 1:]:
                if word in KEYWORDS:
                    break
                lower.append(word)
        layers[name] = lower
    return layers


def closure(layers, name, visiting=()):
    """Every layer `name` may use, itself included; raises ValueError on a cycle."""
    if name in visiting:
        raise ValueError("layers depend on each other in a cycle: " + " -> ".join(visiting + (name,)))
    allowed = {name}
    for lower in layers.get(name, []):
        if lower not in layers:
            raise ValueError(f"layer '{name}' names '{lower}', which is not a declared layer")
        allowed |= closure(layers, lower, visiting + (name,))
    return allowed


def violations(lib_dir):
    lib = pathlib.Path(lib_dir)
    layers = declared_layers((lib / "CMakeLists.txt").read_text())
    found = []
    for folder in sorted(p for p in lib.iterdir() if p.is_dir()):
        if folder.name not in layers:
            found.append(f"{folder}: a folder of lib/ that lib/CMakeLists.txt declares as no layer")
    for name in layers:
        try:
            allowed = closure(layers, name)
        except ValueError as error:
            return found + [str(error)]
        for source in sorted((lib / name).glob("*")):
            if source.suffix not in (".h", ".cpp"):
                continue
            text = source.read_text()
            for match in INCLUDE.finditer(text):
                included = match.group(1)
                if included in layers and included not in allowed:
                    line = text.count("\n", 0, match.start()) + 1
                    found.append(f"{source}:{line}: layer '{name}' includes a header of layer '{included}', "
                                 f"which it does not depend on (it may use: {', '.join(sorted(allowed))})")
    return found


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    found = violations(sys.argv[1])
    for line in found:
        print(line)
    if not found:
        print("every include of lib/ is of its own layer or of a layer below it")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
