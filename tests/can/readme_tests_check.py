#!/usr/bin/python3
"""Every statement of actuator_bridge/README.md's "Timeouts and fail-safe" and "Servo side"
tables names a test, and every test it names exists (TEST(Suite, Name) under tests/). A bare
name is in the section's default suite (ServoSide in "Servo side", Bridge otherwise).
Usage: readme_tests_check.py SOURCE_DIR. Exits 1 naming each row without a test or missing test."""
import os
import re
import sys


def tests_in(root):
    found = set()
    for folder, _, files in os.walk(os.path.join(root, "tests")):
        for f in files:
            if f.endswith(".cc"):
                text = open(os.path.join(folder, f), encoding="utf-8").read()
                found.update(re.findall(r"\bTEST(?:_F)?\((\w+),\s*(\w+)\)", text))
    return found


def rows(readme, heading, next_heading):
    text = readme[readme.index(heading):]
    text = text[:text.index(next_heading)] if next_heading in text else text
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 2 and line.startswith("|") and not set(cells[1]) <= set("- ") \
                and cells[1] != "test":
            yield cells


def main(root):
    readme = open(os.path.join(root, "actuator_bridge/README.md"), encoding="utf-8").read()
    known = tests_in(root)
    errors, named = [], 0
    for heading, nxt, suite in (("## Timeouts and fail-safe", "## Servo side", "Bridge"),
                                ("## Servo side", "## The bridge's CAN half", "ServoSide")):
        for statement, test_cell in rows(readme, heading, nxt):
            names = re.findall(r"`([A-Za-z_][\w.]*)`", test_cell)
            gtest = [n for n in names if n[0].isupper()]
            if not names:
                errors.append(f"{heading}: no test for: {statement[:70]}")
            for n in gtest:
                s, _, t = n.rpartition(".")
                named += 1
                if (s or suite, t) not in known:
                    errors.append(f"{heading}: test {s or suite}.{t} does not exist")
    for e in errors:
        print(e)
    print(f"{named} named tests checked, {len(errors)} problems")
    return 1 if errors or named == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
