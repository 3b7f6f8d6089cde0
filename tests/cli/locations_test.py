#!/usr/bin/env python3
"""Locations an editor can jump to: `--format gcc` output parsed with the GitHub Actions problem
matcher committed in .github/ (its regex, as GitHub would apply it line by line), the console's
verdict lines, and JUnit's testcase lines, all against a fixture whose problems sit at known
places (tests/cli/locations/mistakes.deriv).

    locations_test.py DERIVCHECK SOURCE_DIR
"""
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

binary, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
os.chdir(os.path.join(source, "tests", "cli", "locations"))
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def run(*args):
    return subprocess.run([binary, *args], capture_output=True, text=True)


with open(os.path.join(source, ".github", "derivcheck-problem-matcher.json")) as f:
    pattern = json.load(f)["problemMatcher"][0]["pattern"][0]
# The regex uses only what JavaScript (GitHub's engine) and Python read alike: lazy
# quantifiers, (?:...) groups, \d, [...] classes.
regex = re.compile(pattern["regexp"])

# 1. --format gcc: every line is a problem the matcher reads, or a note for the line above it
gcc = run("check", "--format", "gcc", "mistakes.deriv")
check(gcc.returncode == 65, f"--format gcc exit code {gcc.returncode}, expected 65 (the unknown name)")
found = []
for line in gcc.stdout.splitlines():
    m = regex.match(line)
    if m is None:
        check(re.match(r"^mistakes\.deriv:\d+:\d+: note: ", line) is not None, f"not matched and not a note: {line!r}")
        continue
    g = lambda key: m.group(pattern[key]) if pattern.get(key) else None
    found.append((g("file"), g("line"), g("column"), g("severity"), g("code") or "", g("message")))

want = [
    # (file, line, column, severity, code, text the message contains)
    ("mistakes.deriv", "21", "9", "warning", "W401", "assumption 'one'"),
    ("mistakes.deriv", "25", "7", "error", "E201", "unknown name 'c'"),
    ("mistakes.deriv", "6", "13", "error", "", "claim square, step 1: refuted at"),
    ("mistakes.deriv", "12", "3", "error", "", "derivation chain, step 2: refuted at"),
]
for w in want:
    hit = [f for f in found if f[:5] == w[:5] and w[5] in f[5]]
    check(len(hit) == 1, f"--format gcc: expected one problem {w}, found {[f for f in found if f[1] == w[1]]}")
check(len(found) == len(want), f"--format gcc: {len(found)} problems, expected {len(want)}:\n" + gcc.stdout)
check(not any("proved" in f[5] and "Components" in f[5] for f in found), "a proved step was reported")

# a run without problems prints nothing in this format
clean = run("check", "--format", "gcc", os.path.join(source, "derivations", "rotation_unit.deriv"))
check(clean.returncode == 0 and clean.stdout == "", f"--format gcc on a clean file: {clean.returncode} {clean.stdout!r}")

# 2. the console: each verdict line names file:line:col of the step's '='
console = run("check", "--color=never", "mistakes.deriv").stdout
for loc, verdict in [("mistakes.deriv:6:13", "refuted"), ("mistakes.deriv:11:3", "proved"),
                     ("mistakes.deriv:12:3", "refuted"), ("mistakes.deriv:16:11", "proved")]:
    check(re.search(rf"^ +. (step \d+, )?{re.escape(loc)}: {verdict}", console, re.M) is not None,
          f"console: no verdict line with {loc}: {verdict}\n{console}")

# 3. JUnit: a failing block's testcase names its failing step's line, not the header's
junit = run("check", "mistakes.deriv", "--report", "junit=-").stdout
cases = {tc.get("name"): tc for tc in ET.fromstring(junit).iter("testcase")}
check(cases["chain"].get("line") == "12", f"JUnit chain: line {cases['chain'].get('line')}, expected 12 (step 2)")
check(cases["square"].get("line") == "6", f"JUnit square: line {cases['square'].get('line')}, expected 6")
check(cases["proved"].get("line") == "15", f"JUnit proved: line {cases['proved'].get('line')}, expected the header's 15")
failure = cases["chain"].find("failure")
check(failure is not None and failure.get("message", "").startswith("step 2, mistakes.deriv:12:3: refuted"),
      f"JUnit chain failure message: {failure.get('message') if failure is not None else None}")

for f in failures:
    print("FAIL:", f)
print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
