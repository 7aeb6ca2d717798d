#!/usr/bin/env python3
"""Fails when CTest skipped a test that tests/skip_allowlist.txt does not allow to skip.

    tools/check_skips.py JUNIT_XML [ALLOWLIST]

JUNIT_XML is what `ctest --output-junit FILE` wrote; ALLOWLIST defaults to
tests/skip_allowlist.txt. A skipped test (a <skipped> element, or status notrun/disabled:
GTEST_SKIP, SKIP_REGULAR_EXPRESSION, SKIP_RETURN_CODE, DISABLED) must match an allowlist
line `PATTERN [TEXT]  # reason`: PATTERN an fnmatch glob on the CTest test name, TEXT (the
rest before '#', optional) a string the test's output must contain for the skip to count as
allowed (so a test allowed to skip for one reason still fails for another); the reason is
required.
Prints every skipped test with its verdict; exits 1 on any skip that is not allowed, 2 on a
bad allowlist or an unreadable report. tools/test.sh runs it after each pass's ctest.
"""
import fnmatch
import os
import sys
import xml.etree.ElementTree as ET


def read_allowlist(path):
    entries = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            text = line.strip()
            if not text or text.startswith("#"):
                continue
            head, _, reason = text.partition("#")
            fields, reason = head.split(None, 1), reason.strip()
            if not fields or not reason:
                raise ValueError(f"{path}:{number}: expected 'TEST_PATTERN [OUTPUT_TEXT]  # why it may skip', got: {text}")
            entries.append((fields[0], fields[1].strip() if len(fields) > 1 else "", reason))
    return entries


def skipped_tests(junit):
    root = ET.parse(junit).getroot()
    skipped, total = [], 0
    for case in root.iter("testcase"):
        total += 1
        status = (case.get("status") or "").lower()
        element = case.find("skipped")
        if element is not None or status in ("notrun", "disabled", "skipped"):
            message = (element.get("message") if element is not None else None) or status
            output = "".join(e.text or "" for e in case.iter("system-out"))
            skipped.append((case.get("name") or "?", message, output))
    return skipped, total


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    allow_path = argv[2] if len(argv) == 3 else os.path.join(root, "tests", "skip_allowlist.txt")
    try:
        allow = read_allowlist(allow_path)
        skipped, total = skipped_tests(argv[1])
    except (OSError, ET.ParseError, ValueError) as e:
        print(f"check_skips: {e}", file=sys.stderr)
        return 2
    if total == 0:
        print(f"check_skips: {argv[1]} lists no test: nothing ran", file=sys.stderr)
        return 2
    bad = []
    for name, message, output in skipped:
        reason = next((r for p, t, r in allow if fnmatch.fnmatchcase(name, p) and t in output), None)
        if reason is None:
            bad.append(name)
            why = next((line.strip() for line in output.splitlines() if "Skipped" in line or "SKIP" in line), message)
            print(f"check_skips: NOT ALLOWED to skip: {name} ({why})")
        else:
            print(f"check_skips: allowed skip: {name} ({reason})")
    print(f"check_skips: {len(skipped)} of {total} tests skipped, {len(bad)} not in {os.path.relpath(allow_path)}")
    if bad:
        print("check_skips: a skipped test is a test that did not run; fix it, or add it to the allowlist "
              "with the reason it cannot run here", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
