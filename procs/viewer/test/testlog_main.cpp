/* viewer-testlog: writes an LCM log of a made-up match for the viewer's tests
 * and benchmarks (lcm/eventlog.h, the lcm-logger format): OBJECTS at 50 Hz of
 * N robots on ellipses (or standing, --static), SIM_TRUTH, DETECTIONS, PATHS,
 * FORMATION_YELLOW, ACTION_STATE_*, REGIE_STATE_*, REFEREE (a goal for BLUE
 * at half time), PROC_STATUS of three processes, STATUS of every robot, and
 * optionally rendered camera FRAMEs (--frame-rate). */
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <getopt.h>
#include <string>

#include "../../sim/render/render.h"
#include "logs.hpp"
#include "xb/action_state_t.hpp"
#include "xb/detections_t.hpp"
#include "xb/formation_t.hpp"
#include "xb/frame_t.hpp"
#include "xb/paths_t.hpp"
#include "xb/proc_status_t.hpp"
#include "xb/referee_t.hpp"
#include "xb/regie_state_t.hpp"
#include "xb/robot_status_t.hpp"
#include "xb/sim_truth_t.hpp"
#include "xb_params.h"

namespace {

struct Opt {
    std::string out;
    double seconds = 10, frame_rate = 0;
    int robots = 12;
    bool still = false;
};

const int64_t T0 = 1735689600000000LL; /* 2025-01-01: in the past, so no message is "a day ahead" when played live */

xb::objects_t objects(const Opt &o, int64_t t, int64_t k)
{
    /* standing robots: the pose at time 0, every frame */
    xb::objects_t m = viewer_test::objects_at(o.robots, o.still ? T0 : t, k);
    m.utime = t + 2000;
    m.frame_utime = t;
    m.predict_utime = t + 30000;
    if (o.still)
        for (auto &r : m.robots)
            r.vx = r.vy = 0;
    m.ball.kick_utime = T0 + 1000000;
    m.ball.kick_speed = 3.2;
    return m;
}

void write_frame(viewer_test::LogWriter &w, xb_renderer_t *r, const xb_camera_model_t &cam, const xb::objects_t &m,
                 int64_t t, int64_t seq)
{
    xb_render_scene_t s{};
    for (const auto &rs : m.robots) {
        if (s.num_robots >= XB_RENDER_MAX_ROBOTS)
            break;
        xb_render_robot_t &q = s.robots[s.num_robots++];
        q.team = rs.team;
        q.id = rs.id;
        q.x = rs.x;
        q.y = rs.y;
        q.phi = rs.phi;
        q.vx = rs.vx;
        q.vy = rs.vy;
    }
    s.ball.visible = 1;
    s.ball.x = m.ball.x;
    s.ball.y = m.ball.y;
    s.ball.z = 0.0215;
    s.seed = (uint64_t)seq + 1;
    xb::frame_t f{};
    f.utime = t;
    f.seq = seq;
    f.width = cam.width;
    f.height = cam.height;
    f.stride = 3 * cam.width;
    f.pixel_format = xb::frame_t::PIXEL_RGB8;
    f.size = f.stride * f.height;
    f.data.resize(f.size);
    xb_renderer_render(r, &s, f.data.data(), f.stride);
    w.write("FRAME", f, t + 1000);
}

void write_second(viewer_test::LogWriter &w, const Opt &o, int64_t t, int64_t s)
{
    for (const char *name : {"tracker", "vision", "radio"}) {
        xb::proc_status_t p{};
        p.utime = t;
        p.seq = s;
        p.name = name;
        p.pid = 100;
        p.rate = 50;
        p.loop_time = 0.0004;
        p.loop_time_max = 0.0011;
        p.messages_in = 50 * s;
        p.messages_out = 50 * s;
        w.write("PROC_STATUS", p, t + 300);
    }
    (void)o;
}

void write_frame_topics(viewer_test::LogWriter &w, const Opt &o, const xb::objects_t &m, int64_t t, int64_t k)
{
    xb::sim_truth_t st{};
    st.utime = t;
    st.seq = k;
    for (const auto &r : m.robots) {
        xb::sim_robot_t q{};
        q.team = r.team;
        q.id = r.id;
        q.x = r.x + 0.01;
        q.y = r.y;
        q.phi = r.phi;
        q.vx = r.vx;
        q.vy = r.vy;
        for (int i = 0; i < 3; i++)
            q.wheel_speed[i] = 10 * std::sin(t * 1e-6 + i);
        st.robots.push_back(q);
    }
    st.num_robots = (int32_t)st.robots.size();
    st.ball_x = m.ball.x;
    w.write("SIM_TRUTH", st, t + 200);

    xb::detections_t d{};
    d.utime = t + 1500;
    d.seq = k;
    d.frame_utime = t;
    for (const auto &r : m.robots) {
        xb::robot_detection_t q{};
        q.team = r.team;
        q.id = r.id;
        q.x = r.x - 0.015;
        q.y = r.y + 0.01;
        q.phi = r.phi + 0.05;
        q.confidence = 1;
        q.markers_seen = 31;
        d.robots.push_back(q);
    }
    d.num_robots = (int32_t)d.robots.size();
    w.write("DETECTIONS", d, t + 1500);

    for (int team = 0; team < 2; team++) {
        xb::action_state_t a{};
        a.utime = t + 3000;
        a.seq = k;
        a.team = (int8_t)team;
        a.frame_utime = t;
        for (const auto &r : m.robots)
            if (r.team == team) {
                xb::robot_action_state_t q{};
                q.id = r.id;
                q.action = (int16_t)(r.id % 2 ? 1 : 7);
                q.phase_name = r.id % 2 ? "drive" : "approach";
                q.target_x = r.x + 0.4 * std::cos(r.phi);
                q.target_y = r.y + 0.4 * std::sin(r.phi);
                q.target_phi = r.phi;
                q.error = 0.4;
                a.robots.push_back(q);
            }
        a.num_robots = (int32_t)a.robots.size();
        w.write(team ? "ACTION_STATE_BLUE" : "ACTION_STATE_YELLOW", a, t + 3000);
    }
    (void)o;
}

void write_slow_topics(viewer_test::LogWriter &w, const Opt &o, const xb::objects_t &m, int64_t t, int64_t k)
{
    xb::referee_t r{};
    r.utime = t;
    r.seq = k;
    bool second = t - T0 >= (int64_t)(o.seconds * 5e5);
    r.stage = second ? xb::referee_t::STAGE_NORMAL_SECOND_HALF : xb::referee_t::STAGE_NORMAL_FIRST_HALF;
    r.stage_time_left = (int64_t)(o.seconds * 1e6) - (t - T0);
    r.command = second ? xb::referee_t::COMMAND_FORCE_START : xb::referee_t::COMMAND_NORMAL_START;
    r.command_counter = second ? 2 : 1;
    r.next_command = -1;
    r.blue.score = second ? 1 : 0;
    r.yellow.name = "YELLOW";
    r.blue.name = "BLUE";
    r.blue_on_positive_half = true;
    r.reason = second ? "goal for BLUE" : "";
    r.event_team = r.event_robot = -1;
    w.write("REFEREE", r, t + 100);

    xb::formation_t f{};
    f.utime = t;
    f.seq = k;
    f.team = 0;
    f.name = "block";
    f.structure = xb::formation_t::STRUCTURE_BLOCK;
    f.parent_id = -1;
    f.virtual_id = 20;
    f.x = -1.5;
    f.y = 0;
    f.phi = 0;
    for (int i = 0; i < 3; i++) {
        xb::formation_bond_t b{};
        b.id = (int8_t)i;
        b.ref_id = -1;
        b.angle = M_PI / 2 + i * 2 * M_PI / 3;
        b.distance = 0.4;
        b.mask_x = f.x + b.distance * std::cos(b.angle);
        b.mask_y = f.y + b.distance * std::sin(b.angle);
        f.bonds.push_back(b);
    }
    f.num_bonds = 3;
    w.write("FORMATION_YELLOW", f, t + 150);

    for (int team = 0; team < 2; team++) {
        xb::regie_state_t g{};
        g.utime = t;
        g.seq = k;
        g.team = (int8_t)team;
        g.frame_utime = t - 20000;
        g.play = team ? "defend" : "attack";
        g.why = team ? "ball in own half" : "ball in opponent half";
        for (const auto &rs : m.robots)
            if (rs.team == team && rs.id < 2) {
                xb::regie_role_t role{};
                role.role = rs.id == 0 ? "keeper" : "attacker";
                role.id = rs.id;
                g.roles.push_back(role);
            }
        g.num_roles = (int32_t)g.roles.size();
        w.write(team ? "REGIE_STATE_BLUE" : "REGIE_STATE_YELLOW", g, t + 160);
    }

    xb::paths_t ps{};
    ps.utime = t;
    ps.seq = k;
    for (const auto &rs : m.robots) {
        xb::path_t p{};
        p.kind = xb::path_t::KIND_RECORDED;
        p.team = rs.team;
        p.id = rs.id;
        for (int j = 0; j < 20; j++) {
            xb::objects_t past = viewer_test::objects_at(o.robots, o.still ? T0 : t - j * 100000, 0);
            for (const auto &q : past.robots)
                if (q.team == rs.team && q.id == rs.id) {
                    p.x.push_back(q.x);
                    p.y.push_back(q.y);
                    p.t.push_back(t - j * 100000);
                }
        }
        p.num_points = (int32_t)p.x.size();
        ps.paths.push_back(p);
    }
    ps.num_paths = (int32_t)ps.paths.size();
    w.write("PATHS", ps, t + 170);

    for (const auto &rs : m.robots) {
        xb::robot_status_t s{};
        s.utime = t;
        s.seq = k * o.robots + rs.id;
        s.team = rs.team;
        s.id = rs.id;
        s.level = 4;
        s.battery = 14.8 - 0.01 * rs.id;
        s.kicker_ready = true;
        s.accepted = (int32_t)((k * 5) & 255);
        w.write("STATUS", s, t + 180);
    }
}

} // namespace

