# A whole refereed match of ours as an SSL log (issue #18): a 3v3 match of
# two 10 s halves in lockstep (scripts/match, regie + actions per team) is
# recorded; lcm-to-ssllog writes it in the league's log format (vision with
# geometry, tracker, referee), and our ssllog-to-lcm turns that file into an
# LCM log that a fresh tracker (--replay) and the viewer (--render) take:
#  - every referee message comes back with its stage, command and score;
#  - the replayed tracker has every robot of the match with its team and id,
#    confirmed poses within 30 mm (99th percentile) of the match's SIM_TRUTH,
#    robots that moved at least 1 m;
#  - the viewer renders the converted log to pictures, one per 0.5 s.
source "$(dirname "$0")/../../../test/integ/lib.sh"
source "$(dirname "$0")/ssl_test_lib.sh"
cd "$WORK"

SIZE=3 HALF=10 "$TOP/scripts/match" --speed max --log "$WORK/match.lcm" >match.out 2>&1 ||
    { tail -20 match.out; echo "FAIL: the match did not run"; exit 1; }
grep -E "^(score|final|yellow|blue)" match.out | head -3 || true
field=$(cat "$WORK/match.field")
"$BIN/lcm-to-ssllog" --field "$field" match.lcm match.log.gz >convert.out 2>&1 ||
    { cat convert.out; exit 1; }
echo "lcm-to-ssllog: $(tail -1 convert.out)"

"$BIN/ssllog-to-lcm" match.log.gz fromssl.lcm >back.out 2>&1 || { cat back.out; exit 1; }
echo "ssllog-to-lcm: $(tail -1 back.out)"
"$BIN/tracker" --replay fromssl.lcm --out replayed.lcm >tracker.out 2>&1 || { cat tracker.out; exit 1; }
mkdir pics
"$BIN/viewer" --render fromssl.lcm --out pics --fps 2 >viewer.out 2>&1 || { cat viewer.out; exit 1; }

lcm_json match.lcm match.json
lcm_json fromssl.lcm fromssl.json
lcm_json replayed.lcm replayed.json
python3 "$SSLCMP" replay match.json replayed.json 30 800 1.0
python3 - match.json fromssl.json pics <<'PY'
import json, math, os, sys
def load(path):
    out = {}
    for line in open(path):
        e = json.loads(line)
        out.setdefault(e["channel"], []).append(e)
    return out
orig, back = (load(p) for p in sys.argv[1:3])

ref_o = [e["msg"] for e in orig["REFEREE"]]
ref_b = [e["msg"] for e in back.get("REFEREE", [])]
key = lambda r: (r["stage"], r["command"], r["yellow"]["score"], r["blue"]["score"])
assert len(ref_b) == len(ref_o), ("REFEREE", len(ref_o), len(ref_b))
bad = [i for i, (a, b) in enumerate(zip(ref_o, ref_b)) if key(a) != key(b)]
assert not bad, "referee messages changed: first at %d: %s vs %s" % (bad[0], key(ref_o[bad[0]]), key(ref_b[bad[0]]))
final = ref_b[-1]
print("referee: %d messages back, stage/command/score equal; final %d:%d" %
      (len(ref_b), final["yellow"]["score"], final["blue"]["score"]))

pics = [p for p in os.listdir(sys.argv[3]) if p.endswith(".png")]
span = (back["REFEREE"][-1]["utime"] - back["REFEREE"][0]["utime"]) * 1e-6
print("viewer: %d pictures of %.0f s" % (len(pics), span))
assert len(pics) >= 2 * span * 0.9, (len(pics), span)
PY
echo "RESULT match (3v3, 2 x 10 s) -> SSL log -> ssllog-to-lcm -> tracker and viewer: referee, ids and poses kept"
