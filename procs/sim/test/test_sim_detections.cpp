/* Camera model (DETECTIONS) and scenario loading: noise, dropouts, ID
 * misreads and latency match their settings; the same seed gives the same
 * messages and a whole simulation run is reproducible; scenario files are
 * read and their errors name the file and the setting. */
#include <cmath>
#include <cstdio>
#include <fstream>

#include <unistd.h>

#include "runner.h"
#include "sim_test_util.h"

using namespace sim;

static xb_camera_model_t overhead(const xb_field_params_t &f)
{
    xb_camera_model_t cam;
    xb_camera_overhead(&cam, 768, 576, 4.0, &f);
    return cam;
}

static std::vector<uint8_t> encoded(const xb::detections_t &d)
{
    std::vector<uint8_t> b(d.getEncodedSize());
    d.encode(b.data(), 0, (int)b.size());
    return b;
}

START_TEST(noise_dropout_misread_latency)
{
    const xb_field_params_t f = field_2008();
    World w(WorldParams(), f);
    for (int id = 0; id < 8; id++)
        w.add_robot(id & 1, id, lukas_params(), Drive::VOLTAGE, -1.5 + 0.4 * id, 0.3 * (id % 3), 0.2 * id);
    CameraNoise n;
    n.sigma_xy = 0.003;
    n.dropout = 0.1;
    n.misread = 0.05;
    n.latency = 0.040;
    DetectionModel dm(n, overhead(f), 42, 1000000);
    double sum2 = 0;
    int seen = 0, misread = 0, frames = 0, slots = 0;
    int64_t last_frame = -1;
    for (int k = 0; k < 25 * 400; k++) {  // 8 s
        dm.observe(w);
        w.step();
        xb::detections_t d;
        while (dm.pop_ready(w.time_us(), &d)) {
            ck_assert_int_eq(d.utime - d.frame_utime, 40000);
            ck_assert_int_ge(w.time_us() + 1000000, d.utime);  // never published before it is due
            if (last_frame >= 0)
                ck_assert_int_eq(d.frame_utime - last_frame, 20000);
            last_frame = d.frame_utime;
            ck_assert_int_eq(d.seq, frames);
            frames++;
            slots += w.num_robots();
            for (const auto &r : d.robots) {
                if (r.id >= w.num_robots()) {  // a misread bit named a robot that is not there
                    misread++;
                    continue;
                }
                const SimRobot &t = w.robot(r.id);  // robot index == id here
                const Vec3 p = robot_pose(t.model, t.state);
                if (t.team != r.team || std::hypot(r.x - p.x(), r.y - p.y()) > 0.03) {
                    misread++;
                    continue;
                }
                sum2 += (r.x - p.x()) * (r.x - p.x()) + (r.y - p.y()) * (r.y - p.y());
                seen++;
                double u, v;
                const xb_camera_model_t cam = overhead(f);
                xb_camera_project(&cam, r.x, r.y, t.model.p.height, &u, &v);
                ck_assert_double_eq_tol(r.pixel_x, u, 1e-9);
            }
        }
    }
    const double sigma = std::sqrt(sum2 / (2 * seen));
    const double drop = 1.0 - double(seen + misread) / slots, mis = double(misread) / (seen + misread);
    printf("%d frames: sigma %.2f mm (set 3), dropout %.3f (0.1), misread %.3f (set 0.05)\n",
           frames, sigma * 1e3, drop, mis);
    ck_assert_int_ge(frames, 395);
    ck_assert_double_eq_tol(sigma, 0.003, 0.0003);
    ck_assert_double_eq_tol(drop, 0.1, 0.02);
    ck_assert_double_gt(mis, 0.005);
    ck_assert_double_lt(mis, 0.06);
}
END_TEST

START_TEST(same_seed_same_messages)
{
    const xb_field_params_t f = field_2008();
    World w(WorldParams(), f);
    w.add_robot(0, 3, lukas_params(), Drive::VOLTAGE, 0.5, 0.5, 1.0);
    CameraNoise n;
    DetectionModel a(n, overhead(f), 7, 0), b(n, overhead(f), 7, 0), c(n, overhead(f), 8, 0);
    int differ = 0;
    for (int k = 0; k < 2000; k++) {
        a.observe(w);
        b.observe(w);
        c.observe(w);
        w.step();
        xb::detections_t da, db, dc;
        while (a.pop_ready(w.time_us(), &da)) {
            ck_assert(b.pop_ready(w.time_us(), &db));
            ck_assert(c.pop_ready(w.time_us(), &dc));
            ck_assert(encoded(da) == encoded(db));
            differ += encoded(da) != encoded(dc);
        }
    }
    ck_assert_int_gt(differ, 50);
}
END_TEST

// Every SIM_TRUTH and DETECTIONS message of a run, encoded back to back.
struct Collect : Sink {
    std::vector<uint8_t> bytes;
    void truth(const xb::sim_truth_t &m) override { add(m); }
    void detections(const xb::detections_t &m) override { add(m); }
    template <typename M>
    void add(const M &m)
    {
        std::vector<uint8_t> b(m.getEncodedSize());
        m.encode(b.data(), 0, (int)b.size());
        bytes.insert(bytes.end(), b.begin(), b.end());
    }
};

