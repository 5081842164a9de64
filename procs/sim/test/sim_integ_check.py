#!/usr/bin/env python3
"""Helper of test_sim_process.sh.

  sim_integ_check.py packets DIR     write radio_packet_t files for xb-lcm-send:
                                     DIR/drive.bin (BODY_VELOCITY 0.5 m/s forward to
                                     YELLOW 0 with an ACK request + STATUS_REQUEST),
                                     DIR/bad.bin (5 bytes: not whole frames)
  sim_integ_check.py check DUMP EPOCH
                                     assert on lcm-dump's JSON lines of the log

The packet bytes are built here from docs/protocol.md (CRC-16/CCITT-FALSE,
sync 0xA5), independently of lib/xb_packet.c."""
import json
import math
import os
import struct
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(os.environ.get("XB_BUILD", os.path.join(TOP, "build")), "gen", "py"))


def crc16(data):
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


def frame(dst, cmd, param, data):
    body = bytes([dst, 0xF0, cmd, param]) + data
    return b"\xA5" + body + struct.pack(">H", crc16(body))


def write_packets(d):
    from xb.radio_packet_t import radio_packet_t
    drive = frame(0x00, 0x80 | 0x04, 0, struct.pack("<hhh", 500, 0, 0)) + frame(0x00, 0x0A, 0, bytes(6))
    for name, data in (("drive", drive), ("bad", b"\xA5\x00\x01\x02\x03")):
        m = radio_packet_t()
        m.num_bytes = len(data)
        m.bytes = data
        with open(os.path.join(d, name + ".bin"), "wb") as f:
            f.write(m.encode())


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check(dump, epoch):
    events = {}
    for line in open(dump):
        e = json.loads(line)
        if "msg" not in e:
            if e["channel"] != "LCM_SELF_TEST":  # LCM's own start-up message
                fail("%s: lcm-dump could not decode the event" % e["channel"])
            continue
        events.setdefault(e["channel"], []).append(e["msg"])
    truth, dets = events.get("SIM_TRUTH", []), events.get("DETECTIONS", [])
    print("events:", {k: len(v) for k, v in sorted(events.items())})
    if len(truth) < 400:
        fail("only %d SIM_TRUTH messages in 5 s at 100 Hz" % len(truth))
    seqs = [m["seq"] for m in truth]
    if seqs != list(range(seqs[0], seqs[0] + len(seqs))):
        fail("SIM_TRUTH seq has gaps")
    times = [m["utime"] - epoch for m in truth]
    gaps = [b - a for a, b in zip(times, times[1:])]
    if min(gaps) < 9000 or max(gaps) > 11000 or times[0] < 0 or times[-1] > 5000000:
        fail("SIM_TRUTH times are not 10 ms apart in simulated time from the epoch: %s .. %s" % (min(gaps), max(gaps)))
    if any(m["num_robots"] != 12 for m in truth):
        fail("SIM_TRUTH does not hold the 12 robots of the default scenario")
    if len(dets) < 200:
        fail("only %d DETECTIONS in 5 s at 50 Hz" % len(dets))
    frames = [m["frame_utime"] - epoch for m in dets]
    if any(b - a != 20000 for a, b in zip(frames, frames[1:])):
        fail("DETECTIONS frames are not 20 ms apart")
    if any(m["utime"] - m["frame_utime"] != 30000 for m in dets):
        fail("DETECTIONS latency is not the scenario's 30 ms")
    by_time = {m["utime"] - epoch: m for m in truth}
    worst, compared, misread = 0.0, 0, 0
    for d in dets:
        t = min(by_time, key=lambda u: abs(u - (d["frame_utime"] - epoch)))
        if abs(t - (d["frame_utime"] - epoch)) > 5000:
            continue
        exact = {(r["team"], r["id"]): r for r in by_time[t]["robots"]}
        for r in d["robots"]:
            e = exact.get((r["team"], r["id"]))
            err = math.hypot(r["x"] - e["x"], r["y"] - e["y"]) if e else float("inf")
            if err > 0.03:
                # an ID bit read wrong: the position is still some robot's of that team
                near = min(math.hypot(r["x"] - o["x"], r["y"] - o["y"])
                           for o in by_time[t]["robots"] if o["team"] == r["team"])
                if near > 0.03:
                    fail("detection at (%.3f, %.3f) matches no robot" % (r["x"], r["y"]))
                misread += 1
                continue
            worst = max(worst, err)
            compared += 1
    print("detections vs truth: %d robots compared, worst %.4f m, %d misread IDs" % (compared, worst, misread))
    if compared < 1000 or worst > 0.015 or misread > 0.02 * compared:
        fail("detections too far from the truth (noise sigma 2 mm, motion within 5 ms) or too many misreads")
    y0 = [next(r for r in m["robots"] if r["team"] == 0 and r["id"] == 0) for m in truth]
    moved = y0[-1]["x"] - y0[0]["x"]
    print("YELLOW 0 driven by PACKETS: moved %.3f m along x" % moved)
    if moved < 0.3:
        fail("the robot commanded over PACKETS did not drive")
    replies = events.get("PACKETS_REPLY", [])
    if not replies:
        fail("no PACKETS_REPLY")
    for m in replies:
        raw = bytes.fromhex(m["bytes"])
        if m["num_bytes"] % 13 or raw[0] != 0xA5 or raw[1] != 0xF0 or raw[2] != 0x00:
            fail("reply is not framed packets from robot 0x00 to the master: %s" % m["bytes"])
    print("PACKETS_REPLY: %d messages" % len(replies))
    status = [m for m in events.get("PROC_STATUS", []) if m["name"] == "sim"]
    if not status or status[-1]["bad_input"] < 1:
        fail("PROC_STATUS of sim missing or the malformed PACKETS message was not counted")
    print("PROC_STATUS: bad_input %d, messages_out %d" % (status[-1]["bad_input"], status[-1]["messages_out"]))


if __name__ == "__main__":
    if sys.argv[1] == "packets":
        write_packets(sys.argv[2])
    else:
        check(sys.argv[2], int(sys.argv[3]))
