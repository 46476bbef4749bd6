#!/usr/bin/python3
"""Bus faults lead to the documented fail-safe and counters, never to a crash or a hang: frame loss
and delay injected with tc netem, frames with a wrong CRC or counter sent with cansend, a flood
from cangen, spoofed bus-off error frames (counted, no fail-safe), and a servo that stops talking."""
import json
import os
import signal
import socket
import struct
import subprocess
import time

from vcan_lib import Scenario, e2e_frame, rejected, surface_sum

S = Scenario("bus faults on vcan")
SURF = ["aileron", "elevator", "rudder"]


def causes_seen(report):
    return {c for h in report["state_history"] for c in h["causes"].split(",") if c}


# --- frame loss ---------------------------------------------------------------------------
S.section("tc netem loss 20% on vcan0")
S.sh("tc qdisc add dev vcan0 root netem loss 20%")
# The real heartbeat and feedback timeouts stay; only the caller's keepalive timeouts are long, so
# that a guest stalled by a loaded host is not mistaken for a caller that stopped.
loss_cfg = S.config_with("loss.yaml", [("command_timeout_s: 0.25", "command_timeout_s: 40.0"),
                                       ("command_timeout_s: 0.5 ", "command_timeout_s: 50.0 ")])
emu = S.emulator(name="emu_loss", config=loss_cfg)
r = S.probe("--lockstep", "--steps", "300", "--command-deg", "1,1,1", "--step-timeout-ms", "20",
            "--wait-servos-s", "3", config=loss_cfg)
stats = S.stop(emu)
S.sh("tc qdisc del dev vcan0 root")
lost = surface_sum(r, "lost_frames")
skipped = sum(rejected(r, s, "counter_skipped") for s in SURF)
S.check(r["steps_sent"] == 300 and r["_took_s"] < 60, f"all 300 steps sent in {r['_took_s']:.1f} s")
S.check(0 < r["steps_answered"] < 270,
        f"{r['steps_answered']} of 300 steps fully answered (each needs 6 frames through)")
S.check(lost + skipped >= 10, f"the gaps show in the E2E counters: {lost} lost frames tolerated, "
                              f"{skipped} frames after longer gaps rejected (counter_skipped)")
accepted = sum(stats[s]["commands_accepted"] for s in SURF)
S.check(accepted < 900, f"the servos took {accepted} of 900 commands")
S.check(causes_seen(r) <= {"servo_silent", "feedback_stopped"},
        f"fail-safe only for silence, if at all: {sorted(causes_seen(r))}")

# --- delay --------------------------------------------------------------------------------
S.section("tc netem delay 400 ms on vcan0: answers come too late")
S.sh("tc qdisc add dev vcan0 root netem delay 400ms")
emu = S.emulator(name="emu_delay")
r = S.probe("--lockstep", "--steps", "100", "--pace-s", "0.02", "--command-deg", "1,1,1",
            "--step-timeout-ms", "20", "--wait-servos-s", "3")
S.stop(emu)
S.sh("tc qdisc del dev vcan0 root")
S.check(r["servos_seen"], "heartbeats arrive, late")
S.check(surface_sum(r, "feedback_timeouts") >= 1, f"feedback timeouts counted "
                                                   f"({surface_sum(r, 'feedback_timeouts')})")
S.check(r["counters"]["failsafe_entries"] >= 1 and "feedback_stopped" in causes_seen(r),
        f"fail-safe entered, cause feedback_stopped ({r['counters']['failsafe_entries']} entries)")
rtt = r["round_trip_us"]
S.check(rtt["count"] > 0 and rtt["min"] >= 800000,
        f"late answers still matched by step: round trip min {rtt.get('min', 0) / 1000:.0f} ms "
        f">= 2 x 400 ms")
relaxed = S.relaxed_config("relaxed.yaml")
emu = S.emulator(name="emu_nodelay", config=relaxed)
r = S.probe("--lockstep", "--steps", "50", "--command-deg", "1,1,1", "--step-timeout-ms", "1000",
            config=relaxed)
