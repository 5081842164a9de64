#!/usr/bin/env python3
"""One message of every channel type with a distinct value in every field.

  lcm_types_sample.py write DIR     encode the samples with the generated Python
                                    bindings into DIR/<CHANNEL>.bin, expected
                                    values into DIR/expected.json
  lcm_types_sample.py check DIR DUMP
                                    compare every field of lcm-dump's JSON lines
                                    in DUMP with DIR/expected.json

The field lists come from lcmtypes/*.lcm itself, so a field added there is
covered without touching this file."""
import glob
import importlib
import json
import os
import re
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CHANNEL_TYPES = {
    "FRAME": "frame_t", "SEGMENTS": "segments_t", "DETECTIONS": "detections_t", "OBJECTS": "objects_t",
    "PATHS": "paths_t", "ACTIONS_YELLOW": "action_cmd_t", "COMMANDS_BLUE": "robot_cmd_t",
    "PACKETS": "radio_packet_t", "STATUS": "robot_status_t", "USER_YELLOW": "user_cmd_t",
    "FORMATION_BLUE": "formation_t", "SIM_TRUTH": "sim_truth_t", "PROC_STATUS": "proc_status_t",
    "CLOCK": "clock_t", "LOCKSTEP": "lockstep_t", "REFEREE": "referee_t", "ACTION_STATE_YELLOW": "action_state_t",
    "REGIE_STATE_BLUE": "regie_state_t", "SIM_CONTROL": "sim_control_t",
}
INT_RANGE = {"int8_t": 127, "int16_t": 32767, "int32_t": 2**31 - 1, "int64_t": 2**63 - 1, "byte": 255}
FIELD_RE = re.compile(r"^\s*([\w.]+)\s+(\w+)\s*((?:\[\s*\w+\s*\])*)\s*;")


def parse_lcm():
    """type name -> [(field type, field name, [dims])] from lcmtypes/*.lcm."""
    types = {}
    for path in glob.glob(os.path.join(TOP, "lcmtypes", "*.lcm")):
        text = re.sub(r"//.*", "", open(path).read())
        name = re.search(r"struct\s+(\w+)", text).group(1)
        body = text[text.index("{") + 1:text.rindex("}")]
        fields = []
        for line in body.split(";"):
            m = FIELD_RE.match(line + ";")
            if m and not line.strip().startswith("const"):
                dims = re.findall(r"\[\s*(\w+)\s*\]", m.group(3))
                fields.append((m.group(1), m.group(2), dims))
        types[name] = fields
    return types


class Filler:
    """Gives every scalar a different value, so a swapped field shows."""

    def __init__(self, types):
        self.types, self.n = types, 0

    def scalar(self, t):
        self.n += 1
        n = self.n
        if t in INT_RANGE:
            return n % INT_RANGE[t] if t != "int64_t" else 1_700_000_000_000_000 + n
        if t == "double":
            return n + 0.125
        if t == "float":
            return n + 0.5
        if t == "boolean":
            return n % 2 == 0
        if t == "string":
            return 'str"%d\\' % n
        raise KeyError(t)

    def struct(self, tname):
        mod = importlib.import_module("xb." + tname)
        obj = getattr(mod, tname)()
        expected = {}
        sizes = {}
        counts = {d[0] for _, _, d in self.types[tname] if d and not d[0].isdigit()}
        for ftype, fname, dims in self.types[tname]:
            if dims:
                count = int(dims[0]) if dims[0].isdigit() else sizes[dims[0]]
                vals = [self.value(ftype) for _ in range(count)]
                if ftype == "byte":
                    setattr(obj, fname, bytes(v for v, _ in vals))
                    expected[fname] = bytes(v for v, _ in vals).hex()
                elif ftype == "int8_t":  # Java sees byte[]: lcm-dump prints hex
                    setattr(obj, fname, [v for v, _ in vals])
                    expected[fname] = bytes(v & 0xFF for v, _ in vals).hex()
                else:
                    setattr(obj, fname, [v for v, _ in vals])
                    expected[fname] = [e for _, e in vals]
            else:
                v, e = self.value(ftype)
                if ftype in INT_RANGE and ftype != "byte":
                    # array length fields: small, so arrays stay short
                    v = e = 2 + self.n % 2 if fname in counts else v
                    sizes[fname] = v
                setattr(obj, fname, v)
                expected[fname] = e
        return obj, expected

    def value(self, ftype):
        t = ftype.split(".")[-1]
        if t in self.types:
            return self.struct(t)
        v = self.scalar(t)
        return v, v


def write(outdir):
    sys.path.insert(0, os.path.join(os.environ["XB_BUILD"], "gen", "py"))
    filler = Filler(parse_lcm())
    expected = {}
    for channel, tname in CHANNEL_TYPES.items():
        obj, exp = filler.struct(tname)
        with open(os.path.join(outdir, channel + ".bin"), "wb") as f:
            f.write(obj.encode())
        expected[channel] = {"type": "xb." + tname, "msg": exp}
    with open(os.path.join(outdir, "expected.json"), "w") as f:
        json.dump(expected, f)
    print("wrote %d messages, %d scalar values" % (len(expected), filler.n))


def compare(path, want, got, errors):
    if isinstance(want, dict):
        if not isinstance(got, dict) or set(want) != set(got):
            errors.append("%s: fields %s != %s" % (path, sorted(want), sorted(got) if isinstance(got, dict) else got))
            return 0
        return sum(compare(path + "." + k, want[k], got[k], errors) for k in want)
    if isinstance(want, list):
        if not isinstance(got, list) or len(want) != len(got):
            errors.append("%s: %r != %r" % (path, want, got))
            return 0
        return sum(compare("%s[%d]" % (path, i), w, g, errors) for i, (w, g) in enumerate(zip(want, got)))
    if type(want) is not type(got) and not (isinstance(want, float) and isinstance(got, (int, float))):
        errors.append("%s: %r (%s) != %r (%s)" % (path, want, type(want).__name__, got, type(got).__name__))
        return 0
    if want != got:
        errors.append("%s: %r != %r" % (path, want, got))
        return 0
    return 1


def check(outdir, dump):
    expected = json.load(open(os.path.join(outdir, "expected.json")))
    events = {}
    for line in open(dump):
        ev = json.loads(line)
        if ev["channel"] in expected:
            events[ev["channel"]] = ev
    errors, fields = [], 0
    for channel, exp in expected.items():
        ev = events.get(channel)
        if ev is None:
            errors.append("%s: not in the log" % channel)
        elif ev.get("type") != exp["type"]:
            errors.append("%s: type %r != %r" % (channel, ev.get("type"), exp["type"]))
        else:
            fields += compare(channel, exp["msg"], ev["msg"], errors)
    for e in errors:
        print("MISMATCH", e)
    print("RESULT %d channels, %d fields checked, %d mismatches" % (len(expected), fields, len(errors)))
    return 1 if errors else 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "write":
        write(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "check":
        sys.exit(check(sys.argv[2], sys.argv[3]))
    else:
        print(__doc__)
        sys.exit(2)
