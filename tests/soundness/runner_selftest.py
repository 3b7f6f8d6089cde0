#!/usr/bin/env python3
"""Self-test of run_case.py against a fake derivcheck. It checks that the runner passes what it
should and fails what it should, so that a broken runner cannot make the soundness suite pass.
It covers verdicts that today's derivcheck never gives (`vacuous`, E4xx, W4xx, exit 3), so the
expectations are ready when they land.

usage: runner_selftest.py
"""
import json
import os
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_case  # noqa: E402

FAKE = r'''#!/usr/bin/env python3
import json, os, signal, sys, time
spec = json.loads(os.environ["FAKE_SPEC"])
if spec.get("sleep"):
    time.sleep(spec["sleep"])
if spec.get("signal"):
    os.kill(os.getpid(), spec["signal"])
for a in sys.argv:
    if a.startswith("--report=json=") and spec.get("doc") is not None:
        with open(a[len("--report=json="):], "w") as f:
            json.dump(spec["doc"], f)
sys.exit(spec["rc"])
'''


def step(verdict, nonzero=()):
    return {"verdict": verdict, "nonzero": list(nonzero), "counterexample": None}


def doc(blocks, diagnostics=(), internal=0):
    return {"summary": {"internal_errors": internal},
            "files": [{"diagnostics": list(diagnostics), "internal_errors": [],
                       "blocks": [{"name": f"b{i}", "expect": e, "met": m, "steps": s}
                                  for i, (e, m, s) in enumerate(blocks)]}]}


def diag(code, severity="error"):
    return {"code": code, "severity": severity, "message": "", "line": 1, "column": 1, "notes": []}


REFUTED_BLOCK = ("refuted", True, [step("refuted")])
VACUOUS_BLOCK = ("refuted", True, [step("vacuous")])
PROVED_IN_REFUTED = ("refuted", False, [step("proved", ["t != 0"])])
UNKNOWN_IN_REFUTED = ("refuted", False, [step("unknown")])

# (expect line, fake result, should pass)
CASES = [
    ("refuted", {"rc": 0, "doc": doc([REFUTED_BLOCK])}, True),
    ("refuted", {"rc": 0, "doc": doc([VACUOUS_BLOCK])}, True),
    ("refuted", {"rc": 1, "doc": doc([PROVED_IN_REFUTED])}, False),
    ("refuted", {"rc": 1, "doc": doc([UNKNOWN_IN_REFUTED])}, False),
    ("refuted", {"rc": 0, "doc": doc([("proved", True, [step("proved")])])}, False),  # not an expect-refuted block
    ("refuted", {"rc": 0, "doc": doc([])}, False),
    ("vacuous", {"rc": 0, "doc": doc([VACUOUS_BLOCK])}, True),
    ("vacuous", {"rc": 0, "doc": doc([REFUTED_BLOCK])}, False),
    ("vacuous | error E4xx", {"rc": 65, "doc": doc([UNKNOWN_IN_REFUTED], [diag("E401")])}, True),
    ("vacuous | error E4xx", {"rc": 1, "doc": doc([UNKNOWN_IN_REFUTED], [diag("E412")])}, True),
    ("vacuous | error E4xx", {"rc": 65, "doc": doc([UNKNOWN_IN_REFUTED], [diag("E301")])}, False),
    ("vacuous | error E4xx", {"rc": 65, "doc": doc([UNKNOWN_IN_REFUTED], [diag("W401", "warning")])}, False),
    ("vacuous | error E4xx", {"rc": 65, "doc": doc([PROVED_IN_REFUTED], [diag("E401")])}, False),
    ("error E301", {"rc": 65, "doc": doc([("refuted", False, [])], [diag("E301")])}, True),
    ("error E301", {"rc": 65, "doc": doc([("refuted", False, [])], [diag("E3011")])}, False),
    ("vacuous | warning W4xx", {"rc": 1, "doc": doc([PROVED_IN_REFUTED], [diag("W403", "warning")])}, True),
    ("vacuous | warning W4xx", {"rc": 1, "doc": doc([PROVED_IN_REFUTED], [diag("W403", "error")])}, False),
    ("not-proved", {"rc": 3, "doc": doc([("refuted", False, [step("limit")])])}, True),
    ("not-proved", {"rc": 0, "doc": doc([REFUTED_BLOCK])}, True),
    ("not-proved", {"rc": 1, "doc": doc([PROVED_IN_REFUTED])}, False),
    ("proved", {"rc": 0, "doc": doc([("proved", True, [step("proved")])])}, True),
    ("proved", {"rc": 0, "doc": doc([("proved", True, [step("proved"), step("vacuous")])])}, False),
    ("proved", {"rc": 1, "doc": doc([("proved", False, [step("unknown")])])}, False),
    # Fatal whatever the expectation: exit 70, internal errors, no report, a signal, a hang.
    ("refuted", {"rc": 70, "doc": doc([REFUTED_BLOCK])}, False),
    ("not-proved", {"rc": 0, "doc": doc([REFUTED_BLOCK], internal=1)}, False),
    ("not-proved", {"rc": 65, "doc": None}, False),
    ("not-proved", {"rc": 0, "signal": 11, "doc": None}, False),
    ("not-proved", {"rc": 0, "sleep": 5, "doc": doc([REFUTED_BLOCK])}, False),
    ("refuted", {"rc": 2, "doc": doc([REFUTED_BLOCK])}, False),
]


def main():
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        fake = os.path.join(tmp, "fake-derivcheck")
        with open(fake, "w") as f:
            f.write(FAKE)
        os.chmod(fake, 0o755)
        case = os.path.join(tmp, "case.deriv")
        for expect, spec, should_pass in CASES:
            with open(case, "w") as f:
                f.write(f"# expect: {expect}\nreal x\n")
            os.environ["FAKE_SPEC"] = json.dumps(spec)
            passed, message = run_case.judge(fake, case, os.path.join(tmp, "work"), timeout=2)
            if passed != should_pass:
                failures += 1
                print(f"WRONG: expect '{expect}' with {spec}: runner says {'pass' if passed else 'fail'}\n{message}")
        for bad in ["# expect: proven\n", "# expect: error\n", "# expect: refuted E301\n", "real x\n", ""]:
            with open(case, "w") as f:
                f.write(bad)
            passed, message = run_case.judge(fake, case, os.path.join(tmp, "work"), timeout=2)
            if passed or "bad case file" not in message:
                failures += 1
                print(f"WRONG: malformed header {bad!r} accepted: {message}")
    print(f"{len(CASES) + 5 - failures} of {len(CASES) + 5} runner checks right")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
