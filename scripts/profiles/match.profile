# match (make run): two independent team controllers play a refereed match in
# the simulator, which publishes DETECTIONS (ground truth + camera noise);
# match-vision renders camera frames for vision instead.  docs/regie.md.
# Environment (defaults):
#   PRESET=5v5            5v5 (SSL 2008 field), 6v6 (Division B), 11v11 (Division A)
#   SIZE=N                robots a side instead of the preset's
#   YELLOW_TEAM=bold      team file config/teams/NAME.cfg (strategy and plays)
#   BLUE_TEAM=cautious
#   HALF=90               length of a half, simulated seconds
#   SEED=1                the simulator's noise seed
run $TOP/scripts/match-scenario --preset ${PRESET:-5v5} ${SIZE:+--size $SIZE} --out $RUN.scenario.cfg --field-out $RUN.field --actions-config-out $RUN.actions.cfg
proc sim --config $RUN.scenario.cfg --seed ${SEED:-1}
proc tracker
proc radio --sim
include match-teams
