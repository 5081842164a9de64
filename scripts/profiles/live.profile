# live: a real camera and the radio modem.  Set CAMERA (device number or
# /dev/videoN), CALIBRATION (OpenCV YAML), LUT (teach-colors output) and
# SERIAL (modem port), e.g.
#   CAMERA=0 CALIBRATION=cam.yaml LUT=lab.lut SERIAL=/dev/ttyUSB0 scripts/launch live
proc vision-capture --device ${CAMERA:-0}
proc vision --lut ${LUT:?set LUT} --calibration ${CALIBRATION:?set CALIBRATION}
proc tracker
proc radio --serial ${SERIAL:-/dev/ttyUSB0} --baud ${BAUD:-115200}
