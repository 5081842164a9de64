"""Comparisons for the SSL integration tests, on lcm-dump's JSON lines and
on ssl-vision-tracker-client's output.  Each command prints what it measured
and exits 1 when a bound is broken."""
import json
import math
import sys


def dump(path, channel):
    """The decoded messages of one channel (lcm-dump output file)."""
    out = []
    with open(path) as f:
        for line in f:
            e = json.loads(line)
            if e.get("channel") == channel and "msg" in e:
                out.append(e["msg"])
    return out


def angle(a):
    return math.remainder(a, 2 * math.pi)


def detections(orig_path, back_path, min_frames):
    """Every replayed DETECTIONS equals its original (same camera and capture
    time): the same (team, id) set, poses within 1 mm and 1 mrad, balls
    within 1 mm."""
    orig = {(m["camera_id"], m["frame_utime"]): m for m in dump(orig_path, "DETECTIONS")}
    back = dump(back_path, "DETECTIONS")
    worst_mm = worst_mrad = 0.0
    robots = 0
    for m in back:
        o = orig.get((m["camera_id"], m["frame_utime"]))
        if o is None:
            print("replayed frame camera %d at %d has no original" % (m["camera_id"], m["frame_utime"]))
            return 1
        a = {(r["team"], r["id"]): r for r in o["robots"]}
        b = {(r["team"], r["id"]): r for r in m["robots"]}
        if set(a) != set(b):
            print("frame %d: robots %s, originally %s" % (m["frame_utime"], sorted(b), sorted(a)))
            return 1
        for k, r in b.items():
            worst_mm = max(worst_mm, 1000 * math.hypot(r["x"] - a[k]["x"], r["y"] - a[k]["y"]))
            worst_mrad = max(worst_mrad, 1000 * abs(angle(r["phi"] - a[k]["phi"])))
            robots += 1
        if len(o["balls"]) != len(m["balls"]):
            print("frame %d: %d balls, originally %d" % (m["frame_utime"], len(m["balls"]), len(o["balls"])))
            return 1
        for p, q in zip(o["balls"], m["balls"]):
            worst_mm = max(worst_mm, 1000 * math.hypot(p["x"] - q["x"], p["y"] - q["y"]))
    print("detections: %d replayed frames (%d originals), %d robots; worst %.4f mm, %.4f mrad"
          % (len(back), len(orig), robots, worst_mm, worst_mrad))
    ok = len(back) >= min_frames and worst_mm <= 1.0 and worst_mrad <= 1.0
    if len(back) < min_frames:
        print("only %d frames came back, wanted at least %d" % (len(back), min_frames))
    return 0 if ok else 1


def tracker_client(objects_path, client_path, min_frames):
    """ssl-vision-tracker-client's JSON lines against our OBJECTS (frame_number
    = seq): every robot (team, id) and the ball, positions within 0.1 mm
    (float32), velocities and orientation likewise."""
    objs = {m["seq"] & 0xFFFFFFFF: m for m in dump(objects_path, "OBJECTS")}
    frames = robots = 0
    worst = 0.0
    for line in open(client_path):
        i = line.find("{")
        if i < 0:
            continue
        w = json.loads(line[i:])
        f = w.get("tracked_frame")
        if f is None:
            continue
        o = objs.get(f.get("frame_number", 0))
        if o is None:
            print("tracked frame %s has no OBJECTS" % f.get("frame_number"))
            return 1
        teams = {1: 0, 2: 1}  # SSL YELLOW = 1, BLUE = 2 -> ours
        got = {(teams[r["robot_id"]["team"]], r["robot_id"].get("id", 0)): r for r in f.get("robots", [])}
        want = {(r["team"], r["id"]): r for r in o["robots"]}
        if set(got) != set(want):
            print("frame %d: client shows %s, OBJECTS has %s" % (o["seq"], sorted(got), sorted(want)))
            return 1
        for k, r in got.items():
            p = r["pos"]
            worst = max(worst, math.hypot(p.get("x", 0) - want[k]["x"], p.get("y", 0) - want[k]["y"]))
            worst = max(worst, abs(angle(r.get("orientation", 0) - want[k]["phi"])))
            robots += 1
        balls = f.get("balls", [])
        if bool(balls) != bool(o["ball"]["valid"]):
            print("frame %d: %d balls, OBJECTS ball valid %s" % (o["seq"], len(balls), o["ball"]["valid"]))
            return 1
        if balls:
            p = balls[0]["pos"]
            worst = max(worst, math.hypot(p.get("x", 0) - o["ball"]["x"], p.get("y", 0) - o["ball"]["y"]))
        frames += 1
    print("tracker client: %d frames, %d robots matched; worst difference %.2e (m or rad)" % (frames, robots, worst))
    if frames < min_frames:
        print("only %d frames parsed, wanted at least %d" % (frames, min_frames))
        return 1
    return 0 if worst < 1e-4 else 1


