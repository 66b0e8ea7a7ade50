#!/usr/bin/python3
"""Runs a PyMOL script headless and prints, as JSON, the objects PyMOL then holds with the CGO
primitives of each (read back from PyMOL's session, not from the script's text):
{"names": [...], "objects": {"name": {"CYLINDER": n, "SPHERE": n, "COLOR": n}}, "extent": {...}}.
Exit 3 when pymol cannot be imported (the caller skips), 1 on anything else."""
import json
import sys

try:
    from pymol import cmd
except ImportError:
    print("pymol is not installed (Debian: python3-pymol)", file=sys.stderr)
    sys.exit(3)

# Argument counts of the CGO op codes a tessera script may use (pymol/cgo.py).
ARGS = {6.0: 3, 7.0: 4, 9.0: 13}
NAMES = {6.0: "COLOR", 7.0: "SPHERE", 9.0: "CYLINDER"}


def count(floats):
    out = {"COLOR": 0, "SPHERE": 0, "CYLINDER": 0}
    i = 0
    while i < len(floats):
        op = floats[i]
        if op == 0.0:  # STOP
            break
        if op not in ARGS:
            raise SystemExit("unexpected CGO op %r at %d" % (op, i))
        out[NAMES[op]] += 1
        i += 1 + ARGS[op]
    return out


def main():
    path = sys.argv[1]
    if path.endswith(".pml"):
        cmd.load(path)
    else:
        cmd.run(path)
    names = cmd.get_names("all")
    objects = {}
    for entry in cmd.get_session()["names"]:
        if not entry or entry[4] != 6:  # 6: ObjectCGO
            continue
        floats = []
        for state in entry[5][2]:
            if state and state[0]:  # an empty CGO has no data
                floats.extend(state[0][1])
        objects[entry[0]] = count(floats)
    extent = {n: cmd.get_extent(n) for n in objects if objects[n]["CYLINDER"] + objects[n]["SPHERE"] > 0}
    print(json.dumps({"names": names, "objects": objects, "extent": extent}))


main()
