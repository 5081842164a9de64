# match-vision: the match with rendered camera frames -> vision -> tracker
# (the whole chain of DESIGN.md §1); the environment of match.profile.
run $TOP/scripts/match-scenario --preset ${PRESET:-5v5} ${SIZE:+--size $SIZE} --out $RUN.scenario.cfg --field-out $RUN.field --actions-config-out $RUN.actions.cfg
run $TOP/scripts/sim-colors $RUN.colors
proc sim --config $RUN.scenario.cfg --seed ${SEED:-1} --render --camera-out $RUN.camera.yaml
after 1
proc vision --lut $RUN.colors/sim.lut --calibration $RUN.camera.yaml
proc tracker
proc radio --sim
include match-teams
