# replay: plays the DETECTIONS (and COMMANDS) of LOG into a fresh tracker, live
# (for the viewer or lcm-spy); scripts/replay records the new output offline.
#   LOG=logs/...lcm scripts/launch replay
proc tracker
after 0.5
proc xb-logplay '--channels=DETECTIONS|COMMANDS_.*' ${LOG:?set LOG}
