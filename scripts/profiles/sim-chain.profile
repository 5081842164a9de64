# sim-chain: the simulator renders camera frames -> vision -> tracker -> radio --sim -> sim
# (the whole loop of DESIGN.md §1 in software).  SCENARIO picks the scenario file.
run $TOP/scripts/sim-colors $RUN.colors
proc sim --config ${SCENARIO:-$TOP/config/scenarios/default.cfg} --render --camera-out $RUN.camera.yaml
after 1
proc vision --lut $RUN.colors/sim.lut --calibration $RUN.camera.yaml
proc tracker
proc radio --sim
