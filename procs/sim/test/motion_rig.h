/* Test rig for the robot's motion against the simulator's truth: one
 * firmware robot in a World, commanded over its radio bytes, and, when asked,
 * the pose corrections the running system gives it (control fills
 * robot_command_t.pose_* from OBJECTS, radio sends XB_CMD_POSE): the camera
 * sees the true pose every 20 ms, the tracker's output error is Gaussian
 * (sigma 1.5 mm, 0.5 deg, the sim scenario's measured tracker accuracy), and
 * the packet reaches the robot `latency` after the capture, carrying that
 * age; they run 0.5 s before the first command.  Without corrections the master polls the status every 100 ms (the
 * radio keeps a path-running robot's watchdog fed the same way).
 * Deterministic: the noise comes from a seeded generator. */
#ifndef SIM_MOTION_RIG_H
#define SIM_MOTION_RIG_H
#include <cmath>
#include <deque>
#include <random>

#include "sim_test_util.h"  // Check first (its fail() macro)
#include "radio_util.h"
#include "walls.h"

struct PoseFeed {
    bool on = false;
    double sigma_xy = 0.0015, sigma_phi = 0.5 * M_PI / 180;
    int64_t latency_us = 40000;  // capture -> robot: camera 30 ms, tracker, control, radio
    int64_t frame_us = 20000;    // 50 Hz camera
};

class MotionRig {
public:
    MotionRig(const PoseFeed &feed, double x, double y, double phi, uint32_t seed = 1)
        : w_(sim::WorldParams(), field_2008()), feed_(feed), rng_(seed), walls_(sim::field_walls(field_2008()))
    {
        idx_ = w_.add_robot(0, 5, lukas_params(), sim::Drive::FIRMWARE, x, y, phi);
        // Corrections anchor the odometry in the field and average the
        // tracker noise for 0.5 s before any command, as in the running
        // system, where they never stop.
        if (feed_.on)
            run_for(500000);
    }

    sim::World &world() { return w_; }
    sim::SimRobot &robot() { return w_.robot(idx_); }
    const robocon_t &fw() { return robot().fw->controller(); }
    // Truth: pose of the jersey centre, velocity (field frame).
    sim::Vec3 pose() { return sim::robot_pose(robot().model, robot().state); }
    sim::Vec3 velocity() { return sim::robot_velocity(robot().model, robot().state); }
    double time() const { return w_.time_us() * 1e-6; }

    void send(xb_msg_t m) { send_msg(w_, m, 0, 5); }

    void step()
    {
        const int64_t t = w_.time_us();
        if (feed_.on && t % feed_.frame_us == 0)
            capture(t);
        while (!pending_.empty() && pending_.front().due <= t) {
            send(pending_.front().msg);
            pending_.pop_front();
            poses_sent_++;
        }
        if (!feed_.on && t % 100000 == 0) {
            xb_msg_t poll = {};
            poll.code = XB_CMD_STATUS_REQUEST;
            send(poll);
        }
        w_.step();
        w_.take_replies();
        // Closest approach to any wall, for "no contact".
        const sim::Vec3 p = pose();
        for (const sim::Wall &wall : walls_) {
            double depth;
            sim::Vec2 n;
            if (sim::disc_wall_contact(p.head<2>(), robot().model.p.radius, wall, &depth, &n))
                wall_contacts_++;
        }
    }
    void run_for(int64_t us)
    {
        const int64_t end = w_.time_us() + us;
        while (w_.time_us() < end)
            step();
    }
    // Runs until the firmware reports the motion done (not BUSY), then `settle`.
    bool run_until_idle(double max_s, double settle_s)
    {
        const int64_t end = w_.time_us() + (int64_t)(max_s * 1e6);
        run_for(40000);  // the command is executed in the next control cycle
        while (w_.time_us() < end) {
            step();
            xb_status_basic_t st;
            robocon_get_status(&fw(), &st);
            if (!(st.flags & XB_STATUS_BUSY) && fw().position.path == false)
                break;
        }
        const bool done = w_.time_us() < end;
        run_for((int64_t)(settle_s * 1e6));
        return done;
    }
    int wall_contacts() const { return wall_contacts_; }
    int poses_sent() const { return poses_sent_; }

private:
    struct Pending {
        int64_t due;
        xb_msg_t msg;
    };
    void capture(int64_t t)
    {
        std::normal_distribution<double> n(0.0, 1.0);
        const sim::Vec3 p = pose();
        xb_msg_t m = {};
        m.code = XB_CMD_POSE;
        m.u.pose.x = (float)(p.x() + feed_.sigma_xy * n(rng_));
        m.u.pose.y = (float)(p.y() + feed_.sigma_xy * n(rng_));
        m.u.pose.phi = (float)(p.z() + feed_.sigma_phi * n(rng_));
        m.u.pose.age_ms = (uint8_t)std::lround(feed_.latency_us * 1e-3);
        pending_.push_back({t + feed_.latency_us, m});
    }

    sim::World w_;
    PoseFeed feed_;
    std::mt19937 rng_;
    std::vector<sim::Wall> walls_;
    std::deque<Pending> pending_;
    int idx_ = 0, wall_contacts_ = 0, poses_sent_ = 0;
};

// Poses and feeds by name, for the printed tables.
static inline PoseFeed with_pose_correction()
{
    PoseFeed f;
    f.on = true;
    return f;
}
static inline PoseFeed odometry_only() { return PoseFeed(); }
static inline const char *feed_name(const PoseFeed &f) { return f.on ? "pose correction" : "odometry only"; }
#endif