S.stop(emu)
S.check(r["steps_answered"] == 50 and r["counters"]["failsafe_entries"] == 0,
        "delay removed: every step answered, no fail-safe")

# --- cansend: wrong CRC, counter, data ID, DLC, range; bus-off; a cangen flood ------------------
S.section("frames injected with cansend and cangen while the bridge is paused")
# Long timeouts: no keepalive (so no servo answer) during the pause however slow cansend is, and
# no silence from a stalled guest that would resync the counters.
cfg = S.relaxed_config("long_timeouts.yaml")
# A raw socket of our own keeps the last rudder feedback and aileron command for the copies.
tap = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
tap.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
tap.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FILTER,
               struct.pack("=IIII", 0x212, 0x7FF, 0x110, 0x7FF))
tap.bind(("vcan0",))
tap.setblocking(False)
emu = S.emulator(config=cfg, name="emu_inject")
paused = S.path("paused")
resume = S.path("resume")
out = S.path("inject.json")
probe = S.spawn(S.probe_argv("--lockstep", "--steps", "200", "--command-deg", "1,2,3",
                             "--step-timeout-ms", "100", "--pause-at-step", "100", "--pause-s",
                             "30", "--pause-file", paused, "--resume-file", resume, "--trace", config=cfg,
                             out=out))
deadline = time.monotonic() + 30
while not os.path.exists(paused) and time.monotonic() < deadline and probe.poll() is None:
    time.sleep(0.02)
time.sleep(0.2)
last = {}
while True:
    try:
        raw = tap.recv(16)
    except BlockingIOError:
        break
    cid, dlc, data = struct.unpack("=IB3x8s", raw)
    last[cid] = data[:dlc]
last_fb, last_cmd = last[0x212], last[0x110]
c = last_fb[1] & 0x0F


def cansend(cid, data):
    S.sh(f"cansend vcan0 {cid:03X}#{data.hex().upper()}")


for x in (0x55, 0xAA, 0x0F):                                   # 3 x wrong CRC
    cansend(0x212, bytes([last_fb[0] ^ x]) + last_fb[1:])
cansend(0x212, last_fb[:7])                                    # DLC 7
cansend(0x212, e2e_frame(0x512, (c + 1) % 15, last_fb[2:]))    # the heartbeat's data ID
cansend(0x212, last_fb)                                        # replayed: repeated counter
cansend(0x212, e2e_frame(0x412, (c + 1) % 15,                  # good E2E, 40 deg: range
                         (4000).to_bytes(2, "little") + last_fb[4:6] + bytes(2)))
for _ in range(2):                                             # 2 x corrupted command
    cansend(0x110, bytes([last_cmd[0] ^ 0x55]) + last_cmd[1:])
S.sh("cansend vcan0 20000040#0000000000000000")                # error frame: bus-off
time.sleep(0.2)
S.sh("cansend vcan0 20000100#0000000000000000")                # error frame: restarted
S.sh("cangen vcan0 -I 211 -L 8 -D r -g 1 -n 200")              # random frames on the elevator
time.sleep(0.5)
open(resume, "w").write("go\n")
probe.wait(timeout=60)
tap.close()
stats = S.stop(emu)
r = json.load(open(out))
expect = {"crc": 3, "dlc": 1, "data_id": 1, "counter_repeated": 2, "range": 1,
          "counter_skipped": 0, "counter_invalid": 0, "step": 0}
got = r["counters"]["surfaces"]["rudder"]["rejected"]
if got != expect:
    print("  debug: last rudder feedback", last_fb.hex(), "trace 98..102:", r["trace"][98:103])
    print("  debug:", r["counters"]["surfaces"]["rudder"])
S.check(got == expect, f"rudder rejections by reason {got} "
                       "(repeated: the replay, then the servo's own next frame after the range frame)")
