#!/usr/bin/env python3
"""derivcheck tex on examples/slides/*.tex gives the verdicts derivcheck check gives on
derivations/: every display block has a block of the same name in derivations/ with the same
expectation, the same outcome and the same verdict for each step; and no display is left
unread.   compare_with_derivations.py DERIVCHECK SOURCE_DIR"""
import glob, json, os, subprocess, sys, tempfile

def run(args, report):
    subprocess.run(args + ["--report", "json=" + report], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(report) as f:
        return json.load(f)

def signature(block):
    return (block["expect"], block["met"], tuple(s["verdict"] for s in block["steps"]))

def main():
    binary, src = sys.argv[1], sys.argv[2]
    slides = sorted(glob.glob(os.path.join(src, "examples/slides/*.tex")))
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        tex = run([binary, "tex"] + slides, os.path.join(tmp, "tex.json"))
        deriv = run([binary, "check", os.path.join(src, "derivations")], os.path.join(tmp, "deriv.json"))
    by_name = {}
    for f in deriv["files"]:
        for b in f["blocks"]:
            by_name.setdefault(b["name"], []).append(signature(b))
    compared = 0
    for f in tex["files"]:
        d = f.get("displays")
        if d is None:
            failures.append(f"{f['path']}: no 'displays' in the report")
            continue
        if d["not_understood"] or d["checked"] == 0:
            failures.append(f"{f['path']}: displays {d}")
        for b in f["blocks"]:
            mine = signature(b)
            theirs = by_name.get(b["name"], [])
            if not theirs:
                failures.append(f"{f['path']}: block {b['name']} has no block of that name in derivations/")
            elif mine not in theirs:
                failures.append(f"{f['path']}: block {b['name']}: {mine} but derivations/ has {theirs}")
            compared += 1
    if compared < 20:
        failures.append(f"only {compared} blocks compared")
    for x in failures:
        print("FAIL:", x)
    print(f"{compared} blocks compared, {len(failures)} failures")
    return 1 if failures else 0

sys.exit(main())
