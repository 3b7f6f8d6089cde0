#!/usr/bin/env python3
"""Runner of the soundness suite (tests/soundness/README.md).

usage: run_case.py DERIVCHECK CASE.deriv WORK_DIR [--timeout SECONDS]
       run_case.py --all DERIVCHECK SUITE_DIR WORK_DIR [--timeout SECONDS]

Each case declares what derivcheck must do with it in a comment on its first line,

    # expect: ALTERNATIVE [| ALTERNATIVE ...]

and passes if derivcheck does any one of the alternatives:

    refuted      exit 0; every block says `expect refuted` and met it (a step refuted or vacuous)
    vacuous      exit 0; every block says `expect refuted` and has a step whose verdict is
                 `vacuous` (its conditions cannot hold where its assumptions do)
    error CODE   exit 65 (or 1); an error diagnostic whose code matches CODE, where `x` matches any
                 digit (`E301`, `E4xx`); and no step anywhere is `proved`
    warning CODE a warning diagnostic whose code matches CODE (`W4xx`: "no admissible point
                 found"), whatever the verdicts
    not-proved   exit 0, 1, 3 or 65 and no step anywhere is `proved` (for claims whose honest
                 answer may be `limit` or `unknown` as well as `refuted`)
    proved       exit 0; every block says `expect proved`, met it, and every step is `proved`

Whatever the alternative, a case fails if derivcheck hangs (runs past the timeout), dies of a
signal, exits 70 (internal error) or 2 (usage), reports internal errors, or writes no JSON report.
One more line may follow the expectation: `# args: --seed 3 ...` (extra command-line arguments).
The environment variable SOUNDNESS_ARGS adds arguments to every run (e.g. `--seed 7`).

With --all, every case under SUITE_DIR is run and a table of the failures is printed (for the
README's list of current failures); the exit code is 1 if any case failed.
"""
import json
import os
import re
import signal
import subprocess
import sys
import time

ALTERNATIVES = ("refuted", "vacuous", "error", "warning", "not-proved", "proved")
DEFAULT_TIMEOUT = 60


class CaseError(Exception):
    """The case file itself is malformed (not a derivcheck failure)."""


