#!/usr/bin/env python3
"""The layering, enforced: every `#include "LAYER/FILE"` in src/ names a file of the including
file's own CMake target or of a target it links (directly or through the targets those link).
A file belongs to the target that lists it (a header: the target of its .cpp, else the
folder's main target derivcheck_<folder>). Every target's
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
TARGET_DEF = re.compile(r"add_(?:library|executable)\(\s*(\S+)(.*?)\)", re.S)
OWN_LIBRARY = re.compile(r"derivcheck(?:::|_)([a-z_]+)")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+/[A-Za-z0-9_/.]+)"', re.M)


def target_name(token: str) -> str:
    """derivcheck::check and derivcheck_check are the same target, derivcheck_check."""
    m = OWN_LIBRARY.fullmatch(token)
    return "derivcheck_" + m.group(1) if m else token


def targets(src: pathlib.Path):
    """(sources: file -> target, deps: target -> the project targets it links, folders: target -> folder)."""
    sources, deps, folders = {}, {}, {}
    for cmake in sorted(src.glob("*/CMakeLists.txt")):
        folder = cmake.parent.name
        text = cmake.read_text()
        for name, args in TARGET_DEF.findall(text):
            if "ALIAS" in args or "INTERFACE" in args:
                continue
            deps.setdefault(name, set())
            folders[name] = folder
            for f in args.split():
                if f.endswith(".cpp"):
                    sources[f"{folder}/{f}"] = name
        for name, args in TARGET_LINK.findall(text):
            linked = {target_name(t) for t in re.findall(r"derivcheck(?:::|_)[a-z_]+", args)}
            deps.setdefault(name, set()).update(linked - {"derivcheck_derivcheck", name})
    return sources, deps, folders


def owner(path: str, sources: dict, folders: dict):
    """The target a file of src/ belongs to: its own for a listed source; a header the target of
    the source of the same name, else the folder's main target (derivcheck_<folder>)."""
    if path in sources:
        return sources[path]
    stem = path.rsplit(".", 1)[0]
    if stem + ".cpp" in sources:
        return sources[stem + ".cpp"]
    folder = path.split("/", 1)[0]
    main = "derivcheck_" + folder
    if main in folders:
        return main
    return next((t for t, f in folders.items() if f == folder), None)


def closure(deps: dict, target: str, seen=None) -> set:
    seen = set() if seen is None else seen
    for d in deps.get(target, ()):
        if d not in seen:
            seen.add(d)
            closure(deps, d, seen)
    return seen


def cycles(deps: dict) -> list:
    return sorted(t for t in deps if t in closure(deps, t))


def include_violations(src: pathlib.Path, sources: dict, deps: dict, folders: dict) -> list:
    out = []
    for path in sorted(p for p in src.rglob("*") if p.suffix in (".h", ".cpp")):
        rel = str(path.relative_to(src))
        me = owner(rel, sources, folders)
        if me is None:
            continue
        allowed = closure(deps, me) | {me}
        text = path.read_text(encoding="utf-8")
        for m in INCLUDE.finditer(text):
            if not (src / m.group(1)).exists():
                continue  # a system or generated header
            target = owner(m.group(1), sources, folders)
            if target is not None and target not in allowed:
                line = text.count("\n", 0, m.start()) + 1
                below = ", ".join(sorted(allowed - {me})) or "nothing"
                out.append(f"src/{rel}:{line}: includes {m.group(1)} ({target}), but {me} links only {below}")
    return out


def undocumented_layers(root: pathlib.Path, folders: dict) -> list:
    readme = (root / "README.md").read_text(encoding="utf-8")
    return sorted({f for f in folders.values() if f"src/{f}/" not in readme})


def main() -> int:
    root = pathlib.Path(sys.argv[1])
    src = root / "src"
    sources, deps, folders = targets(src)
    problems = include_violations(src, sources, deps, folders)
    problems += [f"src/{folders[t]}/CMakeLists.txt: {t} depends on itself" for t in cycles(deps)]
    problems += [f"README.md: the layout does not name src/{f}/" for f in undocumented_layers(root, folders)]
    for p in problems:
        print(p)
    if not problems:
        total = sum(1 for p in src.rglob("*") if p.suffix in (".h", ".cpp"))
        print(f"layering: {len(deps)} targets, {total} files, every include is downward")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
