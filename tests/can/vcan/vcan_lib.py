"""Shared helpers of the vcan scenarios: processes, configs, checks, the protocol's CRC.

Each scenario runs on a real vcan0 (vcan_run.sh chose host or user-mode Linux) and ends with the
line 'N passed, M failed'. Processes are bounded by timeouts and always ended.
"""
import argparse
import ctypes
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time


def crc8_j1850(data):
    crc = 0xFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def e2e_frame(data_id, counter, payload6):
    """An 8-byte P11 nibble-mode frame, as actuator_bridge/README.md defines it."""
    body = bytes([(((data_id >> 8) & 0x0F) << 4) | counter]) + payload6
    return bytes([crc8_j1850(bytes([data_id & 0xFF, 0x00]) + body)]) + body


def read_candump_log(path):
    """candump -L lines '(ts) vcan0 210#0102...' -> [(ts, id, bytes)]."""
    frames = []
    for line in open(path):
        m = re.match(r"\((\d+\.\d+)\) (\S+) ([0-9A-Fa-f]+)#([0-9A-Fa-f]*)", line.strip())
        if m:
            frames.append((float(m.group(1)), int(m.group(3), 16), bytes.fromhex(m.group(4))))
    return frames


def _die_with_parent():
    """In the child before exec: SIGKILL when the scenario dies, even by SIGKILL (a CTest timeout
    or an aborted sanitizer build once left a user-mode Linux guest running for 40 minutes)."""
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


class Scenario:
    def __init__(self, title):
        p = argparse.ArgumentParser()
        p.add_argument("--emulator", required=True)
        p.add_argument("--probe", required=True)
        p.add_argument("--source-dir", required=True)
        self.args = p.parse_args()
        self.src = self.args.source_dir
        self.config = os.path.join(self.src, "config/can/emulated_servos.yaml")
        self.where = os.environ.get("HGV_VCAN", "unknown")
        self.tmp = tempfile.mkdtemp(prefix="hgv-can-")
        self.passed = 0
        self.failed = 0
        self.procs = []
        self.t0 = time.monotonic()
        print(f"== {title} (vcan: {self.where})", flush=True)

    def section(self, name):
        print(f"-- {name} [{time.monotonic() - self.t0:.1f} s]", flush=True)

    def check(self, ok, what):
        if ok:
            self.passed += 1
            print(f"  ok    {what}", flush=True)
        else:
            self.failed += 1
            print(f"  FAIL  {what}", flush=True)
        return ok

    def finish(self):
        for p in self.procs:
            if p.poll() is None:
                p.kill()
                p.wait()
        if not os.environ.get("HGV_VCAN_KEEP"):
            shutil.rmtree(self.tmp, ignore_errors=True)
        print(f"scenario took {time.monotonic() - self.t0:.1f} s")
        print(f"{self.passed} passed, {self.failed} failed")
        sys.exit(0 if self.failed == 0 else 1)

    def path(self, name):
        return os.path.join(self.tmp, name)

    def config_with(self, name, replacements):
        """The shipped config with each (old, new) text replaced (each must be present)."""
        text = open(self.config).read()
        for old, new in replacements:
            if old not in text:
                raise RuntimeError(f"config text '{old}' not found")
            text = text.replace(old, new, 1)
        path = self.path(name)
        open(path, "w").write(text)
        return path

    def relaxed_config(self, name, replacements=()):
        """Long timeouts, for scenarios about something else: a loaded host can stall the guest
        for longer than the real 0.25 s timeouts."""
        return self.config_with(name, [
            ("heartbeat_timeout_s: 0.25", "heartbeat_timeout_s: 5.0"),
            ("feedback_timeout_s: 0.25", "feedback_timeout_s: 5.0"),
            ("command_timeout_s: 0.25", "command_timeout_s: 40.0"),
            ("command_timeout_s: 0.5 ", "command_timeout_s: 50.0 "), *replacements])

    def sh(self, cmd, check=True):
        r = subprocess.run(cmd, shell=True, capture_output=True, text=True, timeout=60)
        if check and r.returncode != 0:
            raise RuntimeError(f"'{cmd}' failed: {r.stderr.strip()}")
        return r

    def spawn(self, argv, ready_file=None, log=None):
        out = open(log or self.path(f"proc{len(self.procs)}.log"), "w")
        p = subprocess.Popen(argv, stdout=out, stderr=subprocess.STDOUT,
                             preexec_fn=_die_with_parent)
        self.procs.append(p)
        if ready_file:
            deadline = time.monotonic() + 20
            while not os.path.exists(ready_file):
                if p.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError(f"{argv[0]} did not get ready: " + open(out.name).read())
                time.sleep(0.02)
        return p

    def emulator(self, *extra, config=None, name="emu"):
        ready = self.path(f"{name}.ready")
        stats = self.path(f"{name}.json")
        p = self.spawn([self.args.emulator, "-c", config or self.config, "--ready-file", ready,
                        "--stats-json", stats, *extra], ready_file=ready,
                       log=self.path(f"{name}.log"))
        p.stats_file = stats
        return p

    def stop(self, p):
        """SIGTERM, wait, and return the emulator's stats (or {})."""
        if p.poll() is None:
            p.send_signal(signal.SIGCONT)
            p.terminate()
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        f = getattr(p, "stats_file", None)
        return json.load(open(f)) if f and os.path.exists(f) else {}

    def probe_argv(self, *extra, config=None, out=None):
        return [self.args.probe, "-c", config or self.config, "--json", out, *extra]

    def probe(self, *extra, config=None, timeout=90):
        out = self.path(f"probe{len(self.procs)}.json")
        t = time.monotonic()
        r = subprocess.run(self.probe_argv(*extra, config=config, out=out), capture_output=True,
                           text=True, timeout=timeout)
        took = time.monotonic() - t
        if r.returncode != 0 or not os.path.exists(out):
            print(r.stderr)
            raise RuntimeError(f"probe exit {r.returncode}")
        report = json.load(open(out))
        report["_took_s"] = took
        return report


def rejected(report, surface, reason):
    return report["counters"]["surfaces"][surface]["rejected"][reason]


def surface_sum(report, key):
    return sum(report["counters"]["surfaces"][s][key] for s in ("aileron", "elevator", "rudder"))
