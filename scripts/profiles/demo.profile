# demo (make run): sim-chain with the control-level demonstration of control.
include sim-chain
after 3
once control --team YELLOW --id 0 script $TOP/config/demo-control-levels.txt
