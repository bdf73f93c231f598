#!/usr/bin/env python3
"""Layer order of includes (docs/DESIGN.md §8): a file in src/hairgan/<layer>/ may include
"hairgan/<other>/..." only when <other> is the same layer or one below it. The order is read from
CMakeLists.txt's HAIRGAN_LAYERS (bottom to top), with cli on top. Tests beside the code follow the
same rule. Exit status 1 and one line per offending include when any breaks it.

Usage: check_include_layers.py SOURCE_DIR"""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "."
cmake = open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8").read()
match = re.search(r"set\(HAIRGAN_LAYERS ([^)]*)\)", cmake)
if not match:
    sys.exit("check_include_layers: no set(HAIRGAN_LAYERS ...) in CMakeLists.txt")
order = match.group(1).split() + ["cli"]
rank = {layer: i for i, layer in enumerate(order)}

include = re.compile(r'^\s*#\s*include\s+"hairgan/([a-z_]+)/')
src = os.path.join(root, "src", "hairgan")
bad, files = [], 0
for layer in sorted(os.listdir(src)):
    folder = os.path.join(src, layer)
    if not os.path.isdir(folder):
        continue
    if layer not in rank:
        bad.append(f"src/hairgan/{layer}/: a folder that is not in HAIRGAN_LAYERS")
        continue
    for dirpath, _, names in os.walk(folder):
        for name in sorted(names):
            if not name.endswith((".h", ".cc", ".in")):
                continue
            path = os.path.join(dirpath, name)
            files += 1
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    m = include.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    if target not in rank:
                        bad.append(f"{os.path.relpath(path, root)}:{number}: includes unknown layer '{target}'")
                    elif rank[target] > rank[layer]:
                        bad.append(f"{os.path.relpath(path, root)}:{number}: {layer} includes "
                                   f"{target}, a layer above it (order: {' '.join(order)})")
for line in bad:
    print(line)
print(f"{files} files checked against the layer order {' '.join(order)}: "
      f"{len(bad)} include(s) out of order")
sys.exit(1 if bad else 0)
