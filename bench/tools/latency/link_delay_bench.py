#!/usr/bin/python3
"""What a delayed link adds to the bench's loop hops (issue 15): the paper scenario in real time,
plant, controller and bridge + servos in three netns hosts, run back to back in one sitting over
  veth       today's link, no delay;
  emu_0      the bench's link emulator with no delay (what carrying the link in user space costs);
  emu_delay  the emulator delaying what each host sends by --delay-ms;
repeated --sittings times, interleaved so that load drifts alike over all three. Per loop hop it
prints the medians and p99 of every run and the ratio of the delayed hop's median to delay + the
undelayed hop's median (against veth and against emu_0): the issue asks for each within 20 %.
Writes everything to OUT/link_delay_bench.json. Usage (as root):
  ./bench/hil bench links [--delay-ms 0.2] [--duration-s 3] [--sittings 3] [--out DIR]
A run whose clock offsets are uncertain by more than 1 ms is listed and left out of the medians."""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HOPS = ["controller_receives_measurements", "bridge_receives_command", "plant_receives_feedback"]


def config_text(source, duration_s, netem):
    link = ", netem: {%s}" % netem if netem is not None else ""
    hosts = "".join("    %s: {kind: netns%s, participants: [%s]}\n" % (h, link, p)
                    for h, p in (("sim", "plant"), ("fc", "controller"),
                                 ("rig", "bridge, servo_emulator")))
    return ("extends: %s/config/paper.yaml\n"
            "scenario:\n  duration_s: %g\n"
            "controllers: [proposed]\n"
            "bench:\n  mode: realtime\n"
            "  dds:\n    qos_profiles: %s/config/qos/hgv_qos.xml\n"
            "  can:\n    mapping: %s/config/can/emulated_servos.yaml\n    backend: cannelloni\n"
            "  supervision: {start_timeout_s: 30}\n"
            "  hosts:\n    lab: {kind: local, participants: [discovery_server]}\n%s"
            % (source, duration_s, source, source, hosts))


def run(args, name, netem, sitting):
    folder = os.path.join(args.out, "%s_%d" % (name, sitting))
    config = folder + ".yaml"
    with open(config, "w") as f:
        f.write(config_text(args.source, args.duration_s, netem))
    with open(folder + ".log", "w") as log:
        code = subprocess.call([args.launcher, config, "--out", folder], stdout=log,
                               stderr=subprocess.STDOUT)
    if code != 0:
        sys.exit("%s: hil_launcher exited %d, see %s.log" % (name, code, folder))
    with open(os.path.join(folder, "latency.json")) as f:
        latency = json.load(f)
    hops = latency["hops"]
    # The hops are corrected by each host's measured offset: a run whose offsets are uncertain by
    # more than a millisecond (a stalled exchange on a loaded machine) says nothing about them.
    uncertainty = max(h["uncertainty_us"] for h in latency["clock_offsets"]["hosts"].values())
    with open(os.path.join(folder, "summary.json")) as f:
        links = json.load(f)["placement"].get("links", {})
    return {"hops": {h: {"p50_us": hops[h]["p50"], "p99_us": hops[h]["p99"],
                         "count": hops[h]["count"]} for h in HOPS},
            "links": links, "folder": folder, "max_offset_uncertainty_us": uncertainty,
            "used": uncertainty <= 1000.0}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--launcher", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--out", default="runs/link_delay_bench")
    p.add_argument("--delay-ms", type=float, default=0.2)
    p.add_argument("--duration-s", type=float, default=3.0)
    p.add_argument("--sittings", type=int, default=3)
    args = p.parse_args()
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    variants = [("veth", None), ("emu_0", "delay_ms: 0"),
                ("emu_delay", "delay_ms: %g" % args.delay_ms)]
    result = {"delay_ms": args.delay_ms, "duration_s": args.duration_s,
              "loadavg_before": open("/proc/loadavg").read().split()[:3], "runs": {}}
    started = time.time()
    for sitting in range(args.sittings):
        for name, netem in variants:
            print("sitting %d: %s ..." % (sitting + 1, name), flush=True)
            result["runs"].setdefault(name, []).append(run(args, name, netem, sitting))
    result["wall_s"] = time.time() - started
    result["loadavg_after"] = open("/proc/loadavg").read().split()[:3]
    delay_us = args.delay_ms * 1e3
    for name, runs in result["runs"].items():
        for r in runs:
            print("%-10s %s: %s, offsets uncertain by up to %.0f us%s" %
                  (name, r["folder"], " ".join("%.0f/%.0f" % (v["p50_us"], v["p99_us"])
                                               for v in r["hops"].values()),
                   r["max_offset_uncertainty_us"], "" if r["used"] else ": left out"))
    med = lambda name, hop, key: statistics.median(
        [r["hops"][hop][key] for r in result["runs"][name] if r["used"]] or [float("nan")])
    print("\nper-hop latency across three netns hosts, real time, %d sitting(s) of %g s each, "
          "load %s -> %s (median over sittings; us)" %
          (args.sittings, args.duration_s, " ".join(result["loadavg_before"]),
           " ".join(result["loadavg_after"])))
    print("%-34s %15s %15s %15s %12s %12s" % ("hop", "veth p50/p99", "emu 0 p50/p99",
                                              "emu %g p50/p99" % args.delay_ms,
                                              "/(d+veth)", "/(d+emu 0)"))
    result["ratios"] = {}
    for hop in HOPS:
        cells = ["%6.0f/%-8.0f" % (med(n, hop, "p50_us"), med(n, hop, "p99_us"))
                 for n, _ in variants]
        r_veth = med("emu_delay", hop, "p50_us") / (delay_us + med("veth", hop, "p50_us"))
        r_emu = med("emu_delay", hop, "p50_us") / (delay_us + med("emu_0", hop, "p50_us"))
        result["ratios"][hop] = {"delayed_over_delay_plus_veth": r_veth,
                                 "delayed_over_delay_plus_emu_0": r_emu}
        print("%-34s %15s %15s %15s %12.3f %12.3f" % (hop, *cells, r_veth, r_emu))
    late = [l["lateness_us"] for r in result["runs"]["emu_delay"]
            for h, l in r["links"].items() if h != "link_emulator"]
    if late:
        print("emulator release lateness (per link and run): p50 %s us, p99 %s us" %
              (" ".join("%.0f" % x["p50"] for x in late), " ".join("%.0f" % x["p99"] for x in late)))
        emu = result["runs"]["emu_delay"][0]["links"].get("link_emulator", {})
        print("emulator: %s, polling %s us before each release, CPU %s s in a %g s run" %
              (emu.get("scheduling", "?"), emu.get("spin_us", "?"), emu.get("cpu_s", "?"),
               args.duration_s))
    with open(os.path.join(args.out, "link_delay_bench.json"), "w") as f:
        json.dump(result, f, indent=1)
    print("results in %s/link_delay_bench.json" % args.out)


if __name__ == "__main__":
    main()
