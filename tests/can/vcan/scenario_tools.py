#!/usr/bin/python3
"""Third-party tools on the bus: candump sees the frames, its log decodes with the DBC and replays
with canplayer; an actuator written with python-can from actuator_bridge/README.md alone works
with the bridge."""
import os
import re
import signal
import subprocess
import time

from vcan_lib import Scenario, crc8_j1850, read_candump_log

S = Scenario("CAN tools on vcan")
RELAXED = S.relaxed_config("relaxed.yaml")
SURF = ["aileron", "elevator", "rudder"]


# A protocol-free ID. The sentinels replace fixed sleeps: the first proves candump is listening
# before the traffic starts, the second that it has taken everything before we stop it. candump is
# line-buffered (to see them arrive) with a large receive buffer (a guest stalled by a loaded host
# must not drop frames).
SENTINEL = 0x7F0


class CandumpCapture:
    def __init__(self, iface, path):
        self.iface, self.path = iface, path
        self.proc = subprocess.Popen(["stdbuf", "-oL", "candump", "-L", "-r", "4194304", iface],
                                     stdout=open(path, "w"))
        S.procs.append(self.proc)
        self._sentinel(b"\x01")

    def _sentinel(self, payload, timeout_s=20.0):
        deadline = time.monotonic() + timeout_s
        while payload not in [d for _, c, d in read_candump_log(self.path) if c == SENTINEL]:
            if time.monotonic() > deadline:
                raise RuntimeError(f"candump on {self.iface} never saw sentinel {payload.hex()}")
            S.sh(f"cansend {self.iface} {SENTINEL:03X}#{payload.hex()}")
            time.sleep(0.05)

    def stop(self):
        """The frames between the sentinels."""
        self._sentinel(b"\x02")
        self.proc.send_signal(signal.SIGINT)
        self.proc.wait(timeout=10)
        got = read_candump_log(self.path)
        start = max(i for i, (_, c, d) in enumerate(got) if c == SENTINEL and d == b"\x01")
        end = min(i for i, (_, c, d) in enumerate(got) if c == SENTINEL and d == b"\x02")
        return [f for f in got[start + 1:end] if f[1] != SENTINEL]


def read_dbc(path):
    """BO_/SG_ of the DBC -> {id: {signal: (start, length, signed, factor)}}, Intel only."""
    msgs, cur = {}, None
    for line in open(path):
        m = re.match(r"BO_ (\d+) (\w+):", line)
        if m:
            cur = int(m.group(1))
            msgs[cur] = {}
        m = re.match(r" SG_ (\w+) : (\d+)\|(\d+)@1([+-]) \(([-\d.]+),", line)
        if m and cur is not None:
            msgs[cur][m.group(1)] = (int(m.group(2)), int(m.group(3)), m.group(4) == "-",
                                     float(m.group(5)))
    return msgs


def signal_value(sig, data):
    start, length, signed, factor = sig
    raw = (int.from_bytes(data, "little") >> start) & ((1 << length) - 1)
    if signed and raw >> (length - 1):
        raw -= 1 << length
    return raw * factor


# --- candump and the DBC ------------------------------------------------------------------
S.section("candump logs a probe run; the DBC decodes the log; every frame's E2E checks")
log = S.path("run.log")
capture = CandumpCapture("vcan0", log)
emu = S.emulator(config=RELAXED)
r = S.probe("--lockstep", "--steps", "200", "--command-deg", "2,-3,4", "--sine-amp-deg", "3",
            "--trace", "--step-timeout-ms", "1000", config=RELAXED)
S.stop(emu)
frames = capture.stop()
# canplayer below replays the log file: keep only the frames between the sentinels in it.
with open(log, "w") as f:
    for ts, cid, data in frames:
        f.write(f"({ts:.6f}) vcan0 {cid:03X}#{data.hex().upper()}\n")
count = {}
for _, cid, _ in frames:
    count[cid] = count.get(cid, 0) + 1
