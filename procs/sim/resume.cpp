/* Resuming from the last SIM_TRUTH of a log (resume.h). */
#include "resume.h"

#include <cmath>
#include <vector>

extern "C" {
#include "xb_logread.h"
#include "xb_msg_types.h"
#include "xb_sane.h"
#include "xb_sim_truth_t.h"
}

namespace sim {

int resume_from_log(const std::string &log, Scenario *sc, int64_t *utime, int64_t *first_utime, std::string *err)
{
    xb_logread_t r;
    char why[512];
    if (xb_logread_open(&r, log.c_str(), why, sizeof why)) {
        *err = why;
        return -1;
    }
    std::vector<uint8_t> first, last;
    xb_log_event_t ev;
    while (xb_logread_next(&r, &ev) == 1)
        if (std::string(ev.channel) == "SIM_TRUTH" && xb_msg_check_values(XB_MSG(sim_truth_t), ev.data, ev.datalen,
                                                                          nullptr, 0) == 0) {
            last.assign(ev.data, ev.data + ev.datalen);
            if (first.empty())
                first = last;
        }
    xb_logread_close(&r);
    xb_sim_truth_t t;
    if (!first.empty() && xb_msg_decode(XB_MSG(sim_truth_t), first.data(), (int)first.size(), &t, why, sizeof why) == 0) {
        *first_utime = t.utime;
        xb_sim_truth_t_decode_cleanup(&t);
    }
    if (last.empty() || xb_msg_decode(XB_MSG(sim_truth_t), last.data(), (int)last.size(), &t, why, sizeof why)) {
        *err = log + ": no SIM_TRUTH to resume from";
        return -1;
    }
    for (int i = 0; i < t.num_robots; i++) {
        const xb_sim_robot_t &s = t.robots[i];
        if (!xb_sane_sim_robot(&s, why, sizeof why))
            continue;
        for (ScenarioRobot &sr : sc->robots)
            if (sr.team == s.team && sr.id == s.id) {
                sr.x = s.x;
                sr.y = s.y;
                sr.phi = std::remainder(s.phi, 2 * M_PI);
            }
    }
    if (xb_sane_position(t.ball_x, t.ball_y)) {
        sc->ball_pos = Vec2(t.ball_x, t.ball_y);
        sc->ball_vel = std::hypot(t.ball_vx, t.ball_vy) <= XB_SANE_MAX_SPEED ? Vec2(t.ball_vx, t.ball_vy) : Vec2::Zero();
    }
    *utime = t.utime;
    xb_sim_truth_t_decode_cleanup(&t);
    return 0;
}

}  // namespace sim
