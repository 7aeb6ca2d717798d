#!/usr/bin/env python3
"""tools/check_skips.py passes a run whose skips are all allowed and fails one with an
unlisted skip, a listed test skipping for another reason, or a bad allowlist (CTest test
tools.CheckSkips). The reports are written the way `ctest --output-junit` writes them."""
import os
import subprocess
import sys
import tempfile

script = sys.argv[1]
failures = []


def junit(cases):
    body = ""
    for name, status, output in cases:
        skipped = '<skipped message="SKIP_REGULAR_EXPRESSION_MATCHED"/>' if status == "notrun" else ""
        body += (f'<testcase name="{name}" classname="{name}" time="0.1" status="{status}">{skipped}'
                 f'<system-out>{output}</system-out></testcase>\n')
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<testsuite name="x" tests="{len(cases)}">\n{body}</testsuite>\n'


def run(name, cases, allowlist, expected):
    with tempfile.TemporaryDirectory() as d:
        report, allow = os.path.join(d, "junit.xml"), os.path.join(d, "allow.txt")
        open(report, "w").write(junit(cases))
        open(allow, "w").write(allowlist)
        r = subprocess.run([sys.executable, script, report, allow], capture_output=True, text=True)
    if r.returncode != expected:
        failures.append(f"{name}: exit {r.returncode}, expected {expected}\n{r.stdout}{r.stderr}")
    return r


allow = "# comment\nCorpus.* no corpus at  # corpus absent\nGlContext.Egl*  # no EGL\n"
ran = ("A.Passes", "run", "[  PASSED  ] 1 test.")
run("no skips", [ran], allow, 0)
run("allowed skips", [ran, ("Corpus.Parses", "notrun", "[  SKIPPED ] no corpus at /x"),
                      ("GlContext.EglSurfaceless", "notrun", "[  SKIPPED ] EGL unavailable")], allow, 0)
r = run("unlisted skip", [ran, ("GlTest.DrawsATriangle", "notrun", "[  SKIPPED ] GL is absent")], allow, 1)
if "GlTest.DrawsATriangle" not in r.stdout:
    failures.append("unlisted skip: the test is not named\n" + r.stdout)
run("listed test skipping for another reason", [ran, ("Corpus.Parses", "notrun", "[  SKIPPED ] something else")], allow, 1)
run("disabled test", [ran, ("A.Disabled", "disabled", "")], allow, 1)
run("allowlist line without a reason", [ran], "Corpus.*\n", 2)
run("empty report", [], allow, 2)
for f in failures:
    print("FAIL", f)
print(f"check_skips_test: {7 - len(failures)} of 7 cases as expected")
sys.exit(1 if failures else 0)
