#!/usr/bin/env python3
"""Checks src/fxrt/gl/gl_function_list.inc against Khronos' registry (gl.xml).

    gl_function_list_test.py GL_FUNCTION_LIST.inc [gl.xml]

The registry comes from Debian's python3-glad (glad/files/gl.xml) unless given. Every
FXRT_GL_FUNCTION(Name, NAME) must be a command of the OpenGL 4.5 core profile (required by
GL_VERSION_1_0..4_5, not removed from core), or of an extension the line names in a comment
(`// GL_KHR_parallel_shader_compile`) that really declares it; NAME must be Name upper-cased
(glcorearb.h's PFNGL<NAME>PROC). Prints every violation, exits 1 if any.
"""
import re
import sys
import xml.etree.ElementTree as ET


def registry_path():
    try:
        import glad.files
    except ImportError:
        print("gl_function_list_test.py: python3-glad is not installed (tools/deps.sh installs it)", file=sys.stderr)
        sys.exit(2)
    import os
    return os.path.join(os.path.dirname(glad.files.__file__), "gl.xml")


def core_commands(root, version=4.5):
    core = set()
    for feature in root.findall("feature"):
        if feature.get("api") != "gl" or float(feature.get("number")) > version:
            continue
        for r in feature.findall("require"):
            if r.get("profile") in (None, "core"):
                core.update(c.get("name") for c in r.findall("command"))
        for r in feature.findall("remove"):
            if r.get("profile") in (None, "core"):
                core.difference_update(c.get("name") for c in r.findall("command"))
    return core


def extension_commands(root):
    out = {}
    for ext in root.iter("extension"):
        names = set()
        for r in ext.findall("require"):
            names.update(c.get("name") for c in r.findall("command"))
        out[ext.get("name")] = names
    return out


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    listing = open(argv[1], encoding="utf-8").read().splitlines()
    root = ET.parse(argv[2] if len(argv) == 3 else registry_path()).getroot()
    core, extensions = core_commands(root), extension_commands(root)
    problems, count = [], 0
    for number, line in enumerate(listing, 1):
        m = re.match(r"\s*FXRT_GL_FUNCTION\((\w+),\s*(\w+)\)\s*(//\s*(\S+))?", line)
        if not m:
            continue
        count += 1
        name, upper, extension = m.group(1), m.group(2), m.group(4)
        where = f"{argv[1]}:{number}"
        if upper != name.upper():
            problems.append(f"{where}: {upper} is not {name} upper-cased ({name.upper()})")
        command = "gl" + name
        if extension:
            if extension not in extensions:
                problems.append(f"{where}: {extension} is not an extension in gl.xml")
            elif command not in extensions[extension]:
                problems.append(f"{where}: {extension} does not declare {command}")
        elif command not in core:
            owners = sorted(e for e, cmds in extensions.items() if command in cmds)
            hint = f" (it is in {', '.join(owners[:3])}: name the extension in a comment)" if owners else ""
            problems.append(f"{where}: {command} is not an OpenGL 4.5 core command{hint}")
    if count == 0:
        problems.append(f"{argv[1]}: no FXRT_GL_FUNCTION lines")
    for p in problems:
        print(p, file=sys.stderr)
    if not problems:
        print(f"{count} entry points: all OpenGL 4.5 core or a named extension")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
