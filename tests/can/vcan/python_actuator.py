#!/usr/bin/python3
"""A lockstep servo actuator written with python-can from actuator_bridge/README.md ("CAN
protocol" and "Servo side") alone, as a vendor would: the 40/(s+40) servo with its rate and
position limits, step window, silence and run-start re-synchronisation, its own command timeout,
heartbeat flags, gain/bias fault commands. --break makes it wrong on purpose for the conformance
checker's tests: crc (polynomial 0x2F instead of 0x1D), heartbeat (none sent), sign (position
fed back negated). SIGTERM ends it and writes its counts to --stats."""
import argparse
import json
import math
import signal
import struct
import time

import can

SURFACES = ["aileron", "elevator", "rudder"]
PERIOD, WINDOW, TIMEOUT = 0.001, 100, 0.5           # command period, step window, own timeout
W, LIMIT, RATE = 40.0, math.radians(30), math.radians(200)


def crc8(data, poly=0x1D):
    crc = 0xFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = ((crc << 1) ^ poly) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


class Rx:
    """The README's receiver: DLC, data ID nibble, CRC, counter (mod 15), silence resync."""
    def __init__(self, data_id):
        self.data_id, self.last, self.t_ok = data_id, None, 0.0

    def check(self, data, now, run_start=False):
        if len(data) != 8 or (data[1] >> 4) != ((self.data_id >> 8) & 0x0F):
            return False
        if data[0] != crc8(bytes([self.data_id & 0xFF, 0]) + bytes(data[1:])):
            return False
        c = data[1] & 0x0F
        if c > 14:
            return False
        if self.last is None or now - self.t_ok > TIMEOUT or run_start:
            self.last, self.t_ok = c, now       # taken as it is
            return True
        delta = (c - self.last) % 15
        if delta == 0:
            return False                        # repeated
        self.last = c
        if delta > 2:
            return False                        # skipped: rejected, the new reference
        self.t_ok = now
        return True


class Servo:
    def __init__(self, i, args):
        self.i, self.args = i, args
        self.cmd_rx, self.fault_rx = Rx(0x310 + i), Rx(0x320 + i)
        self.tx_counter = {0x210 + i: 0, 0x710 + i: 0}
        self.pos = self.rate = self.u = 0.0
        self.gain, self.bias = 1.0, 0.0
        self.step, self.synced, self.run_start = None, False, False
        self.state, self.flags, self.t_cmd = 0, 0, None
        self.ok = self.rejected = 0

    def send(self, bus, can_id, data_id, payload):
        body = bytes([(((data_id >> 8) & 0x0F) << 4) | self.tx_counter[can_id]]) + payload
        poly = 0x2F if self.args.broken == "crc" else 0x1D
        frame = bytes([crc8(bytes([data_id & 0xFF, 0]) + body, poly)]) + body
        bus.send(can.Message(arbitration_id=can_id, is_extended_id=False, data=frame))
        self.tx_counter[can_id] = (self.tx_counter[can_id] + 1) % 15

    def period(self, u):
        ref = self.gain * u + self.bias
        delta = ref + (self.pos - ref) * math.exp(-W * PERIOD) - self.pos
        if abs(delta) > RATE * PERIOD:
            delta, self.flags = math.copysign(RATE * PERIOD, delta), self.flags | 2
        nxt = self.pos + delta
        if abs(nxt) > LIMIT:
            nxt, self.flags = math.copysign(LIMIT, nxt), self.flags | 1
        self.rate, self.pos = (nxt - self.pos) / PERIOD, nxt

    def command(self, bus, data, now):
        mode = data[6]
        if not self.cmd_rx.check(data, now, run_start=(mode == 3)):
            self.rejected, self.flags = self.rejected + 1, self.flags | 8
            return
        raw, step16 = struct.unpack("<hH", data[2:6])
        if mode > 3 or abs(raw) > 3000:
            self.rejected, self.flags = self.rejected + 1, self.flags | 8
            return
        u = math.radians(raw * 0.01)
        if self.t_cmd is None or now - self.t_cmd > TIMEOUT or (mode == 3) != self.run_start:
            self.synced = False
        if not self.synced:
            self.step, self.synced = step16, True
            self.u = u
            self.period(u)
        else:
            d = ((step16 - (self.step & 0xFFFF) + 0x8000) & 0xFFFF) - 0x8000
            if d < 0 or d > WINDOW:
                self.rejected += 1
                return
            for _ in range(d - 1):
                self.period(self.u)
            if d > 0:
                self.period(u)
            self.u, self.step = u, self.step + d
        self.run_start, self.t_cmd, self.state, self.ok = mode == 3, now, 1, self.ok + 1
        pos = -self.pos if self.args.broken == "sign" else self.pos
        payload = struct.pack("<hHh", round(math.degrees(pos) / 0.01), self.step & 0xFFFF,
                              round(math.degrees(self.rate) / 0.1))
        self.send(bus, 0x210 + self.i, 0x410 + self.i, payload)

    def fault(self, data, now):
        if not self.fault_rx.check(data, now, run_start=True):
            return
        if data[2] == 0:
            self.gain, self.bias = 1.0, 0.0
        elif data[2] == 1 and data[4] > 0:
            self.gain, self.bias = data[4] * 0.005, math.radians(struct.unpack("<h", data[5:7])[0] * 0.01)

    def heartbeat(self, bus, now):
        if self.t_cmd is not None and now - self.t_cmd > TIMEOUT:
            self.state, self.flags = 2, self.flags | 4
        elif self.t_cmd is not None:
            self.flags &= ~4
        if self.args.broken != "heartbeat":
            fault = 0 if (self.gain, self.bias) == (1.0, 0.0) else 1
            payload = struct.pack("<BBBBh", self.state, fault, self.flags, round(self.gain / 0.005),
                                  round(math.degrees(self.bias) / 0.01))
            self.send(bus, 0x710 + self.i, 0x510 + self.i, payload)
        self.flags &= 4


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--channel", default="vcan0")
    p.add_argument("--broken", choices=["none", "crc", "heartbeat", "sign"], default="none")
    p.add_argument("--stats", required=True)
    p.add_argument("--ready-file")
    args = p.parse_args()
    filters = [{"can_id": base + i, "can_mask": 0x7FF} for base in (0x110, 0x120) for i in range(3)]
    bus = can.Bus(interface="socketcan", channel=args.channel, can_filters=filters)
    servos = [Servo(i, args) for i in range(3)]
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    if args.ready_file:
        open(args.ready_file, "w").write("ready\n")
    next_hb = time.monotonic()
    while not stop:
        now = time.monotonic()
        if now >= next_hb:
            for s in servos:
                s.heartbeat(bus, now)
            next_hb += 0.05
        msg = bus.recv(timeout=max(0.0, min(0.05, next_hb - time.monotonic())))
        if msg is None or msg.is_error_frame:
            continue
        if 0x110 <= msg.arbitration_id <= 0x112:
            servos[msg.arbitration_id - 0x110].command(bus, bytes(msg.data), time.monotonic())
        elif 0x120 <= msg.arbitration_id <= 0x122:
            servos[msg.arbitration_id - 0x120].fault(bytes(msg.data), time.monotonic())
    json.dump({SURFACES[s.i]: {"ok": s.ok, "rejected": s.rejected} for s in servos},
              open(args.stats, "w"))
    bus.shutdown()


if __name__ == "__main__":
    main()