S.check(r["counters"]["surfaces"]["aileron"]["rejected"] == {k: 0 for k in expect},
        "aileron: nothing rejected")
flood = sum(r["counters"]["surfaces"]["elevator"]["rejected"].values())
S.check(flood >= 195, f"elevator: {flood} of the 200 random frames rejected")
S.check(stats["aileron"]["commands_rejected"]["crc"] == 2, "the aileron servo rejected the 2 "
                                                           "corrupted commands (crc)")
# vcan has no controller state: a bus-off error frame anyone can send is a claim the interface
# does not confirm, so it is counted and changes nothing (issue 12: it forced the fail-safe).
S.check(r["counters"]["bus_off_frames"] == 1 and r["counters"]["bus_off_unconfirmed"] == 1
        and r["counters"]["bus_off_events"] == 0 and "bus_off" not in causes_seen(r),
        "spoofed bus-off error frame: counted (bus_off_frames 1, bus_off_unconfirmed 1), "
        "no fail-safe")
S.check(r["final_state"] == "operational", f"bridge operational at the end ({r['final_state']})")
S.check(r["steps_sent"] == 200 and r["steps_answered"] >= 198,
        f"{r['steps_answered']} of 200 steps answered")

# --- a servo that stops talking ------------------------------------------------------------
S.section("a servo that stops talking (SIGSTOP for 0.8 s), then a bridge that stops")
emu = S.emulator(name="emu_silent")
ready = S.path("probe.ready")
out = S.path("silent.json")
t = time.monotonic()
probe = S.spawn(S.probe_argv("--lockstep", "--steps", "400", "--pace-s", "0.005",
                             "--step-timeout-ms", "20", "--command-deg", "2,2,2", "--sine-amp-deg",
                             "5", "--trace", "--ready-file", ready, out=out), ready_file=ready)
time.sleep(0.4)
emu.send_signal(signal.SIGSTOP)
time.sleep(0.8)
emu.send_signal(signal.SIGCONT)
probe.wait(timeout=60)
took = time.monotonic() - t
r = json.load(open(out))
S.check(probe.returncode == 0 and took < 30, f"probe ended normally in {took:.1f} s")
S.check(all(r["counters"]["surfaces"][s]["heartbeat_timeouts"] >= 1 for s in SURF),
        "every servo's heartbeat timed out")
hist = r["state_history"]
entered = [h for h in hist if h["state"] == "failsafe" and "servo_silent" in h["causes"]]
S.check(bool(entered), "fail-safe entered, cause servo_silent")
S.check(bool(entered) and any(h["state"] == "operational" and h["t_s"] > entered[0]["t_s"]
                              for h in hist), "operational again once the servos talk")
rows = r["trace"]
runs, run = [], []
for row in rows:  # contiguous fail-safe stretches
    if row[11] == "failsafe":
        run.append(row)
    elif run:
        runs.append(run)
        run = []
if run:
    runs.append(run)
# The step during which the fail-safe began went out normally; its command is what is held.
S.check(bool(runs) and all(row[2:5] == rn[0][2:5] for rn in runs for row in rn),
        f"during the fail-safe ({sum(map(len, runs))} steps) the bridge held the last command: "
        + ", ".join(str(rn[0][2:5]) for rn in runs))
S.check(r["final_state"] == "operational", "bridge operational at the end")
time.sleep(0.8)  # past the servo's own 0.5 s command timeout
r = S.probe("--listen-only", "--linger-s", "0.3", "--wait-servos-s", "2")
stats = S.stop(emu)
S.check(all(r["heartbeat"][s]["state"] == 2 and r["heartbeat"][s]["error_flags"] & 0x04
            for s in SURF), "with the bridge gone each servo reports fail-safe hold (state 2) "
                            "and its command-timeout flag")
S.check(all(stats[s]["command_timeouts"] >= 1 for s in SURF), "the emulator counted its timeouts")
S.finish()
