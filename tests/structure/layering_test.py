#!/usr/bin/env python3
"""The layering, enforced: every `#include "LAYER/..."` in src/<layer>/ names its own layer or one
the layer's CMake target depends on (directly or through the targets it links). Every target's
include directory is src/, so the compiler would accept any include, and the linker catches a
wrong one only for non-inline symbols; this test catches the rest (templates, inline functions,
types used only in headers). It also checks that the dependency graph has no cycle and that
README.md's layout names every layer.

usage: layering_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

TARGET_LINK = re.compile(r"target_link_libraries\(\s*(\S+)(.*?)\)", re.S)
OWN_LIBRARY = re.compile(r"derivcheck::([a-z]+)")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/', re.M)


def declared_dependencies(src: pathlib.Path) -> dict:
    """layer -> the derivcheck layers its library links (the executable's links count for cli)."""
    deps = {}
    for cmake in sorted(src.glob("*/CMakeLists.txt")):
        layer = cmake.parent.name
        linked = set()
        for _target, args in TARGET_LINK.findall(cmake.read_text()):
            linked |= set(OWN_LIBRARY.findall(args))
        linked.discard("derivcheck")  # the executable's alias, not a layer
        linked.discard(layer)
        deps[layer] = linked
    return deps


def closure(deps: dict, layer: str, seen=None) -> set:
    seen = set() if seen is None else seen
    for d in deps.get(layer, ()):
        if d not in seen:
            seen.add(d)
            closure(deps, d, seen)
    return seen


def cycles(deps: dict) -> list:
    return sorted(layer for layer in deps if layer in closure(deps, layer))


def include_violations(src: pathlib.Path, deps: dict) -> list:
    out = []
    for layer in sorted(deps):
        allowed = closure(deps, layer) | {layer}
        for path in sorted((src / layer).rglob("*")):
            if path.suffix not in (".h", ".cpp"):
                continue
            text = path.read_text(encoding="utf-8")
            for m in INCLUDE.finditer(text):
                target = m.group(1)
                if (src / target).is_dir() and target not in allowed:
                    line = text.count("\n", 0, m.start()) + 1
                    out.append(f"{path.relative_to(src.parent)}:{line}: includes {target}/, "
                               f"but {layer} depends only on {', '.join(sorted(allowed - {layer})) or 'nothing'}")
    return out


def undocumented_layers(root: pathlib.Path, deps: dict) -> list:
    readme = (root / "README.md").read_text(encoding="utf-8")
    return [layer for layer in sorted(deps) if f"src/{layer}/" not in readme]


def main() -> int:
    root = pathlib.Path(sys.argv[1])
    src = root / "src"
    deps = declared_dependencies(src)
    problems = include_violations(src, deps)
    problems += [f"src/{layer}/CMakeLists.txt: {layer} depends on itself through {sorted(closure(deps, layer))}"
                 for layer in cycles(deps)]
    problems += [f"README.md: the layout does not name src/{layer}/" for layer in undocumented_layers(root, deps)]
    for p in problems:
        print(p)
    if not problems:
        total = sum(1 for _ in src.rglob("*.[ch]*"))
        print(f"layering: {len(deps)} layers, {total} files, every include is downward")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
