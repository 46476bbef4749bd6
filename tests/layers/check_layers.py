#!/usr/bin/python3
"""Checks that every include between the project's libraries points down the layers of
bench/README.md: a file may include only the components its own component is allowed to use.
Usage: check_layers.py SOURCE_DIR. Prints each violation as FILE:LINE: COMPONENT -> COMPONENT and
exits 1 if there is any."""
import os
import re
import sys

# Component of a source file, by the longest matching path prefix.
FOLDERS = [
    ("plant/units/", "units"),
    ("plant/", "plant"),
    ("controller/", "controller"),
    ("actuator_bridge/model/", "actuator"),
    ("actuator_bridge/apps/", "processes"),
    ("actuator_bridge/dds_bridge/", "processes"),
    ("actuator_bridge/", "can"),
    ("idl/", "msg"),
    ("bench/cmdline/", "cmdline"),
    ("bench/config/", "config"),
    ("bench/loop/", "loop"),
    ("bench/dds/", "dds"),
    ("bench/realtime/", "realtime"),
    ("bench/link/", "link"),
    ("bench/mil/", "mil"),
    ("bench/report/", "report"),
    ("bench/node/", "node"),
    ("bench/participants/", "processes"),
    ("bench/launcher/", "launcher"),
    ("bench/tools/", "tools"),
]

# Component of an include "hgv/<prefix>/..." (or "hgv/units.h").
PREFIXES = {
    "units.h": "units", "name_table.h": "units", "plant": "plant", "controller": "controller", "actuator": "actuator",
    "can": "can", "msg": "msg", "cmdline": "cmdline", "config": "config", "loop": "loop",
    "dds": "dds", "realtime": "realtime", "link": "link", "mil": "mil", "report": "report", "node": "node",
    "launcher": "launcher",
}

PURE = {"units", "plant", "controller", "actuator"}
# Who may use whom (bench/README.md). Every component may include itself.
ALLOWED = {
    "units": set(),
    "plant": {"units"},
    "controller": {"units", "plant"},
    "actuator": {"units"},
    "msg": set(),
    "cmdline": set(),
    "can": {"units", "actuator"},
    "config": PURE | {"can", "loop"},
    "loop": PURE,
    "dds": {"units", "msg", "actuator"},
    "realtime": {"units"},
    "link": {"units", "realtime", "cmdline"},
    "mil": PURE | {"config", "loop"},
    "report": PURE | {"config", "loop", "mil", "realtime"},
    "node": PURE | {"cmdline", "msg", "dds", "config", "realtime", "loop"},
    "processes": PURE | {"cmdline", "msg", "can", "dds", "config", "realtime", "loop", "node"},
    "launcher": PURE | {"cmdline", "msg", "can", "dds", "config", "realtime", "link", "loop", "mil",
                         "report", "node"},
    "tools": PURE | {"cmdline", "msg", "can", "dds", "config", "realtime", "link", "loop", "mil",
                     "report", "node", "launcher"},
}

INCLUDE = re.compile(r'^\s*#\s*include\s+"hgv/([A-Za-z0-9_.]+)')


def component_of(path):
    for prefix, name in FOLDERS:
        if path.startswith(prefix):
            return name
    return None


def main(root):
    violations = []
    checked = 0
    for top in ("plant", "controller", "actuator_bridge", "idl", "bench"):
        for folder, _, files in os.walk(os.path.join(root, top)):
            for f in files:
                if not f.endswith((".h", ".cc", ".hpp", ".cpp")):
                    continue
                full = os.path.join(folder, f)
                rel = os.path.relpath(full, root)
                src = component_of(rel)
                if src is None:
                    continue
                checked += 1
                with open(full, encoding="utf-8") as text:
                    for number, line in enumerate(text, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        dst = PREFIXES.get(m.group(1))
                        if dst is None:
                            violations.append(f"{rel}:{number}: unknown component hgv/{m.group(1)}")
                        elif dst != src and dst not in ALLOWED[src]:
                            violations.append(f"{rel}:{number}: {src} -> {dst} runs against the layers")
    for v in violations:
        print(v)
    print(f"{checked} files checked, {len(violations)} includes against the layers")
    return 1 if violations or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
