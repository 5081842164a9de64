# sim-truth: the simulator's DETECTIONS (ground truth + camera noise) -> tracker -> radio --sim; no rendering.
proc sim --config ${SCENARIO:-$TOP/config/scenarios/default.cfg}
proc tracker
proc radio --sim
