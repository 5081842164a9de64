/* Association of one camera's robot detections with the robot tracks, and
 * the track updates (the rules are in tracker_core.h). */
#include <algorithm>
#include <cmath>

#include "geom.h"
#include "tracker_core.h"
#include "xb_sane.h"

namespace xbt {

enum SpareKind { SPARE_UNTRUSTED, SPARE_DUPLICATE, SPARE_OUTLIER, SPARE_NEW };

struct Det {
    int team, id;
    bool trusted;
    double conf;
    RobotMeas z;
};

/* A detection not taken by the track of its id, and why. */
struct AssocSpare {
    Det det;
    SpareKind kind;
};

/* One camera frame being associated. */
struct AssocFrame {
    int64_t t;
    int camera;
    std::vector<Det> dets;
    std::vector<AssocSpare> spares;
    bool matched[kTeams][kIds] = {};
    double prev_dt[kTeams][kIds] = {}; // s since each track's last update
};

namespace {

int id_bits(int markers) { return __builtin_popcount(markers & 0xF); }

/* Checks one entry and turns it into a measurement; false = malformed. */
bool make_det(const xb::robot_detection_t &r, const RobotConfig &c, Det *out, std::string *why)
{
    if (!std::isfinite(r.phi) || !std::isfinite(r.confidence) || !xb_sane_position(r.x, r.y)) {
        *why = "non-finite or out-of-range robot position";
        return false;
    }
    if (r.team != 0 && r.team != 1) {
        *why = "robot team " + std::to_string(r.team) + " is neither 0 nor 1";
        return false;
    }
    /* vision always reads an id 0..15 and says in markers_seen how sure it is */
    if (r.id < 0 || r.id >= kIds) {
        *why = "robot id " + std::to_string(r.id) + " out of range";
        return false;
    }
    bool id_ok = true;
    out->team = r.team;
    out->id = id_ok ? r.id : -1;
    out->trusted = id_ok && (r.markers_seen & 0xF) == 0xF && !r.reconstructed;
    out->conf = r.confidence;
    double w = r.confidence > 0.05 ? r.confidence : 0.05;
    /* Three markers still give the diagonal sum (§4.6.5); fewer do not. */
    bool phi_ok = !r.reconstructed && id_bits(r.markers_seen) >= 3;
    out->z = {r.x, r.y, xb_wrap_angle(r.phi), phi_ok, c.pos_sigma * c.pos_sigma / w, c.phi_sigma * c.phi_sigma / w};
    return true;
}

/* The measurement as seen at the filter's time. */
RobotMeas meas_at(const RobotTrack &tr, const RobotMeas &z, int64_t t)
{
    return t < tr.kf.t ? robot_meas_forward(tr.kf, z, (double)(tr.kf.t - t) * 1e-6) : z;
}

bool in_gate(const RobotTrack &tr, const RobotMeas &z, const RobotConfig &c, double *chi2)
{
    *chi2 = robot_kf_pos_chi2(tr.kf, z);
    double dist = std::hypot(z.x - tr.kf.s(0), z.y - tr.kf.s(1));
    return *chi2 < c.gate_chi2 || dist < c.gate_min;
}

const char *team_name(int team) { return team == 0 ? "YELLOW" : "BLUE"; }

} // namespace

BodyCommand Tracker::command_for(int team, int id, int64_t t) const
{
    /* Only a command sent before t can have moved the robot by then; its
     * utime is on the host clock, t on the capture clock. */
    const TimedCommand &c = cmds_[team][id];
    int64_t sent = c.utime - clock_offset_us(clock_, cfg_.latency_bound);
    if (!c.valid || t < sent || t - sent > (int64_t)(cfg_.robot.cmd_timeout * 1e6))
        return {false, 0, 0, 0};
    return {true, c.vx, c.vy, c.omega};
}

void Tracker::advance(RobotKF *kf, const RobotTrack &tr, int team, int id, int64_t t) const
{
    const int64_t limit = tr.last_seen + (int64_t)std::llround(cfg_.robot.coast_limit * 1e6);
    const int64_t to = std::min(t, limit);
    if (to > kf->t)
        robot_kf_predict(kf, to, command_for(team, id, to), tr.q_scale, tr.a_scale, cfg_.robot);
    if (t > kf->t)
        robot_kf_hold(kf, t, cfg_.robot);
}

void Tracker::predict_track(RobotTrack *tr, int team, int id, int64_t t) { advance(&tr->kf, *tr, team, id, t); }

/* Innovations of one sign for several frames mean the model lags (a curve
 * or an acceleration without a command, a robot not following its command):
 * more process noise until they are zero-mean again.  The running mean of
 * zero-mean innovations has the variance s * k / (2 - k). */
static void adapt_one(double chi2, double limit, double max, double *scale)
{
    *scale = chi2 > limit ? std::min(*scale * 1.5, max) : std::max(*scale * 0.9, 1.0);
}

void Tracker::adapt(RobotTrack *tr, const Eigen::Vector2d &y, double s_var, const RobotMeas &z)
{
    const RobotConfig &rc = cfg_.robot;
    const double k = 0.2, w = k / (2.0 - k);
    tr->innov_mean += k * (y - tr->innov_mean);
    adapt_one(tr->innov_mean.squaredNorm() / (s_var * w), rc.adapt_chi2, rc.adapt_max, &tr->q_scale);
    if (!z.has_phi)
        return;
    double iphi = xb_angle_diff(z.phi, tr->kf.s(2));
    tr->innov_phi_mean += k * (iphi - tr->innov_phi_mean);
    double s_phi = tr->kf.P(2, 2) + z.phi_var;
    adapt_one(tr->innov_phi_mean * tr->innov_phi_mean / (s_phi * w), rc.adapt_chi2, rc.adapt_max, &tr->a_scale);
}

void Tracker::apply(RobotTrack *tr, const RobotMeas &zin, int64_t t, double prev_dt)
{
    const RobotConfig &rc = cfg_.robot;
    RobotMeas z = meas_at(*tr, zin, t);
    Eigen::Vector2d y;
    double s_var;
    double chi2 = robot_kf_pos_chi2(tr->kf, z, &y, &s_var);
    if (chi2 > rc.maneuver_chi2)
        robot_kf_widen(&tr->kf, z, prev_dt, rc);
    adapt(tr, y, s_var, z);
    robot_kf_update(&tr->kf, z);
    tr->hits++;
    tr->gate_misses = 0;
    if (t > tr->last_seen)
        tr->last_seen = t;
    Eigen::Vector3d v = tr->kf.s.segment<3>(3);
    if (tr->last_v_t > 0 && tr->kf.t > tr->last_v_t) {
        double dt = (double)(tr->kf.t - tr->last_v_t) * 1e-6;
        double k = 1.0 - std::exp(-dt / cfg_.robot.accel_tau);
        tr->acc += k * ((v - tr->last_v) / dt - tr->acc);
    }
    tr->last_v = v;
    tr->last_v_t = tr->kf.t;
    path_add(&tr->path, tr->kf.s(0), tr->kf.s(1), tr->kf.t, cfg_.path_spacing, cfg_.path_points);
}

void Tracker::start_track(int team, int id, const RobotMeas &z, int64_t t)
{
    RobotTrack &tr = robots_[team][id];
    tr = RobotTrack();
    tr.active = true;
    robot_kf_init(&tr.kf, z, t, cfg_.robot);
    tr.hits = 1;
    tr.created = tr.last_seen = t;
    tr.last_v_t = t;
    path_add(&tr.path, z.x, z.y, t, cfg_.path_spacing, cfg_.path_points);
    stats_.created++;
}

/* Every trusted detection in group claims one (team, id): the one nearest
 * the track wins if inside the gate; the others become spares. */
void Tracker::claim_id(AssocFrame &f, const std::vector<size_t> &group)
{
    const RobotConfig &rc = cfg_.robot;
    const Det &first = f.dets[group[0]];
    int team = first.team, id = first.id;
    RobotTrack &tr = robots_[team][id];
    size_t best = group[0];
    bool pass = false;
    double best_chi2 = INFINITY;
    for (size_t j : group) {
        double chi2;
        bool ok = tr.active && in_gate(tr, meas_at(tr, f.dets[j].z, f.t), rc, &chi2);
        if (tr.active ? chi2 < best_chi2 : f.dets[j].conf > f.dets[best].conf) {
            best_chi2 = tr.active ? chi2 : best_chi2;
            best = j;
            pass = ok;
        }
    }
    for (size_t j : group)
        if (j != best)
            f.spares.push_back({f.dets[j], SPARE_DUPLICATE});
    const Det &win = f.dets[best];
    if (!tr.active) {
        f.spares.push_back({win, SPARE_NEW});
    } else if (pass) {
        apply(&tr, win.z, f.t, f.prev_dt[team][id]);
        f.matched[team][id] = true;
    } else if (++tr.gate_misses >= rc.reinit_frames) {
        /* Seen elsewhere again and again: the robot was moved. */
        int hits = tr.hits;
        int64_t created = tr.created;
        start_track(team, id, win.z, f.t);
        tr.hits = hits + 1;
        tr.created = created;
        stats_.created--;
        stats_.reinits++;
        f.matched[team][id] = true;
    } else {
        f.spares.push_back({win, SPARE_OUTLIER});
    }
}

/* A spare joins the nearest free track of its team within spare_dist and
 * the gate; else it starts a track (a new id), or is counted. */
void Tracker::place_spare(AssocFrame &f, const AssocSpare &sp, std::vector<std::string> *problems)
{
    const RobotConfig &rc = cfg_.robot;
    const Det &det = sp.det;
    int found = -1;
    double found_d = rc.spare_dist;
    for (int id = 0; id < kIds; id++) {
        const RobotTrack &tr = robots_[det.team][id];
        if (!tr.active || f.matched[det.team][id])
            continue;
        double chi2;
        RobotMeas z = meas_at(tr, det.z, f.t);
        double dist = std::hypot(z.x - tr.kf.s(0), z.y - tr.kf.s(1));
        if (dist < found_d && in_gate(tr, z, rc, &chi2)) {
            found = id;
            found_d = dist;
        }
    }
    if (found >= 0) {
        apply(&robots_[det.team][found], det.z, f.t, f.prev_dt[det.team][found]);
        f.matched[det.team][found] = true;
        if (sp.kind != SPARE_UNTRUSTED || det.id != found)
            stats_.reassigned++;
        return;
    }
    switch (sp.kind) {
    case SPARE_NEW:
        start_track(det.team, det.id, det.z, f.t);
        f.matched[det.team][det.id] = true;
        break;
    case SPARE_DUPLICATE:
        stats_.duplicate_ids++;
        problems->push_back("camera " + std::to_string(f.camera) + ": duplicate " + team_name(det.team) + " " +
                            std::to_string(det.id) + " at (" + std::to_string(det.z.x) + ", " +
                            std::to_string(det.z.y) + ") rejected, the track is elsewhere");
        break;
    case SPARE_OUTLIER:
        stats_.gate_rejects++;
        break;
    case SPARE_UNTRUSTED:
        break;
    }
}

void Tracker::update_robots(const xb::detections_t &d, std::vector<std::string> *problems)
{
    AssocFrame f;
    f.t = d.frame_utime;
    f.camera = d.camera_id;
    for (const xb::robot_detection_t &r : d.robots) {
        Det det;
        std::string why;
        if (make_det(r, cfg_.robot, &det, &why)) {
            f.dets.push_back(det);
        } else {
            stats_.bad_detections++;
            problems->push_back("camera " + std::to_string(d.camera_id) + ": " + why);
        }
    }
    stats_.detections += (int64_t)f.dets.size();
    for (int team = 0; team < kTeams; team++)
        for (int id = 0; id < kIds; id++) {
            RobotTrack &tr = robots_[team][id];
            if (!tr.active)
                continue;
            f.prev_dt[team][id] = (double)(f.t - tr.kf.t) * 1e-6;
            predict_track(&tr, team, id, f.t);
        }
    std::vector<bool> done(f.dets.size(), false);
    for (size_t i = 0; i < f.dets.size(); i++) {
        if (done[i] || !f.dets[i].trusted)
            continue;
        std::vector<size_t> group;
        for (size_t j = i; j < f.dets.size(); j++)
            if (!done[j] && f.dets[j].trusted && f.dets[j].team == f.dets[i].team && f.dets[j].id == f.dets[i].id) {
                group.push_back(j);
                done[j] = true;
            }
        claim_id(f, group);
    }
    for (const Det &det : f.dets)
        if (!det.trusted)
            f.spares.push_back({det, SPARE_UNTRUSTED});
    for (const AssocSpare &sp : f.spares)
        place_spare(f, sp, problems);
}

} // namespace xbt
