#!/usr/bin/env python3
"""Runs an example GitHub Actions workflow's steps locally against a built fxrt tree.

    run_workflow_locally.py WORKFLOW SOURCE_DIR BUILD_DIR WORK_DIR

For every combination of the job's matrix, runs each `run:` step with bash in WORK_DIR/<combo>,
a copy of SOURCE_DIR (as a checkout) whose `build` links to BUILD_DIR, with
${{ matrix.X }} replaced. Steps calling apt-get (the network) or cmake (they build the tree,
which BUILD_DIR already is) are skipped and said so. `uses:` steps must be the actions the
file is known to use. Then checks each upload-artifact `path` exists and holds report.html,
and that the JUnit files (xmllint against docs/schema/junit.xsd, read by python3-junitparser)
together name every case of the manifests the steps ran exactly once.
Exit 0 when everything ran and checked out, 1 otherwise, 2 on a usage error.
"""
import itertools
import json
import os
import re
import shutil
import subprocess
import sys

import yaml
from junitparser import JUnitXml

KNOWN_ACTIONS = ("actions/checkout@", "actions/upload-artifact@")


def substitute(text, combo):
    def value(m):
        key = m.group(1)
        if key not in combo:
            raise SystemExit(f"unknown expression ${{{{ matrix.{key} }}}}")
        return str(combo[key])
    return re.sub(r"\$\{\{\s*matrix\.(\w+)\s*\}\}", value, text)


def skipped(source, name):
    """Top-level entries a checkout would not have: build trees (build, build-asan, ...),
    outputs, git's folder."""
    path = os.path.join(source, name)
    return (name in ("out", ".git") or name.startswith("build") or
            os.path.exists(os.path.join(path, "CMakeCache.txt")))


def main(argv):
    if len(argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    workflow, source, build, work = (os.path.abspath(a) for a in argv[1:])
    with open(workflow, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    problems = []
    jobs = doc.get("jobs", {})
    if len(jobs) != 1:
        return print(f"{workflow}: expected one job, found {len(jobs)}", file=sys.stderr) or 1
    (job_name, job), = jobs.items()
    matrix = job.get("strategy", {}).get("matrix", {})
    keys = sorted(matrix)
    combos = [dict(zip(keys, values)) for values in itertools.product(*(matrix[k] for k in keys))] or [{}]
    shutil.rmtree(work, ignore_errors=True)
    junit_files, manifests = [], set()
    for combo in combos:
        label = ",".join(f"{k}={v}" for k, v in combo.items()) or "single"
        cwd = os.path.join(work, re.sub(r"[^A-Za-z0-9_=,-]", "_", label))
        # A copy, not links: fxrt's sandbox resolves symlinks, as a checkout has none.
        shutil.copytree(source, cwd, symlinks=True, ignore=lambda d, names: [n for n in names if d == source and skipped(source, n)])
        os.symlink(build, os.path.join(cwd, "build"))
        failed = False
        for step in job["steps"]:
            name = step.get("name", step.get("uses", "?"))
            if "uses" in step:
                if not step["uses"].startswith(KNOWN_ACTIONS):
                    problems.append(f"[{label}] step '{name}': unknown action {step['uses']}")
                if step["uses"].startswith("actions/upload-artifact@") and (not failed or step.get("if") == "always()"):
                    path = os.path.join(cwd, substitute(step["with"]["path"], combo))
                    if not os.path.isfile(os.path.join(path, "report.html")):
                        problems.append(f"[{label}] upload path {path} has no report.html")
                    junit_files += [os.path.join(path, n) for n in os.listdir(path) if n.endswith(".xml")] if os.path.isdir(path) else []
                continue
            script = substitute(step["run"], combo)
            if "apt-get" in script:
                print(f"[{label}] skipped '{name}' (apt-get needs the network; tools/deps.sh installs the same packages)")
                continue
            if re.search(r"^\s*cmake\b", script, re.M):
                print(f"[{label}] skipped '{name}' (builds the tree; {build} is that tree)")
                continue
            if failed and step.get("if") != "always()":
                continue
            manifests.update(re.findall(r"fxrt test (\S+\.json)", script))
            print(f"[{label}] run '{name}':\n{script}", flush=True)
            rc = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", script], cwd=cwd).returncode
            if rc != 0:
                problems.append(f"[{label}] step '{name}' exited {rc}")
                failed = True
    if not junit_files:
        problems.append("no JUnit report was uploaded")
    xsd = os.path.join(source, "docs", "schema", "junit.xsd")
    seen = []
    for path in junit_files:
        if subprocess.run(["xmllint", "--noout", "--schema", xsd, path]).returncode != 0:
            problems.append(f"{path} does not match {xsd}")
        for suite in JUnitXml.fromfile(path):
            seen += [case.name for case in suite]
    expected = []
    for m in manifests:
        with open(os.path.join(source, m), encoding="utf-8") as f:
            expected += [c["name"] for c in json.load(f)["cases"]]
    if not manifests:
        problems.append("no step runs `fxrt test MANIFEST.json`")
    if sorted(seen) != sorted(expected):
        problems.append(f"the shards ran {sorted(seen)}, the manifests have {sorted(expected)} (each exactly once)")
    for p in problems:
        print(f"{workflow}: {p}", file=sys.stderr)
    if not problems:
        print(f"{workflow}: {len(combos)} matrix jobs ran; {len(seen)} cases, each once, in {len(junit_files)} JUnit reports")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
