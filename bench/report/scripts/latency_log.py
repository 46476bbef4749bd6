#!/usr/bin/python3
"""Decode HGVLAT01 latency logs, compute hop statistics independently, plot histograms.

  latency_log.py decode LOG...            CSV: source,step,event,t_ns
  latency_log.py stats LOG... [--json F]  per-hop/loop count,min,p50,p90,p99,p99_9,max in us,
                                          exact nearest-rank from the samples (a second
                                          implementation of what hgv_latency_report computes)
  latency_log.py plot --out PNG (--log LOG... | --hist latency_hist.json)

Format (see bench/realtime/include/hgv/realtime/latency_log.h): header "HGVLAT01", u16 version 1,
u16 record size 16, u32 reserved; records <u32 step, u8 event, u8 source, u16 0, i64 t_ns>.
"""
import argparse
import json
import math
import struct
import sys

EVENTS = [
    "plant_cycle_release",
    "plant_publishes_measurements",
    "controller_receives_measurements",
    "controller_publishes_command",
    "bridge_receives_command",
    "can_command_sent",
    "servo_receives_command",
    "servo_sends_feedback",
    "bridge_receives_feedback",
    "bridge_publishes_feedback",
    "plant_receives_feedback",
]
LOOP_START, LOOP_END = 1, 10
RECORD = struct.Struct("<IBBHq")


def read_log(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 16 or data[:8] != b"HGVLAT01":
        sys.exit(f"{path}: not an HGVLAT01 latency log")
    version, size = struct.unpack_from("<HH", data, 8)
    if version != 1 or size != RECORD.size:
        sys.exit(f"{path}: version {version}, record size {size}; expected 1, 16")
    body = data[16:]
    if len(body) % RECORD.size:
        sys.exit(f"{path}: ends in a partial record")
    out = []
    for i, (step, event, source, _, t_ns) in enumerate(RECORD.iter_unpack(body)):
        if event >= len(EVENTS):
            sys.exit(f"{path}: record {i} has event id {event}")
        out.append((step, event, source, t_ns))
    return out


def samples(records):
    """Hop durations per name and loop durations, same rules as LatencyRecorder: the last mark
    of a (step, event) wins; a hop needs both of its events in the step."""
    steps = {}
    for step, event, _, t_ns in records:
        steps.setdefault(step, {})[event] = t_ns
    hops = {name: [] for name in EVENTS[1:]}
    loop = []
    for marks in steps.values():
        for e in range(1, len(EVENTS)):
            if e in marks and e - 1 in marks:
                hops[EVENTS[e]].append(marks[e] - marks[e - 1])
        if LOOP_START in marks and LOOP_END in marks:
            loop.append(marks[LOOP_END] - marks[LOOP_START])
    return hops, loop


def summary_us(values):
    if not values:
        return {k: 0 for k in ("count", "min", "p50", "p90", "p99", "p99_9", "max")}
    v = sorted(max(0, x) for x in values)
    n = len(v)

    def rank(p):
        r = math.ceil(p / 100.0 * n - 1e-9)
        return v[min(max(r, 1), n) - 1] / 1000.0

    return {"count": n, "min": v[0] / 1000.0, "p50": rank(50), "p90": rank(90),
            "p99": rank(99), "p99_9": rank(99.9), "max": v[-1] / 1000.0}


def cmd_decode(args):
    print("source,step,event,t_ns")
    for path in args.logs:
        for step, event, source, t_ns in read_log(path):
            print(f"{source},{step},{EVENTS[event]},{t_ns}")


def cmd_stats(args):
    records = [r for path in args.logs for r in read_log(path)]
    hops, loop = samples(records)
    result = {"loop_us": summary_us(loop), "hops": {k: summary_us(v) for k, v in hops.items()}}
    text = json.dumps(result, indent=2)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")
    else:
        print(text)


def cmd_plot(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    series = {}
    if args.hist:
        with open(args.hist) as f:
            dump = json.load(f)
        for name, rows in dump.items():
            if rows:
                series[name] = [((lo + hi) / 2.0 / 1000.0, c) for lo, hi, c in rows]
    else:
        records = [r for path in args.logs for r in read_log(path)]
        hops, loop = samples(records)
        raw = {"loop": loop, **{"hops." + k: v for k, v in hops.items() if v}}
        for name, values in raw.items():
            if values:
                series[name] = [(max(x, 1) / 1000.0, 1) for x in values]
    if not series:
        sys.exit("nothing to plot: no samples")
    fig, ax = plt.subplots(figsize=(10, 6))
    lo = min(x for s in series.values() for x, _ in s)
    hi = max(x for s in series.values() for x, _ in s)
    lo, hi = max(lo, 1e-3), max(hi, lo * 10)
    bins = [lo * (hi / lo) ** (i / 120.0) for i in range(121)]
    colors = plt.get_cmap("tab20").colors  # 11 series: tab10 would repeat a colour
    for i, (name, points) in enumerate(sorted(series.items(), key=lambda kv: kv[0] != "loop")):
        xs = [x for x, _ in points]
        ws = [c for _, c in points]
        loop = name == "loop"
        ax.hist(xs, bins=bins, weights=ws, histtype="step", linewidth=2.0 if loop else 1.0,
                color="black" if loop else colors[(2 * i) % 20 + (i // 10)], label=name)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("latency [us]")
    ax.set_ylabel("samples")
    ax.set_title(args.title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("decode")
    d.add_argument("logs", nargs="+")
    d.set_defaults(fn=cmd_decode)
    s = sub.add_parser("stats")
    s.add_argument("logs", nargs="+")
    s.add_argument("--json")
    s.set_defaults(fn=cmd_stats)
    g = sub.add_parser("plot")
    g.add_argument("--out", required=True)
    src = g.add_mutually_exclusive_group(required=True)
    src.add_argument("--log", dest="logs", nargs="+")
    src.add_argument("--hist")
    g.add_argument("--title", default="HIL bench latency")
    g.set_defaults(fn=cmd_plot)
    args = p.parse_args()
    args.fn(args)


if __name__ == "__main__":
    main()
