#!/usr/bin/env python3
"""Reads a JUnit XML report with python3-junitparser (a JUnit consumer) and checks it.

    check_junit.py REPORT [--tests N] [--failures N] [--errors N] [--case NAME=passed|failed]...
                          [--failure-contains NAME=TEXT]...

Checks that every count attribute agrees with the testcases junitparser reads, that each
failure has a message, and the expectations given. Exits 1 on a mismatch, 2 on a usage error.
"""
import argparse
import sys

try:
    from junitparser import JUnitXml, Failure, Error, Skipped
except ImportError:
    print("check_junit.py: python3-junitparser is not installed (tools/deps.sh installs it)", file=sys.stderr)
    sys.exit(2)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("report")
    p.add_argument("--tests", type=int)
    p.add_argument("--failures", type=int)
    p.add_argument("--errors", type=int)
    p.add_argument("--case", action="append", default=[])
    p.add_argument("--failure-contains", action="append", default=[])
    a = p.parse_args()

    problems = []
    xml = JUnitXml.fromfile(a.report)
    cases = {}
    total = failures = 0
    for suite in xml:
        n = f = 0
        for case in suite:
            n += 1
            results = case.result
            failed = [r for r in results if isinstance(r, (Failure, Error))]
            if any(isinstance(r, Failure) and not r.message for r in results):
                problems.append(f"case {case.name}: a failure without a message")
            if case.name in cases:
                problems.append(f"case {case.name} appears twice")
            cases[case.name] = ("failed" if failed else "passed", " ".join((r.message or "") + " " + (r.text or "") for r in failed))
            f += 1 if any(isinstance(r, Failure) for r in results) else 0
        if suite.tests != n:
            problems.append(f"suite {suite.name}: tests=\"{suite.tests}\" but {n} testcases")
        if suite.failures != f:
            problems.append(f"suite {suite.name}: failures=\"{suite.failures}\" but {f} failed testcases")
        total += n
        failures += f
    if xml.tests != total or xml.failures != failures:
        problems.append(f"testsuites: tests={xml.tests} failures={xml.failures}, cases say {total} and {failures}")
    if a.tests is not None and total != a.tests:
        problems.append(f"expected {a.tests} testcases, found {total}")
    if a.failures is not None and failures != a.failures:
        problems.append(f"expected {a.failures} failures, found {failures}")
    if a.errors is not None and xml.errors != a.errors:
        problems.append(f"expected {a.errors} errors, found {xml.errors}")
    for spec in a.case:
        name, _, status = spec.partition("=")
        if name not in cases:
            problems.append(f"no testcase named {name}")
        elif cases[name][0] != status:
            problems.append(f"testcase {name} is {cases[name][0]}, expected {status}")
    for spec in a.failure_contains:
        name, _, text = spec.partition("=")
        if name not in cases or text not in cases[name][1]:
            problems.append(f"failure of {name} does not mention {text!r}: {cases.get(name, ('', ''))[1]!r}")
    for problem in problems:
        print(f"{a.report}: {problem}", file=sys.stderr)
    if not problems:
        print(f"{a.report}: {total} testcases, {failures} failures: as expected")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
