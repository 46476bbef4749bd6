#!/usr/bin/python3
"""The split placement's CAN link under faults: the servo emulator and hgv_can_gateway on vcan0
inside user-mode Linux, the bridge's CAN half (the probe) on the host reaching them over UDP in the
cannelloni format, through a tap inside a network namespace of this test's own (the launcher's
recipe: bench/launcher/README.md, "Where CAN runs"). netem delay on the guest's eth0 (the tap's far
end: this host's kernel has no netem) and netem loss on the guest's vcan0 lead to the bridge's
documented fail-safe and counters; without them every step is answered. It also prints the CAN
round trip through the gateway: measured through user-mode Linux, not a performance figure.
Needs root and linux.uml; run directly, not through vcan_run.sh (it boots its own guest)."""
import json
import os
import shutil
import subprocess
import sys
import time

if os.geteuid() != 0 or not shutil.which("linux.uml") or not os.path.exists("/dev/net/tun"):
    print("skipped: needs root, /dev/net/tun and linux.uml")
    sys.exit(77)
if os.environ.get("HGV_SPLIT_LINK_NS") != "1":
    # A network namespace of our own: the addresses below exist only in it, and it goes with us.
    os.environ["HGV_SPLIT_LINK_NS"] = "1"
    os.execvp("unshare", ["unshare", "-n", sys.executable] + sys.argv)

from vcan_lib import Scenario, rejected, surface_sum

S = Scenario("the split placement's UDP link through hgv_can_gateway")
SURF = ["aileron", "elevator", "rudder"]
HOST, GUEST = "10.231.0.1", "10.231.0.2"
LINK = [("backend: socketcan", "backend: cannelloni"),
        ("interface: vcan0", f"interface: local={HOST}:20000,remote={GUEST}:20001")]
gateway = os.path.join(os.path.dirname(S.args.emulator), "hgv_can_gateway")
for c in ["ip link set lo up", f"ip addr add {HOST}/32 dev lo",
          "ip tuntap add dev hgvtap0 mode tap", "ip link set hgvtap0 addrgenmode none",
          "ip link set hgvtap0 up", f"ip route add {GUEST}/32 dev hgvtap0 src {HOST}"]:
    S.sh(c)

# The guest runs the gateway, then each command file the test writes (cmd.N -> done.N).
init = S.path("guest-init.sh")
with open(init, "w") as f:
    f.write(f"""#!/bin/sh
export PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root
mount -t proc proc /proc; mount -t sysfs sys /sys
ip link set lo up
M=/usr/lib/uml/modules/$(uname -r)/kernel
for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko net/sched/sch_netem.ko; do insmod $M/$m; done
insmod $M/drivers/net/can/vcan.ko echo=1
ip link add dev vcan0 type vcan && ip link set up vcan0
ip addr add {GUEST}/30 dev eth0 && ip link set eth0 up
cd {S.tmp}
{gateway} -I vcan0 --udp local={GUEST}:20001,remote={HOST}:20000 --ready-file gw.ready \\
  --stats-json gw.json > gw.log 2>&1 &
GW=$!
n=0
while [ ! -e stop ]; do
  if [ -e cmd.$n ]; then sh cmd.$n > out.$n 2>&1; echo $? > done.$n; n=$((n+1)); fi
  sleep 0.05
done
kill -TERM $GW; wait $GW
poweroff -f
""")
os.chmod(init, 0o755)
uml = S.spawn(["linux.uml", "mem=256M", "root=/dev/root", "rootfstype=hostfs", "rootflags=/", "rw",
               "quiet", f"init={init}", "eth0=tuntap,hgvtap0", "con=null", "con0=fd:0,fd:1"],
              log=S.path("console.log"))


def wait_file(path, what, timeout=60):
    deadline = time.monotonic() + timeout
    while not os.path.exists(path):
        if uml.poll() is not None or time.monotonic() > deadline:
            raise RuntimeError(f"{what} not there; guest console: " + open(S.path("console.log")).read())
        time.sleep(0.02)


def guest(cmd):
    n = guest.n
    guest.n += 1
    open(S.path(f"cmd.{n}"), "w").write(cmd + "\n")
    done = S.path(f"done.{n}")
    wait_file(done, f"guest command '{cmd}'")
    while not open(done).read().strip():  # the shell creates the file, then writes the status
        time.sleep(0.02)
    status = int(open(done).read())
    if status != 0:
        raise RuntimeError(f"guest: '{cmd}' failed: " + open(S.path(f"out.{n}")).read())


guest.n = 0


def pair(name, replacements=()):
    """The servo side's config (vcan0 in the guest) and the bridge side's (the UDP link)."""
    return (S.config_with(f"{name}-servo.yaml", list(replacements)),
            S.config_with(f"{name}-bridge.yaml", list(replacements) + LINK))


def start_emulator(config, name):
    ready = S.path(f"{name}.ready")
    guest(f"{S.args.emulator} -c {config} --ready-file {ready} --stats-json {S.path(name + '.json')}"
          f" > {S.path(name + '.log')} 2>&1 & echo $! > {S.path(name + '.pid')}")
    wait_file(ready, name)


