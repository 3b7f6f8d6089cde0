#!/usr/bin/env python3
"""Second opinion on the reports: docs/report.schema.json checked as a draft 2020-12 schema and
the JSON validated by the jsonschema package (not only the subset the C++ validator knows), and
the JUnit parsed by expat, which rejects what XML 1.0 forbids.

usage: report_python_check.py DERIVCHECK SOURCE_DIR WORK_DIR
"""
import json
import pathlib
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import jsonschema


def main(derivcheck, source_dir, work_dir):
    source, work = pathlib.Path(source_dir), pathlib.Path(work_dir)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    schema = json.loads((source / "docs" / "report.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)

    # (subcommand, input): .deriv files through check, the example slides through tex
    inputs = [("check", source / "tests" / "cli" / "reports"), ("check", source / "tests" / "cli" / "bytes" / "bytes.deriv"),
              ("tex", source / "examples" / "slides" / "rotation_matrix.tex"),
              ("tex", source / "tests" / "tex" / "unread.tex")]
    for i, (command, path) in enumerate(inputs):
        js, xml = work / f"{i}.json", work / f"{i}.xml"
        run = subprocess.run([derivcheck, command, f"--report=json={js}", f"--report=junit={xml}", str(path)],
                             capture_output=True)
        if run.returncode not in (0, 1, 65):
            sys.exit(f"derivcheck exited {run.returncode} on {path}:\n{run.stderr.decode(errors='replace')}")
        doc = json.loads(js.read_bytes().decode("utf-8"))  # strict UTF-8
        errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.path))
        for e in errors:
            print(f"{js}: {'/'.join(map(str, e.path))}: {e.message}", file=sys.stderr)
        if errors:
            sys.exit(1)
        root = ET.parse(xml).getroot()
        assert root.tag == "testsuites", root.tag
        cases = root.findall("testsuite/testcase")
        assert int(root.get("tests")) == len(cases)
        assert int(root.get("failures")) == sum(c.find("failure") is not None for c in cases)
        assert int(root.get("errors")) == sum(c.find("error") is not None for c in cases)
        print(f"{path.name}: {len(doc['files'])} files, {len(cases)} testcases: valid")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
