# The thesis's 1 v 1 ping-pong (Tab. 4.6) as a refereed match: 2 x 150
# simulated seconds in lockstep (sim, tracker, radio, referee, per team regie +
# actions).  Asserted on the log (match-summary): at least 20 shots, keeper
# saves and goals both happen, no robot centre more than 0.3 m beyond the lines
# (actions' field_margin: robots may leave the lines to get behind a ball), no
# STOP or HALT rule broken (SIM_TRUTH), the match reaches its end.
source "$(dirname "$0")/../../../test/integ/lib.sh"
PRESET=5v5 SIZE=1 HALF=150 LOGDIR=$WORK "$TOP/scripts/match" --speed max --duration 600 --log "$WORK/pingpong.lcm" \
    >"$WORK/match.out" 2>&1 || { tail -20 "$WORK/match.out"; exit 1; }
tail -8 "$WORK/match.out"
"$TOP/scripts/match-summary" --json "$WORK/pingpong.lcm" >"$WORK/summary.json"
python3 - "$WORK/summary.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
shots, goals, saves = sum(r["kicks"]), sum(r["score"]), sum(r["saves"])
print("shots %d (on goal %d), goals %d, saves %d, off field %.3f m, STOP/HALT broken %d/%d, stage %d"
      % (shots, sum(r["shots_on_goal"]), goals, saves, r["robot_off_field_m"], r["stop_violations"],
         r["halt_violations"], r["final_stage"]))
assert r["final_stage"] == 13, "the match did not end"
assert shots >= 20 and goals >= 1 and saves >= 1, r
assert r["robot_off_field_m"] <= 0.3, r
assert r["stop_violations"] == 0 and r["halt_violations"] == 0, r
print("RESULT ping-pong: %d shots, %d goals, %d saves" % (shots, goals, saves))
PY
