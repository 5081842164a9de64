/* Round trips of every mapped message type through our encoder, the protobuf
 * wire bytes and our decoder (DETECTIONS, geometry, OBJECTS, REFEREE,
 * COMMANDS, SIM_CONTROL), over many random messages: what the mapping
 * promises (ssl_*_map.h) must come back, within float precision; and the
 * decoders' validation: bad numbers, ids and times are dropped and counted,
 * never passed on. */
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "ssl_geometry.h"
#include "ssl_referee_map.h"
#include "ssl_sim_map.h"
#include "ssl_tracked_map.h"
#include "ssl_vision_map.h"
#include "xb_params.h"

/* Last: its macros clash with the C++ library headers. */
#include "xb_check.h"

namespace {

const int64_t kT0 = 1765800000000000; // 2025-12-15, us
const int kSeeds = 200;

/* Serialise and parse again: what goes over the wire. */
template <typename M>
M wire(const M &m)
{
    std::string bytes;
    ck_assert(m.SerializeToString(&bytes));
    M back;
    ck_assert(back.ParseFromString(bytes));
    return back;
}

double uni(std::mt19937 &g, double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
int uint(std::mt19937 &g, int a, int b) { return std::uniform_int_distribution<int>(a, b)(g); }

xb::detections_t random_detections(std::mt19937 &g)
{
    xb::detections_t d{};
    d.frame_utime = kT0 + uint(g, 0, 1000000000);
    d.utime = d.frame_utime + uint(g, 1000, 40000);
    d.seq = uint(g, 0, 1 << 30);
    d.camera_id = (int16_t)uint(g, 0, 7);
    for (int team = 0; team < 2; team++)
        for (int id = 0; id < 16; id++) {
            if (uint(g, 0, 2) == 0)
                continue;
            xb::robot_detection_t r{};
            r.team = (int8_t)team;
            r.id = (int8_t)id;
            r.x = uni(g, -4.5, 4.5);
            r.y = uni(g, -3.0, 3.0);
            r.phi = uni(g, -M_PI, M_PI);
            r.confidence = uni(g, 0, 1);
            r.markers_seen = 0x1F;
            r.pixel_x = uni(g, 0, 1920);
            r.pixel_y = uni(g, 0, 1200);
            d.robots.push_back(r);
        }
    for (int i = uint(g, 0, 3); i > 0; i--) {
        xb::ball_detection_t b{};
        b.x = uni(g, -4.5, 4.5);
        b.y = uni(g, -3, 3);
        b.z = uni(g, 0, 0.5);
        b.confidence = uni(g, 0, 1);
        b.area = uint(g, 0, 500);
        b.pixel_x = uni(g, 0, 1920);
        b.pixel_y = uni(g, 0, 1200);
        d.balls.push_back(b);
    }
    d.num_robots = (int32_t)d.robots.size();
    d.num_balls = (int32_t)d.balls.size();
    return d;
}

const xb::robot_detection_t *find_robot(const xb::detections_t &d, int team, int id)
{
    for (const auto &r : d.robots)
        if (r.team == team && r.id == id)
            return &r;
    return nullptr;
}

START_TEST(detections_round_trip)
{
    std::mt19937 g(1);
    sslb::VisionParams vp;
    double worst_mm = 0, worst_rad = 0;
    for (int s = 0; s < kSeeds; s++) {
        xb::detections_t d = random_detections(g);
        ssl::SSL_WrapperPacket w;
        sslb::Problems pr;
        sslb::detections_to_ssl(d, vp, w.mutable_detection(), &pr);
        ck_assert_int_eq(pr.count, 0);
        ssl::SSL_WrapperPacket back = wire(w);
        ck_assert(back.detection().robots_blue_size() + back.detection().robots_yellow_size() == d.num_robots);
        for (const auto &r : back.detection().robots_blue())
            ck_assert(std::fabs(r.height() - 150.0f) < 1e-3);
        xb::detections_t out;
        ck_assert(sslb::ssl_to_detections(back.detection(), vp, d.utime + 5, d.seq, &out, &pr));
        ck_assert_int_eq(pr.count, 0);
        ck_assert_int_eq(out.frame_utime, d.frame_utime);
        ck_assert_int_eq(out.utime, d.utime + 5);
        ck_assert_int_eq(out.camera_id, d.camera_id);
        ck_assert_int_eq(out.num_robots, d.num_robots);
        ck_assert_int_eq(out.num_balls, d.num_balls);
        for (const auto &r : d.robots) {
            const xb::robot_detection_t *o = find_robot(out, r.team, r.id);
            ck_assert_ptr_nonnull(o);
            worst_mm = std::max(worst_mm, 1000 * std::hypot(o->x - r.x, o->y - r.y));
            worst_rad = std::max(worst_rad, std::fabs(std::remainder(o->phi - r.phi, 2 * M_PI)));
            ck_assert(std::fabs(o->confidence - r.confidence) < 1e-6);
            ck_assert(std::fabs(o->pixel_x - r.pixel_x) < 1e-3 && std::fabs(o->pixel_y - r.pixel_y) < 1e-3);
            ck_assert_int_eq(o->markers_seen, 0x1F);
        }
        for (int i = 0; i < d.num_balls; i++) {
            const auto &a = d.balls[i], &b = out.balls[i];
            ck_assert(std::fabs(a.x - b.x) < 1e-6 && std::fabs(a.y - b.y) < 1e-6 && std::fabs(a.z - b.z) < 1e-6);
            ck_assert_int_eq(a.area, b.area);
        }
    }
    printf("detections round trip: worst position %.6f mm, orientation %.2e rad over %d frames\n", worst_mm,
           worst_rad, kSeeds);
    ck_assert(worst_mm < 0.001);
    ck_assert(worst_rad < 1e-6);
}
END_TEST

START_TEST(detections_bad_input_dropped)
{
    sslb::VisionParams vp;
    ssl::SSL_DetectionFrame f;
    f.set_frame_number(1);
    f.set_t_capture(1765800000.5);
    f.set_t_sent(1765800000.52);
    f.set_camera_id(0);
    auto add = [&](ssl::SSL_DetectionRobot *r, int id, float x) {
        r->set_confidence(0.9f);
        if (id >= 0)
            r->set_robot_id((uint32_t)id);
        r->set_x(x);
        r->set_y(0);
        r->set_orientation(0.5f);
        r->set_pixel_x(1);
        r->set_pixel_y(1);
    };
    add(f.add_robots_yellow(), 3, 100);          // good
    add(f.add_robots_yellow(), 16, 100);         // id out of range
    add(f.add_robots_blue(), -1, 100);           // no id
    add(f.add_robots_blue(), 4, NAN);            // NaN
    add(f.add_robots_blue(), 5, 1e9f);           // far off
    add(f.add_robots_blue(), 6, INFINITY);       // inf
    ssl::SSL_DetectionBall *b = f.add_balls();
    b->set_confidence(1);
    b->set_x(NAN);
    b->set_y(0);
    b->set_pixel_x(0);
    b->set_pixel_y(0);
    b = f.add_balls();
    b->set_confidence(1);
    b->set_x(10);
    b->set_y(20);
    b->set_pixel_x(0);
    b->set_pixel_y(0);
    xb::detections_t d;
    sslb::Problems pr;
    ck_assert(sslb::ssl_to_detections(wire(f), vp, kT0, 7, &d, &pr));
    ck_assert_int_eq(d.num_robots, 1);
    ck_assert_int_eq(d.robots[0].id, 3);
    ck_assert_int_eq(d.num_balls, 1);
    ck_assert(std::fabs(d.balls[0].z - vp.ball_radius) < 1e-12); // no z: on the floor
    ck_assert_int_eq(pr.count, 6);
    /* Frames that are not frames. */
    for (double t : {(double)NAN, -1.0, 1e300, (double)INFINITY}) {
        f.set_t_capture(t);
        sslb::Problems p2;
        ck_assert(!sslb::ssl_to_detections(f, vp, kT0, 7, &d, &p2));
        ck_assert_int_eq(p2.count, 1);
    }
    f.set_t_capture(1765800000.5);
    f.set_camera_id(100000);
    sslb::Problems p3;
    ck_assert(!sslb::ssl_to_detections(f, vp, kT0, 7, &d, &p3));
    /* A robot without an orientation: position only. */
    ssl::SSL_DetectionFrame f2;
    f2.set_frame_number(1);
    f2.set_t_capture(1765800000.5);
    f2.set_t_sent(1765800000.5);
    f2.set_camera_id(1);
    add(f2.add_robots_blue(), 2, -1500);
    f2.mutable_robots_blue(0)->clear_orientation();
    ck_assert(sslb::ssl_to_detections(wire(f2), vp, kT0, 8, &d, &pr));
    ck_assert_int_eq(d.num_robots, 1);
    ck_assert_int_eq(d.robots[0].markers_seen, 0x10);
    ck_assert(std::fabs(d.robots[0].x + 1.5) < 1e-9);
    /* Our own NaN never goes out. */
    xb::detections_t ours{};
    xb::robot_detection_t r{};
    r.team = 2; // no team
    ours.robots.push_back(r);
    r.team = 0;
    r.x = NAN;
    ours.robots.push_back(r);
    ours.num_robots = 2;
    ssl::SSL_DetectionFrame out;
    sslb::Problems p4;
    sslb::detections_to_ssl(ours, vp, &out, &p4);
    ck_assert_int_eq(out.robots_yellow_size() + out.robots_blue_size(), 0);
    ck_assert_int_eq(p4.count, 2);
}
END_TEST

START_TEST(geometry_round_trip)
{
    const char *fields[] = {"field-ssl2008.cfg", "field-divb.cfg"};
    for (const char *name : fields) {
        char path[512], err[256];
        snprintf(path, sizeof path, "%s/%s", xb_config_dir(), name);
        xb_field_params_t fp;
        xb_camera_params_t cp;
        ck_assert_msg(xb_load_field_params(path, &fp, &cp, err, sizeof err) == 0, "%s", err);
        std::vector<sslb::CameraGeometry> cams(1);
        cams[0].camera_id = 0;
        xb_camera_overhead(&cams[0].model, cp.width, cp.height, cp.height_above_field, &fp);
        ssl::SSL_WrapperPacket w;
        sslb::geometry_to_ssl(fp, 0.09, cams, w.mutable_geometry());
        ssl::SSL_WrapperPacket back = wire(w);
        const auto &f = back.geometry().field();
        ck_assert_int_eq(f.field_length(), (int)std::lround(fp.length * 1000));
        ck_assert_int_eq(f.field_lines_size(), 8);
        ck_assert_int_eq(f.field_arcs_size(), 5);
        xb_field_params_t fb;
        sslb::Problems pr;
        ck_assert(sslb::ssl_to_field(f, &fb, &pr));
        ck_assert(std::fabs(fb.length - fp.length) < 1e-3 && std::fabs(fb.width - fp.width) < 1e-3);
        ck_assert(std::fabs(fb.goal_width - fp.goal_width) < 1e-3 && std::fabs(fb.boundary - fp.boundary) < 1e-3);
        ck_assert(std::fabs(fb.defense_radius - fp.defense_radius) < 1e-3);
        ck_assert(std::fabs(fb.defense_stretch - fp.defense_stretch) < 2e-3);
        ck_assert(std::fabs(fb.center_circle_radius - fp.center_circle_radius) < 1e-3);
        /* The camera: straight above the centre spot at its height. */
        const auto &c = back.geometry().calib(0);
        double pos[3];
        sslb::ssl_camera_position(c, pos);
        ck_assert(std::fabs(pos[0]) < 1e-6 && std::fabs(pos[1]) < 1e-6);
        ck_assert(std::fabs(pos[2] - cp.height_above_field) < 1e-4);
        ck_assert(std::fabs(c.derived_camera_world_tz() - 1000 * cp.height_above_field) < 0.1);
        ck_assert_int_eq(c.pixel_image_width(), cp.width);
        ck_assert(std::fabs(c.focal_length() - cams[0].model.fx) < 1e-3);
    }
    /* A field of a negative size is refused. */
    ssl::SSL_GeometryFieldSize bad;
    bad.set_field_length(-9000);
    bad.set_field_width(6000);
    bad.set_goal_width(1000);
    bad.set_goal_depth(180);
    bad.set_boundary_width(300);
    xb_field_params_t fb;
    sslb::Problems pr;
    ck_assert(!sslb::ssl_to_field(bad, &fb, &pr));
    ck_assert_int_eq(pr.count, 1);
}
END_TEST

xb::objects_t random_objects(std::mt19937 &g)
{
    xb::objects_t o{};
    o.frame_utime = kT0 + uint(g, 0, 1000000000);
    o.predict_utime = o.frame_utime + 40000;
    o.utime = o.frame_utime + 20000;
    o.seq = uint(g, 0, 1 << 30);
    const int8_t states[] = {xb::robot_state_t::TRACK_CONFIRMED, xb::robot_state_t::TRACK_COASTING,
                             xb::robot_state_t::TRACK_INVISIBLE};
    for (int team = 0; team < 2; team++)
        for (int id = 0; id < 16; id += uint(g, 1, 4)) {
            xb::robot_state_t r{};
            r.team = (int8_t)team;
            r.id = (int8_t)id;
            r.track_state = states[uint(g, 0, 2)];
            r.x = uni(g, -4.5, 4.5);
            r.y = uni(g, -3, 3);
            r.phi = uni(g, -M_PI, M_PI);
            r.vx = uni(g, -3, 3);
            r.vy = uni(g, -3, 3);
            r.omega = uni(g, -10, 10);
            o.robots.push_back(r);
        }
    o.num_robots = (int32_t)o.robots.size();
    o.ball.valid = uint(g, 0, 4) != 0;
    o.ball.visible = uint(g, 0, 1);
    o.ball.x = uni(g, -4.5, 4.5);
    o.ball.y = uni(g, -3, 3);
    o.ball.z = 0.0215;
    o.ball.vx = uni(g, -5, 5);
    o.ball.vy = uni(g, -5, 5);
    return o;
}

START_TEST(objects_round_trip)
{
    std::mt19937 g(2);
    sslb::TrackedParams tp;
    tp.uuid = sslb::random_uuid();
    ck_assert_int_eq(tp.uuid.size(), 36);
    ck_assert(tp.uuid != sslb::random_uuid());
    for (int s = 0; s < kSeeds; s++) {
        xb::objects_t o = random_objects(g);
        ssl::TrackerWrapperPacket w;
        sslb::Problems pr;
        sslb::objects_to_ssl(o, tp, &w, &pr);
        ck_assert_int_eq(pr.count, 0);
        ssl::TrackerWrapperPacket back = wire(w);
        ck_assert_str_eq(back.uuid().c_str(), tp.uuid.c_str());
        xb::objects_t out;
        ck_assert(sslb::ssl_to_objects(back, tp, kT0, 9, &out, &pr));
        ck_assert_int_eq(pr.count, 0);
        ck_assert_int_eq(out.predict_utime, o.predict_utime);
        ck_assert_int_eq(out.num_robots, o.num_robots);
        for (int i = 0; i < o.num_robots; i++) {
            const auto &a = o.robots[i], &b = out.robots[i];
            ck_assert_int_eq(a.team, b.team);
            ck_assert_int_eq(a.id, b.id);
            ck_assert_int_eq(a.track_state, b.track_state);
            ck_assert(std::fabs(a.x - b.x) < 1e-6 && std::fabs(a.y - b.y) < 1e-6);
            ck_assert(std::fabs(std::remainder(a.phi - b.phi, 2 * M_PI)) < 1e-6);
            ck_assert(std::fabs(a.vx - b.vx) < 1e-6 && std::fabs(a.vy - b.vy) < 1e-6);
            ck_assert(std::fabs(a.omega - b.omega) < 1e-5);
        }
        ck_assert_int_eq(out.ball.valid, o.ball.valid);
        if (o.ball.valid) {
            ck_assert_int_eq(out.ball.visible, o.ball.visible);
            ck_assert(std::fabs(out.ball.x - o.ball.x) < 1e-6 && std::fabs(out.ball.vy - o.ball.vy) < 1e-6);
            ck_assert(std::fabs(out.ball.z - o.ball.z) < 1e-6);
        }
    }
    /* Bad tracked robots and frames. */
    ssl::TrackerWrapperPacket w;
    w.set_uuid("x");
    ssl::TrackerWrapperPacket empty = w;
    xb::objects_t out;
    sslb::Problems pr;
    ck_assert(!sslb::ssl_to_objects(empty, tp, kT0, 1, &out, &pr));
    ssl::TrackedFrame *f = w.mutable_tracked_frame();
    f->set_frame_number(1);
    f->set_timestamp(1765800000.0);
    for (int k = 0; k < 4; k++) {
        ssl::TrackedRobot *r = f->add_robots();
        r->mutable_robot_id()->set_id(k == 1 ? 99 : 1);
        r->mutable_robot_id()->set_team(k == 2 ? ssl::UNKNOWN : ssl::BLUE);
        r->mutable_pos()->set_x(k == 3 ? NAN : 1.0f);
        r->mutable_pos()->set_y(0);
        r->set_orientation(0);
    }
    ck_assert(sslb::ssl_to_objects(wire(w), tp, kT0, 1, &out, &pr));
    ck_assert_int_eq(out.num_robots, 1);
    ck_assert_int_eq(pr.count, 4);
    f->set_timestamp(NAN);
    ck_assert(!sslb::ssl_to_objects(w, tp, kT0, 1, &out, &pr));
}
END_TEST

xb::referee_t random_referee(std::mt19937 &g, int event)
{
    xb::referee_t r{};
    r.utime = kT0 + uint(g, 0, 1 << 30);
    r.seq = uint(g, 0, 1000);
    r.stage = (int8_t)uint(g, 0, 13);
    r.stage_time_left = uint(g, -100000000, 300000000);
    r.command = (int8_t)uint(g, 0, 17);
    r.command_counter = uint(g, 0, 1000);
    r.command_utime = r.utime - uint(g, 0, 1000000);
    for (xb::referee_team_t *t : {&r.yellow, &r.blue}) {
        t->name = t == &r.yellow ? "XBase gelb" : "blue \"team\"";
        t->score = uint(g, 0, 10);
        t->red_cards = uint(g, 0, 2);
        t->yellow_cards = uint(g, 0, 5);
        t->yellow_card_active = uint(g, 0, 2);
        t->timeouts = uint(g, 0, 4);
        t->timeout_time = uint(g, 0, 300000000);
        t->goalkeeper = uint(g, 0, 15);
        t->foul_counter = uint(g, 0, 6);
        t->max_allowed_bots = uint(g, 0, 11);
    }
    r.designated_valid = uint(g, 0, 1);
    r.designated_x = r.designated_valid ? uni(g, -4.5, 4.5) : 0;
    r.designated_y = r.designated_valid ? uni(g, -3, 3) : 0;
    r.blue_on_positive_half = uint(g, 0, 1);
    r.next_command = (int8_t)uint(g, -1, 17);
    r.event = (int16_t)event;
    bool has_actor = sslb::event_to_ssl_type(event) != ssl::GameEvent::UNKNOWN_GAME_EVENT_TYPE &&
                     event != xb::referee_t::EVENT_NO_PROGRESS;
    r.event_team = has_actor ? (int8_t)uint(g, 0, 1) : (int8_t)-1;
    bool has_robot = has_actor && event != xb::referee_t::EVENT_PLACEMENT_DONE &&
                     event != xb::referee_t::EVENT_RESTART_TIMEOUT;
    r.event_robot = has_robot ? (int8_t)uint(g, 0, 15) : (int8_t)-1;
    r.reason = "reason " + std::to_string(event);
    r.action_time_left = uint(g, 0, 1) ? -1 : uint(g, -5000000, 10000000);
    return r;
}

START_TEST(referee_round_trip)
{
    std::mt19937 g(3);
    sslb::RefereeParams rp;
    rp.source_identifier = sslb::random_uuid();
    int mapped = 0;
    for (int event = 0; event <= xb::referee_t::EVENT_RESTART_TIMEOUT; event++) {
        bool maps = sslb::event_to_ssl_type(event) != 0;
        mapped += maps;
        for (int s = 0; s < 20; s++) {
            xb::referee_t r = random_referee(g, event);
            ssl::Referee m;
            sslb::Problems pr;
            sslb::referee_to_ssl(r, rp, &m, &pr);
            ck_assert_int_eq(pr.count, 0);
            ssl::Referee back = wire(m);
            xb::referee_t o;
            ck_assert(sslb::ssl_to_referee(back, r.seq, &o, &pr));
            ck_assert_int_eq(o.utime, r.utime);
            ck_assert_int_eq(o.stage, r.stage);
            ck_assert_int_eq(o.stage_time_left, r.stage_time_left);
            ck_assert_int_eq(o.command, r.command);
            ck_assert_int_eq(o.command_counter, r.command_counter);
            ck_assert_int_eq(o.command_utime, r.command_utime);
            for (int k = 0; k < 2; k++) {
                const xb::referee_team_t &a = k ? r.blue : r.yellow, &b = k ? o.blue : o.yellow;
                ck_assert_str_eq(a.name.c_str(), b.name.c_str());
                ck_assert_int_eq(a.score, b.score);
                ck_assert_int_eq(a.red_cards, b.red_cards);
                ck_assert_int_eq(a.yellow_cards, b.yellow_cards);
                ck_assert_int_eq(a.yellow_card_active, b.yellow_card_active);
                ck_assert_int_eq(a.timeouts, b.timeouts);
                ck_assert_int_eq(a.timeout_time, b.timeout_time);
                ck_assert_int_eq(a.goalkeeper, b.goalkeeper);
                ck_assert_int_eq(a.foul_counter, b.foul_counter);
                ck_assert_int_eq(a.max_allowed_bots, b.max_allowed_bots);
            }
            ck_assert_int_eq(o.designated_valid, r.designated_valid);
            ck_assert(std::fabs(o.designated_x - r.designated_x) < 1e-6);
            ck_assert(std::fabs(o.designated_y - r.designated_y) < 1e-6);
            ck_assert_int_eq(o.blue_on_positive_half, r.blue_on_positive_half);
            ck_assert_int_eq(o.next_command, r.next_command);
            ck_assert_int_eq(o.action_time_left, r.action_time_left);
            ck_assert_str_eq(o.reason.c_str(), r.reason.c_str());
            ck_assert_int_eq(o.event, maps ? r.event : 0);
            ck_assert_int_eq(o.event_team, maps ? r.event_team : -1);
            ck_assert_int_eq(o.event_robot, maps ? r.event_robot : -1);
        }
    }
    printf("referee: %d of %d events map to SSL game events\n", mapped, xb::referee_t::EVENT_RESTART_TIMEOUT);
    ck_assert_int_eq(mapped, 12);
    /* An unknown command number (a newer game controller): the parser keeps
     * it as an unknown field, so the required command is missing and the
     * message is refused before any mapping. */
    ssl::Referee m;
    sslb::Problems pr;
    sslb::referee_to_ssl(random_referee(g, 0), rp, &m, &pr);
    ssl::Referee m2 = m;
    m2.clear_command();
    std::string bytes = m2.SerializePartialAsString();
    bytes.push_back((char)(4 << 3));
    bytes.push_back((char)99);
    ssl::Referee m3;
    ck_assert(!m3.ParseFromString(bytes));
    xb::referee_t o;
    /* A game event we do not map: named in the reason. */
    ssl::Referee m4 = m;
    m4.clear_status_message();
    m4.clear_game_events();
    m4.add_game_events()->set_type(ssl::GameEvent::BOT_PUSHED_BOT);
    ck_assert(sslb::ssl_to_referee(wire(m4), 0, &o, &pr));
    ck_assert_int_eq(o.event, 0);
    ck_assert_str_eq(o.reason.c_str(), "SSL game event BOT_PUSHED_BOT");
}
END_TEST

START_TEST(commands_round_trip)
{
    using C = xb::robot_command_t;
    std::mt19937 g(4);
    sslb::SimParams sp;
    auto no_pose = [](int, int, double *) { return false; };
    for (int s = 0; s < kSeeds; s++) {
        xb::robot_cmd_t c{};
        c.team = (int8_t)uint(g, 0, 1);
        int unsupported = 0;
        for (int id = 0; id < 16; id++) {
            C rc{};
            rc.id = (int8_t)id;
            rc.level = (int8_t)uint(g, 0, 8);
            unsupported += rc.level != C::LEVEL_BODY_VELOCITY && rc.level != C::LEVEL_STOP && rc.level != C::LEVEL_NONE;
            rc.vx = uni(g, -3, 3);
            rc.vy = uni(g, -3, 3);
            rc.omega = uni(g, -10, 10);
            rc.kick_mode = (int8_t)uint(g, 0, 2);
            rc.kick_speed = uni(g, 0.5, 6);
            rc.dribbler = (int8_t)uint(g, 0, 2);
            c.commands.push_back(rc);
        }
        c.num_commands = 16;
        ssl::RobotControl rc;
        sslb::Problems pr;
        sslb::commands_to_ssl(c, sp, &rc, &pr);
        ck_assert_int_eq(pr.count, unsupported);
        ck_assert_int_eq(rc.robot_commands_size(), 16 - unsupported);
        ssl::RobotControlResponse resp;
        xb::robot_cmd_t out;
        bool any = sslb::ssl_to_commands(wire(rc), c.team, sp, no_pose, kT0, 5, &out, &resp, &pr);
        ck_assert_int_eq(any, 16 - unsupported > 0);
        ck_assert_int_eq(resp.errors_size(), 0);
        ck_assert_str_eq(out.source.c_str(), "ssl-bridge");
        ck_assert_int_eq(out.team, c.team);
        ck_assert_int_eq(out.num_commands, 16 - unsupported);
        int k = 0;
        for (const C &a : c.commands) {
            if (a.level != C::LEVEL_BODY_VELOCITY && a.level != C::LEVEL_STOP && a.level != C::LEVEL_NONE)
                continue;
            const C &b = out.commands[k++];
            ck_assert_int_eq(a.id, b.id);
            if (a.level == C::LEVEL_NONE) {
                ck_assert_int_eq(b.level, C::LEVEL_NONE);
            } else {
                ck_assert_int_eq(b.level, C::LEVEL_BODY_VELOCITY);
                bool stop = a.level == C::LEVEL_STOP;
                ck_assert(std::fabs(b.vx - (stop ? 0 : a.vx)) < 1e-6 && std::fabs(b.vy - (stop ? 0 : a.vy)) < 1e-6);
                ck_assert(std::fabs(b.omega - (stop ? 0 : a.omega)) < 1e-5);
            }
            ck_assert_int_eq(b.kick_mode, a.kick_mode == C::KICK_OFF ? C::KICK_OFF : C::KICK_ON_BARRIER);
            if (a.kick_mode != C::KICK_OFF)
                ck_assert(std::fabs(b.kick_speed - a.kick_speed) < 1e-6);
            ck_assert_int_eq(b.dribbler, a.dribbler == C::DRIBBLER_OFF ? C::DRIBBLER_OFF : C::DRIBBLER_ON);
        }
    }
}
END_TEST

START_TEST(commands_from_ssl_refusals)
{
    sslb::SimParams sp;
    ssl::RobotControl rc;
    auto cmd = [&](int id) {
        ssl::RobotCommand *c = rc.add_robot_commands();
        c->set_id((uint32_t)id);
        return c;
    };
    auto *gv = cmd(1)->mutable_move_command()->mutable_global_velocity();  // field frame, robot 1 at phi = pi/2
    gv->set_x(1.0f);
    gv->set_y(0.0f);
    gv->set_angular(0.5f);
    auto *gv2 = cmd(2)->mutable_move_command()->mutable_global_velocity(); // pose unknown
    gv2->set_x(1);
    gv2->set_y(0);
    gv2->set_angular(0);
    auto *wv = cmd(3)->mutable_move_command()->mutable_wheel_velocity();
    wv->set_front_right(1);
    wv->set_back_right(1);
    wv->set_back_left(1);
    wv->set_front_left(1);
    auto *lv = cmd(4)->mutable_move_command()->mutable_local_velocity();  // too fast
    lv->set_forward(1e6f);
    lv->set_left(0);
    lv->set_angular(0);
    cmd(20);                                                                // bad id
    auto *chip = cmd(5);
    chip->set_kick_speed(3.0f);
    chip->set_kick_angle(45.0f);
    auto *nan = cmd(6)->mutable_move_command()->mutable_local_velocity();
    nan->set_forward(NAN);
    nan->set_left(0);
    nan->set_angular(0);
    auto pose = [](int team, int id, double *phi) {
        if (team != 1 || id != 1)
            return false;
        *phi = M_PI / 2;
        return true;
    };
    ssl::RobotControlResponse resp;
    xb::robot_cmd_t out;
    sslb::Problems pr;
    ck_assert(sslb::ssl_to_commands(wire(rc), 1, sp, pose, kT0, 1, &out, &resp, &pr));
    ck_assert_int_eq(out.num_commands, 2); // robot 1 (global -> local) and robot 5 (chip kicked straight)
    ck_assert_int_eq(out.commands[0].id, 1);
    /* 1 m/s along field +x, robot facing +y: to its right. */
    ck_assert(std::fabs(out.commands[0].vx) < 1e-6 && std::fabs(out.commands[0].vy + 1.0) < 1e-6);
    ck_assert(std::fabs(out.commands[0].omega - 0.5) < 1e-6);
    ck_assert_int_eq(out.commands[1].id, 5);
    ck_assert_int_eq(out.commands[1].kick_mode, xb::robot_command_t::KICK_ON_BARRIER);
    ck_assert_int_eq(resp.errors_size(), 6);
    ck_assert_int_eq(pr.count, 6);
}
END_TEST

START_TEST(sim_control_round_trip)
{
    std::mt19937 g(5);
    for (int s = 0; s < kSeeds; s++) {
        xb::sim_control_t c{};
        c.utime = kT0;
        for (int i = uint(g, 0, 6); i > 0; i--) {
            xb::sim_robot_t r{};
            r.team = (int8_t)uint(g, 0, 1);
            r.id = (int8_t)uint(g, 0, 15);
            r.x = uni(g, -4, 4);
            r.y = uni(g, -3, 3);
            r.phi = uni(g, -M_PI, M_PI);
            r.vx = uni(g, -1, 1);
            r.vy = uni(g, -1, 1);
            r.omega = uni(g, -3, 3);
            c.robots.push_back(r);
        }
        c.num_robots = (int32_t)c.robots.size();
        c.ball_valid = uint(g, 0, 1);
        c.ball_x = uni(g, -4, 4);
        c.ball_y = uni(g, -3, 3);
        c.ball_z = 0.0215;
        c.ball_vx = uni(g, -4, 4);
        c.ball_vy = uni(g, -4, 4);
        ssl::SimulatorCommand cmd;
        sslb::Problems pr;
        sslb::sim_control_to_ssl(c, &cmd, &pr);
        ck_assert_int_eq(pr.count, 0);
        ssl::SimulatorResponse resp;
        xb::sim_control_t out;
        bool any = sslb::ssl_to_sim_control(wire(cmd), kT0 + 1, 3, &out, &resp, &pr);
        ck_assert_int_eq(any, c.ball_valid || c.num_robots > 0);
        ck_assert_int_eq(resp.errors_size(), 0);
        ck_assert_int_eq(out.utime, kT0 + 1);
        ck_assert_int_eq(out.num_robots, c.num_robots);
        ck_assert_int_eq(out.ball_valid, c.ball_valid);
        if (c.ball_valid)
            ck_assert(std::fabs(out.ball_x - c.ball_x) < 1e-6 && std::fabs(out.ball_vy - c.ball_vy) < 1e-6);
        for (int i = 0; i < c.num_robots; i++) {
            const auto &a = c.robots[i], &b = out.robots[i];
            ck_assert(a.team == b.team && a.id == b.id);
            ck_assert(std::fabs(a.x - b.x) < 1e-6 && std::fabs(a.y - b.y) < 1e-6);
            ck_assert(std::fabs(std::remainder(a.phi - b.phi, 2 * M_PI)) < 1e-6);
            ck_assert(std::fabs(a.omega - b.omega) < 1e-5);
        }
    }
    /* What we cannot do is answered, the rest applied. */
    ssl::SimulatorCommand cmd;
    cmd.mutable_config()->set_vision_port(10020);
    cmd.mutable_control()->set_simulation_speed(2.0f);
    auto *b = cmd.mutable_control()->mutable_teleport_ball();
    b->set_x(1.0f);
    b->set_y(-2.0f);
    b->set_z(1.0f);
    b->set_vz(1.0f);
    auto *t = cmd.mutable_control()->add_teleport_robot();
    t->mutable_id()->set_id(0);
    t->mutable_id()->set_team(ssl::YELLOW);
    t->set_x(2.0f);
    t->set_y(3.0f);
    t->set_orientation((float)M_PI / 2);
    auto *t2 = cmd.mutable_control()->add_teleport_robot();
    t2->mutable_id()->set_id(1);
    t2->mutable_id()->set_team(ssl::BLUE);
    t2->set_x(2.0f); // no y, no orientation
    auto *t3 = cmd.mutable_control()->add_teleport_robot();
    t3->mutable_id()->set_id(2);
    t3->mutable_id()->set_team(ssl::BLUE);
    t3->set_present(false);
    ssl::SimulatorResponse resp;
    xb::sim_control_t out;
    sslb::Problems pr;
    ck_assert(sslb::ssl_to_sim_control(wire(cmd), kT0, 1, &out, &resp, &pr));
    ck_assert_int_eq(out.ball_valid, 1);
    ck_assert(std::fabs(out.ball_z - 1.0) < 1e-6);
    ck_assert_int_eq(out.num_robots, 1);
    ck_assert_int_eq(out.robots[0].team, 0);
    ck_assert(std::fabs(out.robots[0].phi - M_PI / 2) < 1e-6);
    ck_assert_int_eq(resp.errors_size(), 5); // config, speed, vz, robot 1 pose, robot 2 removal
}
END_TEST

} // namespace

int main(void)
{
    Suite *s = suite_create("ssl_map");
    TCase *tc = tcase_create("round_trips");
    tcase_add_test(tc, detections_round_trip);
    tcase_add_test(tc, detections_bad_input_dropped);
    tcase_add_test(tc, geometry_round_trip);
    tcase_add_test(tc, objects_round_trip);
    tcase_add_test(tc, referee_round_trip);
    tcase_add_test(tc, commands_round_trip);
    tcase_add_test(tc, commands_from_ssl_refusals);
    tcase_add_test(tc, sim_control_round_trip);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
