"""`./bench/hil check-actuator` on a real vcan0: it passes on the built-in emulator and on a
third-party lockstep actuator written with python-can from the README (python_actuator.py), and
fails that actuator made wrong on purpose, naming the check: CRC polynomial -> e2e, no heartbeat
-> heartbeat, position sign -> step_response. Outcomes are read from the JUnit XML."""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

from vcan_lib import Scenario

CHECKER = sys.argv.pop(sys.argv.index("--checker") + 1)
sys.argv.remove("--checker")
S = Scenario("check-actuator on vcan")
PY = os.path.join(os.path.dirname(__file__), "python_actuator.py")
# The guest has one CPU at HZ 100: a python servo can stall past the real 0.25 s heartbeat
# timeout. The checks themselves keep the contract's figures (0.5 s servo timeout).
RELAXED = S.config_with("check.yaml", [("heartbeat_timeout_s: 0.25", "heartbeat_timeout_s: 5.0")])


def check(name):
    junit = S.path(f"{name}.xml")
    r = subprocess.run([CHECKER, "-c", RELAXED, "--interface", "vcan0", "--junit", junit,
                        "--servo-timeout-s", "0.5"],
                       capture_output=True, text=True, timeout=120)
    print("\n".join("    " + line for line in r.stdout.splitlines()), flush=True)
    outcome = {}
    for case in ET.parse(junit).getroot():
        outcome[case.get("name")] = ("FAIL" if case.find("failure") is not None else
                                     "skipped" if case.find("skipped") is not None else "pass")
    return r.returncode, outcome


S.section("the built-in emulator")
emu = S.emulator(name="emu_check")
rc, out = check("emulator")
S.stop(emu)
S.check(rc == 0 and set(out.values()) == {"pass"} and len(out) == 10,
        f"built-in emulator: every check passes, exit 0 ({rc})")

for broken, failing in (("none", None), ("crc", "e2e"), ("heartbeat", "heartbeat"),
                        ("sign", "step_response")):
    S.section(f"python-can actuator, broken: {broken}")
    ready = S.path(f"py_{broken}.ready")
    py = S.spawn(["/usr/bin/python3", PY, "--broken", broken, "--stats", S.path(f"py_{broken}.json"),
                  "--ready-file", ready], ready_file=ready)
    rc, out = check(f"python_{broken}")
    py.terminate()
    py.wait(timeout=10)
    if failing is None:
        S.check(rc == 0 and set(out.values()) == {"pass"},
                f"python-can actuator: every check passes, exit 0 ({rc}, {out})")
    else:
        S.check(rc == 1 and out.get(failing) == "FAIL",
                f"broken {broken}: exit 1, check '{failing}' fails ({rc}, {out.get(failing)})")
S.finish()
