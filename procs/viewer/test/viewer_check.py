"""Checks of the viewer's integration tests: reads XWD screenshots (the X
server's own dump format, parsed here so no image library is needed), finds
the team-coloured robot discs, and computes where the viewer must draw a
field point: the field with its boundary fitted into the window, +x right,
+y up (procs/viewer/transform.hpp), from the field config alone."""
import json
import re
import struct
import sys

TEAM_FILL = {0: (240, 200, 0), 1: (40, 90, 230)}  # procs/viewer/style.cpp
ROBOT_RADIUS = 0.09


def field_size(cfg_path):
    text = open(cfg_path).read()
    get = lambda k: float(re.search(r"\b%s\s*=\s*([0-9.]+)" % k, text).group(1))
    return get("length") + 2 * get("boundary"), get("width") + 2 * get("boundary")


class View:
    """The viewer's fitted field view of a window (x0, y0, w, h)."""

    def __init__(self, cfg_path, x0, y0, w, h):
        fw, fh = field_size(cfg_path)
        self.scale = min(w / fw, h / fh)
        self.x0, self.y0, self.w, self.h = x0, y0, w, h

    def to_screen(self, x, y):
        return (self.x0 + self.w / 2 + self.scale * x, self.y0 + self.h / 2 - self.scale * y)

    def to_field(self, u, v):
        return ((u - self.x0 - self.w / 2) / self.scale, (self.h / 2 - (v - self.y0)) / self.scale)


class Xwd:
    def __init__(self, path):
        data = open(path, "rb").read()
        h = struct.unpack(">25I", data[:100])
        header_size, fmt, depth, self.w, self.h = h[0], h[2], h[3], h[4], h[5]
        byte_order, bpp, self.stride, ncolors = h[7], h[11], h[12], h[19]
        self.masks = h[14:17]
        assert fmt == 2 and bpp in (24, 32), "ZPixmap of true colour expected"
        self.bytes = bpp // 8  # Xvfb's 24-bit screens pack 3 bytes a pixel (rows padded)
        self.order = "<" if byte_order == 0 else ">"
        self.pix = data[header_size + 12 * ncolors:]

    def rgb(self, u, v):
        raw = self.pix[v * self.stride + self.bytes * u:][:self.bytes]
        p = int.from_bytes(raw, "little" if self.order == "<" else "big")
        out = []
        for m in self.masks:
            shift = (m & -m).bit_length() - 1
            out.append((p & m) >> shift)
        return tuple(out)

    def blob(self, colour, cu, cv, radius, tol=3):
        """Centre and pixel count of the disc of colour within radius of (cu, cv).
        The centre is that of the smallest circle holding the disc's pixels: a
        robot's disc has a flat front and a heading line, which move a centroid
        but not the circle of its remaining arc (more than half a circle)."""
        pts = []
        for v in range(max(0, int(cv - radius)), min(self.h, int(cv + radius) + 1)):
            for u in range(max(0, int(cu - radius)), min(self.w, int(cu + radius) + 1)):
                if (u - cu) ** 2 + (v - cv) ** 2 > radius * radius:
                    continue
                if all(abs(a - b) <= tol for a, b in zip(self.rgb(u, v), colour)):
                    pts.append((u, v))
        if not pts:
            return None, None, 0
        inside = set(pts)
        edge = [p for p in pts if any((p[0] + du, p[1] + dv) not in inside for du, dv in ((1, 0), (-1, 0), (0, 1), (0, -1)))]
        best = (sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts))
        for step, span in ((1.0, 5), (0.1, 10)):
            cands = [(best[0] + i * step, best[1] + j * step) for i in range(-span, span + 1) for j in range(-span, span + 1)]
            best = min(cands, key=lambda c: max((p[0] - c[0]) ** 2 + (p[1] - c[1]) ** 2 for p in edge))
        # pixel (u, v) covers [u, u + 1) x [v, v + 1): its centre is half a pixel further
        return best[0] + 0.5, best[1] + 0.5, len(pts)


def dump(path, channel=None):
    events = [json.loads(l) for l in open(path)]
    return [e for e in events if channel is None or re.fullmatch(channel, e["channel"])]


if __name__ == "__main__":
    sys.exit("a library for the viewer's integration tests")
