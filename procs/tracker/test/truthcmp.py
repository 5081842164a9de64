"""Tracker output against the simulator's SIM_TRUTH (lcm-dump JSON events):
truth interpolated to any time, errors of DETECTIONS and OBJECTS."""
import bisect
import math


def rms(v):
    return math.sqrt(sum(x * x for x in v) / len(v)) if v else float("nan")


class Truth:
    def __init__(self, events):
        self.msgs = [e["msg"] for e in events if e["channel"] == "SIM_TRUTH"]
        self.times = [m["utime"] for m in self.msgs]

    def at(self, utime):
        """{(team, id): (x, y, phi, vx, vy)} linearly interpolated at utime."""
        k = min(max(bisect.bisect_left(self.times, utime), 1), len(self.times) - 1)
        t0, t1 = self.times[k - 1], self.times[k]
        w = min(max((utime - t0) / (t1 - t0), 0.0), 1.0) if t1 > t0 else 0.0
        a = {(r["team"], r["id"]): r for r in self.msgs[k - 1]["robots"]}
        b = {(r["team"], r["id"]): r for r in self.msgs[k]["robots"]}
        out = {}
        for key, ra in a.items():
            rb = b.get(key, ra)
            lerp = lambda f: ra[f] + w * (rb[f] - ra[f])
            phi = ra["phi"] + w * math.remainder(rb["phi"] - ra["phi"], 2 * math.pi)
            out[key] = (lerp("x"), lerp("y"), phi, lerp("vx"), lerp("vy"))
        return out


def detection_errors(truth, dets, misread_dist=0.09):
    """Position and angle errors of the raw detections; detections farther
    than misread_dist from their claimed robot (ID misreads) are counted."""
    pos, phi, misread = [], [], 0
    for d in dets:
        tr = truth.at(d["frame_utime"])
        for r in d["robots"]:
            t = tr.get((r["team"], r["id"]))
            err = math.hypot(r["x"] - t[0], r["y"] - t[1]) if t else 1e9
            if err > misread_dist:
                misread += 1
                continue
            pos.append(err)
            phi.append(math.remainder(r["phi"] - t[2], 2 * math.pi))
    return pos, phi, misread


def object_errors(truth, objs):
    """Position, angle, velocity errors of OBJECTS at their predict_utime;
    raises if the tracked ids differ from the simulated ones."""
    pos, phi, vel = [], [], []
    for o in objs:
        tr = truth.at(o["predict_utime"])
        ids = sorted((r["team"], r["id"]) for r in o["robots"])
        assert ids == sorted(tr), "frame %d: tracked ids %s" % (o["seq"], ids)
        for r in o["robots"]:
            t = tr[(r["team"], r["id"])]
            pos.append(math.hypot(r["x"] - t[0], r["y"] - t[1]))
            phi.append(math.remainder(r["phi"] - t[2], 2 * math.pi))
            vel.append(math.hypot(r["vx"] - t[3], r["vy"] - t[4]))
    return pos, phi, vel
