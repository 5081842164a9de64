# actions: the simulator's DETECTIONS -> tracker -> actions (one process per team) -> radio --sim.
# Give any robot any action from a shell in the same network namespace (docs/actions.md):
#   scripts/netns-run sh -c 'scripts/launch actions & sleep 4; build/bin/actions-cmd --team YELLOW --id 1 --wait 10 goto 1 0.5 90'
# ACTIONS_CONFIG picks another config/actions.cfg, PLANNER=catalogue the thesis's avoidance.
include sim-truth
proc actions --team YELLOW --config ${ACTIONS_CONFIG:-$TOP/config/actions.cfg} --planner ${PLANNER:-bangbang}
proc actions --team BLUE --config ${ACTIONS_CONFIG:-$TOP/config/actions.cfg} --planner ${PLANNER:-bangbang}