START_TEST(simulation_is_reproducible)
{
    Scenario sc;
    std::string err;
    ck_assert_msg(load_scenario(std::string(xb_config_dir()) + "/scenarios/default.cfg", &sc, &err) == 0, "%s",
                  err.c_str());
    ck_assert_int_eq((int)sc.robots.size(), 12);
    auto run = [&](uint64_t seed) {
        RunnerOptions ro;
        ro.seed = seed;
        Runner r(sc, ro, overhead(sc.field));
        Collect c;
        // a voltage command to every robot: the firmware moves them all
        for (int64_t t = 0; t < 1000000; t += 20000) {
            for (int i = 0; i < r.world().num_robots(); i++) {
                const SimRobot &rb = r.world().robot(i);
                const uint8_t dst = xb_robot_addr(rb.team, rb.id);
                xb_msg_t m = {};
                m.code = XB_CMD_VOLTAGE;
                m.dst = dst;
                m.src = XB_ADDR_MASTER;
                m.u.wheels[0] = m.u.wheels[1] = 2.0f + 0.1f * i;
                m.u.wheels[2] = 0.5f;
                xb_packet_t pk[XB_MAX_PARTS];
                uint8_t fr[XB_FRAME_LEN];
                ck_assert_int_eq(xb_encode(&m, 0, pk), 1);
                xb_frame_packet(&pk[0], fr);
                r.radio_input(fr, sizeof fr);
            }
            r.advance(t + 20000, c);
        }
        return c.bytes;
    };
    const std::vector<uint8_t> a = run(5), b = run(5), c = run(6);
    printf("1 s of the default scenario: %zu bytes of SIM_TRUTH + DETECTIONS, identical for the same seed\n",
           a.size());
    ck_assert(a == b);
    ck_assert(a != c);
}
END_TEST

static std::string write_temp(const char *text)
{
    char path[] = "/tmp/sim_scenario_XXXXXX";
    const int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    close(fd);
    std::ofstream(path) << text;
    return path;
}

START_TEST(scenario_errors_name_the_setting)
{
    Scenario sc;
    std::string err;
    ck_assert_int_eq(load_scenario("/nonexistent/x.cfg", &sc, &err), -1);
    ck_assert_str_eq(err.c_str(), "/nonexistent/x.cfg: cannot read file");
    const struct {
        const char *text, *expect;
    } cases[] = {
        {"scenario: { field_config = \"field-ssl2008.cfg\"; robots = (); };", "robot_config"},
        {"scenario: { robot_config = \"robot-lukas.cfg\"; field_config = \"field-ssl2008.cfg\"; "
         "robots = ( { team = \"RED\"; id = 0; x = 0; y = 0; phi = 0; } ); };",
         "robots[0]: team"},
        {"scenario: { robot_config = \"robot-lukas.cfg\"; field_config = \"field-ssl2008.cfg\"; "
         "robots = ( { team = \"BLUE\"; id = 1; x = 0; y = 0; phi = 0; }, "
         "{ team = \"BLUE\"; id = 1; x = 1; y = 0; phi = 0; } ); };",
         "robots[1]: duplicate"},
        {"scenario: { robot_config = \"robot-lukas.cfg\"; field_config = \"field-ssl2008.cfg\"; "
         "robots = ( { team = \"BLUE\"; id = 1; x = 0; phi = 0; } ); };",
         "robots[0]: missing or non-numeric 'y'"},
        {"scenario: { robot_config = \"nope.cfg\"; field_config = \"field-ssl2008.cfg\"; robots = (); };",
         "nope.cfg: cannot read file"},
        {"scenario: { robot_config = \"robot-lukas.cfg\"; field_config = \"field-ssl2008.cfg\"; robots = ();"
         " camera = { latency = \"slow\"; }; };",
         "'latency' is not a number"},
        {"scenario: { robot_config = \"robot-lukas.cfg\"; field_config = \"field-ssl2008.cfg\"; "
         "robots = ( { team = \"YELLOW\"; id = 2; x = 9.0; y = 0; phi = 0; } ); };",
         "robots[0]: position outside the walls"},
        {"scenario: { robot_config = ", "syntax error"},
    };
    for (const auto &c : cases) {
        const std::string p = write_temp(c.text);
        ck_assert_int_eq(load_scenario(p, &sc, &err), -1);
        ck_assert_msg(err.find(c.expect) != std::string::npos, "'%s' lacks '%s'", err.c_str(), c.expect);
        ck_assert_msg(err.find("nope.cfg") != std::string::npos || err.find(p) == 0, "'%s' does not name %s",
                      err.c_str(), p.c_str());
        unlink(p.c_str());
    }
}
END_TEST

int main(void) { return run_tests("sim_detections", noise_dropout_misread_latency, same_seed_same_messages, simulation_is_reproducible, scenario_errors_name_the_setting); }