for i in range(3):
    S.check(count.get(0x110 + i, 0) == 200, f"{SURF[i]}: candump saw 200 commands "
                                            f"(0x{0x110 + i:X}: {count.get(0x110 + i, 0)})")
    S.check(count.get(0x210 + i, 0) == 200, f"{SURF[i]}: candump saw 200 feedbacks")
    S.check(count.get(0x710 + i, 0) >= 1, f"{SURF[i]}: candump saw heartbeats")
data_ids = {}
for i in range(3):
    data_ids.update({0x110 + i: 0x310 + i, 0x120 + i: 0x320 + i, 0x210 + i: 0x410 + i,
                     0x710 + i: 0x510 + i})
bad = [f for f in frames if f[1] in data_ids and (
    f[2][0] != crc8_j1850(bytes([data_ids[f[1]] & 0xFF, 0]) + f[2][1:])
    or f[2][1] >> 4 != (data_ids[f[1]] >> 8) & 0xF)]
S.check(not bad and len(frames) >= 1200, f"all {len(frames)} logged frames pass the README's E2E check")
dbc = read_dbc(os.path.join(S.src, "config/hgv_actuators.dbc"))
for i in range(3):
    fb = [(signal_value(dbc[0x210 + i]["Step"], d), signal_value(dbc[0x210 + i]["Position"], d))
          for _, cid, d in frames if cid == 0x210 + i]
    want = [(row[8 + i], row[5 + i]) for row in r["trace"]]
    match = len(fb) == len(want) and all(a[0] == b[0] and abs(a[1] - b[1]) < 1e-6
                                         for a, b in zip(fb, want))
    S.check(match, f"{SURF[i]}: DBC-decoded (step, position) of the log equal the bridge's feedback")
    cmd = [signal_value(dbc[0x110 + i]["DeflectionCmd"], d) for _, cid, d in frames
           if cid == 0x110 + i]
    S.check(all(abs(a - row[2 + i]) < 1e-6 for a, row in zip(cmd, r["trace"])),
            f"{SURF[i]}: DBC-decoded commands equal what the bridge sent")

# --- canplayer ----------------------------------------------------------------------------
S.section("canplayer replays the log onto vcan1; candump there sees the same frames")
replay_log = S.path("replay.log")
capture = CandumpCapture("vcan1", replay_log)
t = time.monotonic()
played = subprocess.run(["canplayer", "-I", log, "vcan1=vcan0"], capture_output=True, timeout=60)
took = time.monotonic() - t
replayed = capture.stop()
S.check(played.returncode == 0, "canplayer ran")
S.check([(c, d) for _, c, d in replayed] == [(c, d) for _, c, d in frames],
        f"replay: {len(replayed)} frames, identical to the {len(frames)} logged, in order")
span = frames[-1][0] - frames[0][0]
print(f"  log spans {span:.2f} s, replay took {took:.2f} s (canplayer keeps the gaps)")

# --- a python-can actuator ----------------------------------------------------------------
S.section("an actuator written with python-can from the README alone, driven by the bridge")
stats = S.path("pyservo.json")
ready = S.path("pyservo.ready")
py = S.spawn(["/usr/bin/python3", os.path.join(os.path.dirname(__file__), "python_servo.py"),
              "--stats", stats, "--ready-file", ready], ready_file=ready)
r = S.probe("--lockstep", "--steps", "300", "--command-deg", "1,2,-3", "--sine-amp-deg", "5",
            "--trace", "--step-timeout-ms", "1000", "--wait-servos-s", "5", config=RELAXED)
py.terminate()
py.wait(timeout=10)
import json
st = json.load(open(stats))
S.check(r["servos_seen"], "the bridge took the python servo's heartbeats")
S.check(r["steps_answered"] == 300, f"300 steps answered ({r['steps_answered']})")
S.check(r["counters"]["rejected_total"] == 0, "the bridge rejected none of its frames")
S.check(all(abs(row[5 + i] - row[2 + i]) < 1e-6 for row in r["trace"] for i in range(3)),
        "its feedback is what it was commanded (an ideal servo)")
S.check(all(st[s]["ok"] == 300 and st[s]["rejected"] == 0 for s in SURF),
        f"it took every command with a good CRC and counter: {st}")
S.check(r["final_state"] == "operational", "bridge operational")
S.finish()
