#!/usr/bin/python3
"""Checks the size rules of the developers' guide on the project's C++ sources (tests, generated
code and build folders aside): no source file over 400 lines, no function over 80 lines, no main()
over 60 lines. Function extents come from Universal Ctags (--fields=+ne).
Usage: check_sizes.py SOURCE_DIR. Prints each breach and exits 1 if there is any."""
import json
import os
import subprocess
import sys

FOLDERS = ["plant", "controller", "actuator_bridge", "bench"]
MAX_FILE, MAX_FUNCTION, MAX_MAIN = 400, 80, 60
SOURCES = (".h", ".cc", ".hpp", ".cpp")


def main(root):
    breaches = []
    files = []
    for top in FOLDERS:
        for folder, _, names in os.walk(os.path.join(root, top)):
            files += [os.path.join(folder, n) for n in names if n.endswith(SOURCES)]
    for f in files:
        with open(f, encoding="utf-8") as text:
            lines = sum(1 for _ in text)
        if lines > MAX_FILE:
            breaches.append(f"{os.path.relpath(f, root)}: {lines} lines (at most {MAX_FILE})")
    out = subprocess.run(["ctags", "--languages=C++", "--kinds-C++=f", "--fields=+ne",
                          "--output-format=json", "-f", "-"] + files,
                         capture_output=True, text=True, check=True).stdout
    functions = 0
    for line in out.splitlines():
        tag = json.loads(line)
        if "end" not in tag:
            continue
        functions += 1
        length = tag["end"] - tag["line"] + 1
        limit = MAX_MAIN if tag["name"] == "main" else MAX_FUNCTION
        if length > limit:
            breaches.append(f"{os.path.relpath(tag['path'], root)}:{tag['line']}: {tag['name']} "
                            f"is {length} lines (at most {limit})")
    for b in breaches:
        print(b)
    print(f"{len(files)} files, {functions} functions checked, {len(breaches)} over the limits")
    return 1 if breaches or functions == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