def parse_header(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    if not lines:
        raise CaseError("empty case file")
    m = re.match(r"^#\s*expect:\s*(.+?)\s*$", lines[0])
    if not m:
        raise CaseError("the first line must be '# expect: ...'")
    alternatives = []
    for alt in m.group(1).split("|"):
        words = alt.split()
        if not words or words[0] not in ALTERNATIVES:
            raise CaseError(f"unknown expectation '{alt.strip()}' (known: {', '.join(ALTERNATIVES)})")
        if words[0] in ("error", "warning"):
            if len(words) != 2 or not re.fullmatch(r"[EW][0-9x]{3}", words[1]):
                raise CaseError(f"'{words[0]}' needs one code such as E301 or E4xx, got '{alt.strip()}'")
        elif len(words) != 1:
            raise CaseError(f"'{words[0]}' takes no argument, got '{alt.strip()}'")
        alternatives.append(words)
    args = []
    if len(lines) > 1:
        a = re.match(r"^#\s*args:\s*(.*?)\s*$", lines[1])
        if a:
            args = a.group(1).split()
    return alternatives, args


def code_matches(pattern, code):
    return len(code) == len(pattern) and all(p == "x" and c.isdigit() or p == c for p, c in zip(pattern, code))


def run(derivcheck, case, work_dir, timeout, args):
    os.makedirs(work_dir, exist_ok=True)
    stem = re.sub(r"[^A-Za-z0-9_.-]", "_", os.path.relpath(case))
    report = os.path.join(work_dir, stem + ".json")
    if os.path.exists(report):
        os.remove(report)
    extra = os.environ.get("SOUNDNESS_ARGS", "").split()
    cmd = [derivcheck, "check", "--color=never", case, f"--report=json={report}"] + args + extra
    start = time.monotonic()
    # A new session, so that a hang is killed with every process derivcheck may have started.
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
        hung = False
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        hung = True
    seconds = time.monotonic() - start
    doc = None
    if not hung and os.path.exists(report):
        try:
            with open(report, encoding="utf-8") as f:
                doc = json.load(f)
        except (OSError, ValueError):
            doc = None
    return {"cmd": cmd, "rc": proc.returncode, "hung": hung, "seconds": seconds,
            "stdout": out.decode(errors="replace"), "stderr": err.decode(errors="replace"), "doc": doc}


def blocks_of(doc):
    return [b for f in doc.get("files", []) for b in f.get("blocks", [])]


def diagnostics_of(doc):
    return [d for f in doc.get("files", []) for d in f.get("diagnostics", [])]


def describe(result):
    """What derivcheck did, in one line: exit code, and each block's step verdicts."""
    if result["hung"]:
        return f"HANG: no answer within {result['timeout']} s"
    rc = result["rc"]
    if rc < 0:
        try:
            name = signal.Signals(-rc).name
        except ValueError:
            name = str(-rc)
        return f"CRASH: killed by {name}"
    parts = [f"exit {rc}"]
    doc = result["doc"]
    if doc is None:
        parts.append("no JSON report")
        tail = result["stderr"].strip().splitlines()[-1:] or [""]
        if tail[0]:
            parts.append(f"stderr: {tail[0][:200]}")
        return "; ".join(parts)
    codes = sorted({d.get("code") or d.get("severity", "?") for d in diagnostics_of(doc)})
    if codes:
        parts.append("diagnostics " + ",".join(codes))
    for b in blocks_of(doc):
        verdicts = []
        for s in b.get("steps", []):
            v = s.get("verdict", "?")
            if v == "proved" and s.get("nonzero"):
                v += " where " + ", ".join(s["nonzero"])
            if v == "refuted" and s.get("counterexample") and not s["counterexample"].get("exact", True):
                v += " (numerically)"
            verdicts.append(v)
        parts.append(f"{b.get('name')}: " + (", ".join(verdicts) if verdicts else "no steps"))
    internal = [e for f in doc.get("files", []) for e in f.get("internal_errors", [])]
    if internal:
        parts.append(f"internal error: {internal[0][:200]}")
    return "; ".join(parts)


def check_alternative(alt, result):
    """None if derivcheck's answer is this alternative, else why not."""
    rc, doc = result["rc"], result["doc"]
    kind = alt[0]
    blocks = blocks_of(doc)
    steps = [s for b in blocks for s in b.get("steps", [])]
    any_proved = any(s.get("verdict") == "proved" for s in steps)
    if kind in ("refuted", "vacuous"):
        if rc != 0:
            return f"exit {rc}, not 0"
        if not blocks or any(b.get("expect") != "refuted" for b in blocks):
            return "case file: every block must say `expect refuted`"
        if not all(b.get("met") for b in blocks):
            return "a block did not meet `expect refuted`"
        if kind == "vacuous":
            for b in blocks:
                if not any(s.get("verdict") == "vacuous" for s in b.get("steps", [])):
                    return f"block {b.get('name')} has no vacuous step"
        return None
    if kind == "error":
        if rc not in (1, 65):
            return f"exit {rc}, not 65 (or 1)"
        errors = [d.get("code", "") for d in diagnostics_of(doc) if d.get("severity") == "error"]
        if not any(code_matches(alt[1], c) for c in errors):
            return f"no error {alt[1]} (errors: {', '.join(errors) or 'none'})"
        if any_proved:
            return "a step is proved"
        return None
    if kind == "warning":
        warnings = [d.get("code", "") for d in diagnostics_of(doc) if d.get("severity") == "warning"]
        if not any(code_matches(alt[1], c) for c in warnings):
            return f"no warning {alt[1]}"
        return None
    if kind == "not-proved":
        if rc not in (0, 1, 3, 65):
            return f"exit {rc}"
        if any_proved:
            return "a step is proved"
        if not steps and rc != 65:
            return "no step was checked"
        return None
    if kind == "proved":
        if rc != 0:
            return f"exit {rc}, not 0"
        if not blocks or any(b.get("expect") != "proved" for b in blocks):
            return "case file: every block must say `expect proved` (the default)"
        if not all(b.get("met") for b in blocks) or not steps or not all(s.get("verdict") == "proved" for s in steps):
            return "not every step is proved"
        return None
    raise AssertionError(kind)


def judge(derivcheck, case, work_dir, timeout):
    """(passed, message)"""
    try:
        alternatives, args = parse_header(case)
    except (CaseError, OSError, UnicodeDecodeError) as e:
        return False, f"{case}: bad case file: {e}"
    result = run(derivcheck, case, work_dir, timeout, args)
    result["timeout"] = timeout
    observed = describe(result)
    expected = " | ".join(" ".join(a) for a in alternatives)
    fatal = None
    if result["hung"]:
        fatal = "hang"
    elif result["rc"] < 0:
        fatal = "crash"
    elif result["rc"] == 70:
        fatal = "internal error (exit 70)"
    elif result["rc"] == 2:
        fatal = "usage error (exit 2)"
    elif result["doc"] is None:
        fatal = "no JSON report"
    elif result["doc"].get("summary", {}).get("internal_errors", 0):
        fatal = "internal errors reported"
    if fatal is None:
        reasons = [check_alternative(a, result) for a in alternatives]
        if any(r is None for r in reasons):
            return True, f"PASS {case} ({result['seconds']:.2f} s): {observed}"
        why = "; ".join(f"not {' '.join(a)}: {r}" for a, r in zip(alternatives, reasons))
    else:
        why = fatal
    message = (f"FAIL {case} ({result['seconds']:.2f} s)\n  expected: {expected}\n  observed: {observed}\n"
               f"  why: {why}\n  rerun: {' '.join(result['cmd'])}")
    if result["stderr"].strip():
        message += "\n  stderr:\n" + "\n".join("    " + l for l in result["stderr"].strip().splitlines()[-15:])
    if os.environ.get("SOUNDNESS_VERBOSE") and result["stdout"].strip():
        message += "\n  stdout:\n" + "\n".join("    " + l for l in result["stdout"].strip().splitlines())
    return False, message


def main(argv):
    timeout = DEFAULT_TIMEOUT
    if "--timeout" in argv:
        i = argv.index("--timeout")
        timeout = float(argv[i + 1])
        del argv[i:i + 2]
    if argv and argv[0] == "--all":
        if len(argv) != 4:
            sys.exit(__doc__)
        derivcheck, suite, work = argv[1:]
        cases = sorted(os.path.join(d, f) for d, _, fs in os.walk(suite) for f in fs if f.endswith(".deriv"))
        failed = 0
        for case in cases:
            ok, message = judge(derivcheck, case, work, timeout)
            print(message if not ok else message.splitlines()[0], flush=True)
            failed += not ok
        print(f"{len(cases) - failed} of {len(cases)} cases passed, {failed} failed")
        return 1 if failed else 0
    if len(argv) != 3:
        sys.exit(__doc__)
    ok, message = judge(argv[0], argv[1], argv[2], timeout)
    print(message)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
