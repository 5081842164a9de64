# A 5 v 5 match (bold vs cautious) of 2 x 5 simulated minutes in lockstep.
# Asserted on the log (match-summary): it reaches its end without a stuck state
# (a robot at the ball at least every 30 s outside HALT), with goals, every
# restart taken within the rules' 10 s (no RESTART_TIMEOUT), and no crash at
# fault above 1.5 m/s.
source "$(dirname "$0")/../../../test/integ/lib.sh"
PRESET=5v5 HALF=300 LOGDIR=$WORK "$TOP/scripts/match" --speed max --duration 1200 --log "$WORK/m5.lcm" \
    >"$WORK/match.out" 2>&1 || { tail -20 "$WORK/match.out"; exit 1; }
tail -8 "$WORK/match.out"
"$TOP/scripts/match-summary" --json "$WORK/m5.lcm" >"$WORK/summary.json"
python3 - "$WORK/summary.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(json.dumps(r))
assert r["final_stage"] == 13, "the match did not end"
assert r["longest_untouched_s"] < 30, r["longest_untouched_s"]
assert sum(r["score"]) >= 1, r["score"]
assert r["restart_timeouts"] == 0 and r["restart_max_s"] <= 10, r
assert r["crashes_at_fault"] == 0, r
print("RESULT 5v5 %d:%d, longest untouched %.1f s, %d restarts (longest %.1f s)"
      % (r["score"][0], r["score"][1], r["longest_untouched_s"], r["restarts"], r["restart_max_s"]))
PY
