#!/usr/bin/python3
"""A third-party actuator written from actuator_bridge/README.md alone, with python-can.

An ideal servo per surface: its position is the last valid command (no lag), rate 0. It checks the
E2E protection of each command (CRC-8 SAE J1850 over data ID low byte, 0x00, bytes 1..7; data ID
nibble; counter), answers each valid command with a feedback echoing its step, and sends a
heartbeat every 50 ms. SIGTERM ends it and writes its counts to --stats as JSON.
"""
import argparse
import json
import signal
import struct
import time

import can

SURFACES = ["aileron", "elevator", "rudder"]


def crc8_j1850(data):
    crc = 0xFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def protect(data_id, counter, payload6):
    byte1 = (((data_id >> 8) & 0x0F) << 4) | counter
    body = bytes([byte1]) + payload6
    return bytes([crc8_j1850(bytes([data_id & 0xFF, 0x00]) + body)]) + body


class Node:
    def __init__(self, i):
        self.command_id, self.command_data_id = 0x110 + i, 0x310 + i
        self.feedback_id, self.feedback_data_id = 0x210 + i, 0x410 + i
        self.heartbeat_id, self.heartbeat_data_id = 0x710 + i, 0x510 + i
        self.feedback_counter = 0
        self.heartbeat_counter = 0
        self.last_rx_counter = None
        self.position_raw = 0
        self.step = 0
        self.started = False
        self.ok = 0
        self.rejected = 0

    def check(self, data):
        if len(data) != 8 or (data[1] >> 4) != ((self.command_data_id >> 8) & 0x0F):
            return False
        if data[0] != crc8_j1850(bytes([self.command_data_id & 0xFF, 0x00]) + bytes(data[1:])):
            return False
        counter = data[1] & 0x0F
        if counter > 14:
            return False
        if self.last_rx_counter is not None:
            delta = (counter - self.last_rx_counter) % 15
            if delta == 0:
                return False
        self.last_rx_counter = counter
        return True


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--channel", default="vcan0")
    parser.add_argument("--stats", required=True)
    parser.add_argument("--ready-file")
    args = parser.parse_args()

    bus = can.Bus(interface="socketcan", channel=args.channel,
                  can_filters=[{"can_id": 0x110 + i, "can_mask": 0x7FF} for i in range(3)])
    nodes = {0x110 + i: Node(i) for i in range(3)}
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    if args.ready_file:
        open(args.ready_file, "w").write("ready\n")
    next_heartbeat = time.monotonic()
    while not stop:
        now = time.monotonic()
        if now >= next_heartbeat:
            for n in nodes.values():
                payload = bytes([1 if n.started else 0, 0, 0, 200]) + struct.pack("<h", 0)
                bus.send(can.Message(arbitration_id=n.heartbeat_id, is_extended_id=False,
                                     data=protect(n.heartbeat_data_id, n.heartbeat_counter, payload)))
                n.heartbeat_counter = (n.heartbeat_counter + 1) % 15
            next_heartbeat += 0.05
        msg = bus.recv(timeout=max(0.0, min(0.05, next_heartbeat - time.monotonic())))
        if msg is None or msg.arbitration_id not in nodes or msg.is_error_frame:
            continue
        n = nodes[msg.arbitration_id]
        data = bytes(msg.data)
        if not n.check(data):
            n.rejected += 1
            continue
        deflection_raw, step, _mode = struct.unpack("<hHB", data[2:7])
        n.position_raw, n.step, n.started = deflection_raw, step, True
        n.ok += 1
        payload = struct.pack("<hHh", n.position_raw, n.step, 0)
        bus.send(can.Message(arbitration_id=n.feedback_id, is_extended_id=False,
                             data=protect(n.feedback_data_id, n.feedback_counter, payload)))
        n.feedback_counter = (n.feedback_counter + 1) % 15
    with open(args.stats, "w") as f:
        json.dump({SURFACES[n.command_id - 0x110]: {"ok": n.ok, "rejected": n.rejected}
                   for n in nodes.values()}, f)
    bus.shutdown()


if __name__ == "__main__":
    main()
