# Referee and both regies in lockstep (launch --speed max: sim, tracker,
# referee, two regies; no actions): a whole match of 2 x 10 simulated seconds
# runs to its end (POST_GAME), nobody is reported missing, and two runs give
# identical REFEREE, ACTIONS_* and REGIE_STATE_* messages.
source "$(dirname "$0")/../../../test/integ/lib.sh"
cat >"$WORK/ls.profile" <<'P'
run $TOP/scripts/match-scenario --preset 5v5 --out $RUN.scenario.cfg
proc sim --config $RUN.scenario.cfg
proc tracker
proc referee --half 10 --break 2 --robots 5
proc regie --team YELLOW --config $TOP/config/teams/bold.cfg
proc regie --team BLUE --config $TOP/config/teams/cautious.cfg
P
for run in 1 2; do
    LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/ls.profile" --speed max --duration 30 --quiet --log "$WORK/run$run.lcm" \
        >"$WORK/launch$run.out" 2>&1
    "$BIN/lcm-dump" --channel '^(REFEREE|ACTIONS_.*|REGIE_STATE_.*|LOCKSTEP)$' "$WORK/run$run.lcm" >"$WORK/run$run.jsonl"
done
cat "$WORK/run1.referee.out"
python3 - "$WORK/run1.jsonl" "$WORK/run2.jsonl" <<'PY'
import json, sys
runs = []
for path in sys.argv[1:]:
    per = {}
    for l in open(path):
        e = json.loads(l)
        per.setdefault(e["channel"], []).append(json.dumps(e["msg"], sort_keys=True))
    runs.append(per)
a, b = runs
ref = [json.loads(m) for m in a["REFEREE"]]
assert ref[-1]["stage"] == 13 and ref[-1]["command"] == 0, "the match did not end"
missing = [json.loads(m) for m in a.get("LOCKSTEP", []) if json.loads(m)["kind"] == 3]  # KIND_MISSING
assert not missing, "members reported missing: %s" % missing[:3]
for ch in ("REFEREE", "ACTIONS_YELLOW", "ACTIONS_BLUE", "REGIE_STATE_YELLOW", "REGIE_STATE_BLUE"):
    assert len(a[ch]) > 100, (ch, len(a[ch]))
    assert a[ch] == b[ch], "%s differs between the runs" % ch
    print("%s: %d messages, identical in both runs" % (ch, len(a[ch])))
print("RESULT lockstep match to its end, %d REFEREE messages, repeatable" % len(ref))
PY