int main(int argc, char **argv)
{
    Opt o;
    static const struct option opts[] = {{"out", required_argument, 0, 'o'},     {"seconds", required_argument, 0, 's'},
                                         {"robots", required_argument, 0, 'n'},  {"static", no_argument, 0, 'S'},
                                         {"frame-rate", required_argument, 0, 'f'}, {"help", no_argument, 0, 'h'},
                                         {0, 0, 0, 0}};
    int c;
    while ((c = getopt_long(argc, argv, "", opts, nullptr)) != -1) {
        switch (c) {
        case 'o': o.out = optarg; break;
        case 's': o.seconds = atof(optarg); break;
        case 'n': o.robots = atoi(optarg); break;
        case 'S': o.still = true; break;
        case 'f': o.frame_rate = atof(optarg); break;
        case 'h':
            printf("usage: viewer-testlog --out FILE [--seconds S] [--robots N] [--static] [--frame-rate HZ]\n");
            return 0;
        default: return 2;
        }
    }
    if (o.out.empty() || !(o.seconds > 0) || o.robots < 1 || o.robots > 32) {
        fprintf(stderr, "viewer-testlog: --out FILE, --seconds > 0, --robots 1..32\n");
        return 2;
    }
    xb_renderer_t *r = nullptr;
    xb_camera_model_t cam;
    if (o.frame_rate > 0) {
        xb_field_params_t field;
        xb_camera_params_t cp;
        char err[256];
        std::string cfg = std::string(xb_config_dir()) + "/field-ssl2008.cfg";
        if (xb_load_field_params(cfg.c_str(), &field, &cp, err, sizeof err) != 0) {
            fprintf(stderr, "viewer-testlog: %s\n", err);
            return 1;
        }
        xb_camera_overhead(&cam, cp.width, cp.height, cp.height_above_field, &field);
        xb_render_options_t ro;
        xb_render_options_default(&ro);
        r = xb_renderer_create(&cam, &field, &ro, err, sizeof err);
        if (!r) {
            fprintf(stderr, "viewer-testlog: %s\n", err);
            return 1;
        }
    }
    viewer_test::LogWriter w(o.out);
    int64_t frames = (int64_t)std::llround(o.seconds * 50), frame_every = o.frame_rate > 0 ? (int64_t)std::llround(50 / o.frame_rate) : 0;
    for (int64_t k = 0; k <= frames; k++) {
        int64_t t = T0 + k * 20000;
        xb::objects_t m = objects(o, t, k);
        if (k % 50 == 0)
            write_second(w, o, t, k / 50);
        if (k % 5 == 0)
            write_slow_topics(w, o, m, t, k / 5);
        if (frame_every && k % frame_every == 0)
            write_frame(w, r, cam, m, t, k / frame_every);
        write_frame_topics(w, o, m, t, k);
        w.write("OBJECTS", m, t + 2500);
    }
    if (r)
        xb_renderer_destroy(r);
    printf("viewer-testlog: %s: %.1f s, %d robots%s\n", o.out.c_str(), o.seconds, o.robots, o.still ? ", standing" : "");
    return 0;
}
