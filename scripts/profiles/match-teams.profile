# match-teams: the referee and the two team controllers of a match (included
# by match and match-vision, which write $RUN.scenario.cfg, $RUN.field and
# $RUN.actions.cfg).
# Each team is its own regie + actions pair; radio lets COMMANDS_YELLOW
# command only yellow robots and COMMANDS_BLUE only blue ones
# (config/radio.cfg), so neither team's processes can move the other's robots.
proc referee --field $(cat $RUN.field) --half ${HALF:-90} --robots $(grep -c YELLOW $RUN.scenario.cfg) --yellow ${YELLOW_TEAM:-bold} --blue ${BLUE_TEAM:-cautious} --contacts sim
proc regie --team YELLOW --config $TOP/config/teams/${YELLOW_TEAM:-bold}.cfg --field $(cat $RUN.field)
proc actions --team YELLOW --config $RUN.actions.cfg
proc regie --team BLUE --config $TOP/config/teams/${BLUE_TEAM:-cautious}.cfg --field $(cat $RUN.field)
proc actions --team BLUE --config $RUN.actions.cfg