def stop_emulator(name):
    pid = open(S.path(f"{name}.pid")).read().strip()
    guest(f"kill -TERM {pid}; while kill -0 {pid} 2>/dev/null; do sleep 0.05; done")
    return json.load(open(S.path(f"{name}.json")))


def causes_seen(report):
    return {c for h in report["state_history"] for c in h["causes"].split(",") if c}


wait_file(S.path("gw.ready"), "the gateway")
try:
    S.section("no fault: every lockstep step answered through the gateway")
    servo_cfg, bridge_cfg = pair("relaxed", [("heartbeat_timeout_s: 0.25", "heartbeat_timeout_s: 5.0"),
                                             ("feedback_timeout_s: 0.25", "feedback_timeout_s: 5.0"),
                                             ("command_timeout_s: 0.25", "command_timeout_s: 40.0"),
                                             ("command_timeout_s: 0.5 ", "command_timeout_s: 50.0 ")])
    start_emulator(servo_cfg, "emu_clean")
    r = S.probe("--lockstep", "--steps", "500", "--command-deg", "1,1,1", "--step-timeout-ms",
                "1000", "--wait-servos-s", "10", config=bridge_cfg)
    stop_emulator("emu_clean")
    S.check(r["steps_answered"] == 500 and r["counters"]["failsafe_entries"] == 0,
            f"{r['steps_answered']} of 500 steps answered, no fail-safe")
    rtt = r["round_trip_us"]
    print(f"  CAN round trip through the gateway (measured through user-mode Linux, not a "
          f"performance figure): median {rtt['median']:.0f} us, min {rtt['min']:.0f} us, "
          f"{rtt['count']} frames", flush=True)

    S.section("netem delay 400 ms on the guest's eth0 (the link): answers come too late")
    servo_cfg, bridge_cfg = pair("plain")
    guest("tc qdisc add dev eth0 root netem delay 400ms")
    start_emulator(servo_cfg, "emu_delay")
    r = S.probe("--lockstep", "--steps", "100", "--pace-s", "0.02", "--command-deg", "1,1,1",
                "--step-timeout-ms", "20", "--wait-servos-s", "10", config=bridge_cfg)
    stop_emulator("emu_delay")
    guest("tc qdisc del dev eth0 root")
    S.check(r["servos_seen"], "heartbeats arrive, late")
    S.check(surface_sum(r, "feedback_timeouts") >= 1,
            f"feedback timeouts counted ({surface_sum(r, 'feedback_timeouts')})")
    S.check(r["counters"]["failsafe_entries"] >= 1 and "feedback_stopped" in causes_seen(r),
            f"fail-safe entered, cause feedback_stopped ({r['counters']['failsafe_entries']} entries)")
    rtt = r["round_trip_us"]
    S.check(rtt["count"] > 0 and rtt["min"] >= 400000,
            f"late answers still matched by step: round trip min {rtt.get('min', 0) / 1000:.0f} ms"
            f" >= 400 ms")

    S.section("netem loss 20 % on the guest's vcan0")
    loss = [("command_timeout_s: 0.25", "command_timeout_s: 40.0"),
            ("command_timeout_s: 0.5 ", "command_timeout_s: 50.0 ")]
    servo_cfg, bridge_cfg = pair("loss", loss)
    guest("tc qdisc add dev vcan0 root netem loss 20%")
    start_emulator(servo_cfg, "emu_loss")
    r = S.probe("--lockstep", "--steps", "300", "--command-deg", "1,1,1", "--step-timeout-ms", "20",
                "--wait-servos-s", "10", config=bridge_cfg)
    stats = stop_emulator("emu_loss")
    guest("tc qdisc del dev vcan0 root")
    lost = surface_sum(r, "lost_frames")
    skipped = sum(rejected(r, s, "counter_skipped") for s in SURF)
    S.check(0 < r["steps_answered"] < 270,
            f"{r['steps_answered']} of 300 steps fully answered (each needs 6 frames through)")
    S.check(lost + skipped >= 10, f"the gaps show in the E2E counters: {lost} lost frames "
                                  f"tolerated, {skipped} rejected after longer gaps")
    accepted = sum(stats[s]["commands_accepted"] for s in SURF)
    S.check(accepted < 900, f"the servos took {accepted} of 900 commands")
    S.check(causes_seen(r) <= {"servo_silent", "feedback_stopped"},
            f"fail-safe only for silence, if at all: {sorted(causes_seen(r))}")
finally:
    open(S.path("stop"), "w").write("stop\n")
    try:
        uml.wait(timeout=30)
    except subprocess.TimeoutExpired:
        uml.kill()
gw = json.load(open(S.path("gw.json"))) if os.path.exists(S.path("gw.json")) else {}
# At least the 1500 command frames of the clean run (the faulty runs send fewer, in fail-safe).
S.check(gw.get("udp_to_can", {}).get("frames", 0) >= 1500 and gw["datagrams"]["malformed"] == 0
        and gw["udp_to_can"]["dropped"] == 0,
        f"the gateway forwarded {gw.get('udp_to_can', {}).get('frames')} commands and "
        f"{gw.get('can_to_udp', {}).get('frames')} answers, none dropped, no malformed datagram")
S.finish()