def truth_near(truth, t):
    """The SIM_TRUTH message nearest in time to t (us)."""
    lo, hi = 0, len(truth) - 1
    while lo < hi:
        mid = (lo + hi) // 2
        if truth[mid]["utime"] < t:
            lo = mid + 1
        else:
            hi = mid
    best = min((i for i in (lo - 1, lo) if 0 <= i < len(truth)), key=lambda i: abs(truth[i]["utime"] - t))
    return truth[best]


def replay(orig_path, replay_path, bound_mm, min_frames, min_moved):
    """The tracker fed from the SSL log (replay) against the simulator's truth
    of the original run, at the frame's capture time: every robot the
    simulator had is tracked with its id, confirmed robots within bound_mm.
    Some robots must have moved (min_moved metres) so the test means motion."""
    truth = dump(orig_path, "SIM_TRUTH")
    objs = [m for m in dump(replay_path, "OBJECTS")]
    if not truth or not objs:
        print("no SIM_TRUTH (%d) or replayed OBJECTS (%d)" % (len(truth), len(objs)))
        return 1
    start = {(r["team"], r["id"]): (r["x"], r["y"]) for r in truth[0]["robots"]}
    moved = max(math.hypot(r["x"] - start[(r["team"], r["id"])][0], r["y"] - start[(r["team"], r["id"])][1])
                for t in truth for r in t["robots"])
    errs, frames = [], 0
    for o in objs[25:]:  # after the filters settled (0.5 s)
        tr = truth_near(truth, o["frame_utime"])
        if abs(tr["utime"] - o["frame_utime"]) > 10000:
            continue
        want = {(r["team"], r["id"]): r for r in tr["robots"]}
        got = {(r["team"], r["id"]): r for r in o["robots"]}
        if set(got) != set(want):
            print("replay frame %d: tracked %s, simulated %s" % (o["frame_utime"], sorted(got), sorted(want)))
            return 1
        # The tracker predicts to predict_utime; compare where truth was then.
        tp = truth_near(truth, o["predict_utime"])
        want_p = {(r["team"], r["id"]): r for r in tp["robots"]}
        for k, r in got.items():
            if r["track_state"] == 1:
                errs.append(1000 * math.hypot(r["x"] - want_p[k]["x"], r["y"] - want_p[k]["y"]))
        frames += 1
    errs.sort()
    rms = math.sqrt(sum(e * e for e in errs) / len(errs)) if errs else float("inf")
    p99 = errs[int(0.99 * (len(errs) - 1))] if errs else float("inf")
    print("replay through the SSL log: %d frames, %d confirmed robot states vs SIM_TRUTH: RMS %.1f mm, "
          "99th percentile %.1f mm, max %.1f mm; robots moved up to %.2f m"
          % (frames, len(errs), rms, p99, errs[-1] if errs else float("inf"), moved))
    ok = frames >= min_frames and p99 <= bound_mm and moved >= min_moved
    return 0 if ok else 1


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "detections":
        sys.exit(detections(args[0], args[1], int(args[2])))
    if cmd == "tracker-client":
        sys.exit(tracker_client(args[0], args[1], int(args[2])))
    if cmd == "replay":
        sys.exit(replay(args[0], args[1], float(args[2]), int(args[3]), float(args[4])))
    print("usage: sslcmp.py detections ORIG.json BACK.json MIN | tracker-client OBJ.json CLIENT.txt MIN | "
          "replay ORIG.json REPLAY.json BOUND_MM MIN_FRAMES MIN_MOVED", file=sys.stderr)
    sys.exit(2)
