/* Shared by the formation closed-loop tests: a formation set attached to
 * the loop's actions core, and the masks recorded frame by frame with their
 * time, so the robots' truth (SIM_TRUTH) is compared with the mask that
 * held at the same instant (the core plans for the latency-compensated
 * time, a few frames ahead of the camera). */
#ifndef FORMATION_LOOP_UTIL_H
#define FORMATION_LOOP_UTIL_H
#include "act_test_util.h"

extern "C" {
#include "formation_set.h"
}

namespace fmtest {

// The loop's message time of simulated t = 0 (loop.cpp); Recorder::add checks it against OBJECTS.
constexpr int64_t kLoopEpochUs = 1700000000000000;

struct MaskRecord {
    double t;
    fm_state_t mask[FM_MAX_MEMBERS];
    fm_state_t virt;
    int move;
};

class Recorder {
public:
    // Once per frame: the masks (for the core's world time) and the members' truth (for the simulated time).
    void add(acttest::Loop &loop, const act_core_t *c, const fm_entry_t *e)
    {
        MaskRecord r{};
        r.t = (c->world.t - kLoopEpochUs) * 1e-6;
        ck_assert_msg(std::fabs(r.t - loop.time()) < 0.3, "mask time %.3f s, simulated time %.3f s", r.t, loop.time());
        for (int i = 0; i < e->f.n; i++)
            r.mask[i] = e->m.mask[i];
        r.virt = e->m.virt;
        r.move = e->move;
        if (rec_.empty() || r.t > rec_.back().t)
            rec_.push_back(r);
        Truth q{};
        q.t = loop.time();
        for (int i = 0; i < e->f.n; i++)
            q.p[i] = loop.pose(0, e->f.id[i]).head<2>();
        truth_.push_back(q);
    }
    // Member-to-mask distances of members 0..n-1 at the mask records in [t0, t1]
    // (the truth interpolated to each record's time).
    std::vector<double> errors(int n, double t0, double t1) const
    {
        std::vector<double> out;
        size_t k = 1;
        for (const MaskRecord &r : rec_) {
            if (r.t < t0 || r.t > t1)
                continue;
            while (k < truth_.size() && truth_[k].t < r.t)
                k++;
            if (k >= truth_.size() || truth_[k - 1].t > r.t)
                continue;
            const Truth &a = truth_[k - 1], &b = truth_[k];
            const double u = std::clamp((r.t - a.t) / std::max(b.t - a.t, 1e-9), 0.0, 1.0);
            for (int i = 0; i < n; i++)
                out.push_back((a.p[i] + u * (b.p[i] - a.p[i]) - Eigen::Vector2d(r.mask[i].x, r.mask[i].y)).norm());
        }
        return out;
    }
    const std::vector<MaskRecord> &records() const { return rec_; }

private:
    struct Truth {
        double t;
        Eigen::Vector2d p[FM_MAX_MEMBERS];
    };
    std::vector<MaskRecord> rec_;
    std::vector<Truth> truth_;
};

// Yellow robots 0..n-1 standing on the places of a template (spacing) around (x0, y0); the template in *t.
inline std::vector<acttest::LoopRobot> on_template(int tmpl, int n, double spacing, double x0, double y0,
                                                   fm_formation_t *t)
{
    const int ids[FM_MAX_MEMBERS] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14};
    char why[160];
    fm_init(t, "t", FM_BLOCK, FM_VIRTUAL_ID0);
    ck_assert_msg(fm_base_from_template(t, tmpl, n, ids, spacing, why, sizeof why) == 0, "%s", why);
    std::vector<acttest::LoopRobot> robots;
    for (int i = 0; i < n; i++)
        robots.push_back({0, i, x0 + t->base[i].x, y0 + t->base[i].y, 0});
    return robots;
}

// Yellow's actions core over ids with the formation set fs in it, after 0.3 s of frames (the robots seen).
inline act_core_t *with_formations(acttest::Loop &loop, uint16_t ids, fm_set_t *fs)
{
    act_core_t *core = loop.add_actions(0, ids);
    fm_set_init(fs, 0);
    core->formations = fs;
    loop.run_for(0.3);
    return core;
}

inline double rms(const std::vector<double> &v)
{
    double s = 0;
    for (double e : v)
        s += e * e;
    return v.empty() ? 0 : std::sqrt(s / v.size());
}

inline double maxabs(const std::vector<double> &v)
{
    double m = 0;
    for (double e : v)
        m = std::max(m, std::fabs(e));
    return m;
}

inline void print_contacts(acttest::Loop &loop)
{
    for (const sim::ContactEvent &e : loop.robot_contacts())
        printf("  contact at %.2f s: %d/%d - %d/%d at (%.2f, %.2f), %.2f m/s\n", e.t_us * 1e-6, e.team_a, e.id_a,
               e.team_b, e.id_b, e.point.x(), e.point.y(), e.rel_speed);
    fflush(stdout);  // before an assertion ends the test's process
}

}  // namespace fmtest
#endif
