#!/usr/bin/env python3
"""Validates JSON documents against a JSON Schema (Draft 2020-12) with python3-jsonschema.

    validate_json.py SCHEMA DOCUMENT...

Checks the schema itself first. Prints every violation as "DOCUMENT: /json/pointer: message"
and exits 1 when any document (or the schema) is invalid, 2 on a usage or read error.
"""
import json
import sys

try:
    import jsonschema
except ImportError:
    print("validate_json.py: python3-jsonschema is not installed (apt-get install python3-jsonschema; "
          "tools/deps.sh installs it)", file=sys.stderr)
    sys.exit(2)


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        print(f"{path}: cannot read JSON: {e}", file=sys.stderr)
        sys.exit(2)


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    schema_path, documents = argv[1], argv[2:]
    schema = load(schema_path)
    try:
        jsonschema.Draft202012Validator.check_schema(schema)
    except jsonschema.SchemaError as e:
        print(f"{schema_path}: not a valid Draft 2020-12 schema: {e.message}", file=sys.stderr)
        return 1
    validator = jsonschema.Draft202012Validator(schema)
    bad = 0
    for path in documents:
        errors = sorted(validator.iter_errors(load(path)), key=lambda e: list(e.absolute_path))
        for e in errors:
            pointer = "/" + "/".join(str(p) for p in e.absolute_path)
            print(f"{path}: {pointer}: {e.message}", file=sys.stderr)
        if errors:
            bad += 1
        else:
            print(f"{path}: valid ({schema_path})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
