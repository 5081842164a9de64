/* Closed-loop harness for the action tests: the simulator's world (the
 * RoboCon firmware in every robot), its camera model, the real tracker,
 * the real radio logic and one actions core per team, stepped frame by frame
 * in one process: lockstep by construction, deterministic, and as fast as
 * the CPU allows.  The data take the same way as between the processes:
 * DETECTIONS -> tracker -> OBJECTS (encoded, decoded as the C actions core
 * reads it) -> COMMANDS_<team> -> radio_core -> the 12-byte packets -> the
 * robots' firmware; the robots' replies go back to the radio.  Contacts
 * are the simulator's (SIM_TRUTH's contact log). */
#ifndef ACT_TEST_LOOP_H
#define ACT_TEST_LOOP_H
#include <functional>
#include <memory>
#include <vector>

#include "contact_log.h"
#include "runner.h"
#include "scenario.h"
#include "tracker_core.h"

extern "C" {
#include "act_core.h"
#include "radio_core.h"
}

namespace acttest {

struct LoopRobot {
    int team, id;
    double x, y, phi;
};

class Loop {
public:
    // robots: every robot of the scene, each with firmware.  seed: camera noise.
    // The ball starts inside the +x goal (out of the way) unless placed.
    // misread: probability per robot and frame of an ID bit read wrong (< 0: the camera model's).
    Loop(const std::vector<LoopRobot> &robots, uint64_t seed, double ball_x = 3.12, double ball_y = 0,
         double misread = -1);
    ~Loop();

    // An actions core for team over ids, with cfg (default: config/actions.cfg).
    act_core_t *add_actions(int team, uint16_t ids);
    act_core_t *add_actions(int team, uint16_t ids, const act_config_t &cfg);
    act_core_t *core(int team) { return cores_[team].get(); }

    // One action for one robot, as regie would send it.
    void give(int team, const xb_robot_action_t &a);
    // Commands of a test driver (another agent), e.g. the opponents: on COMMANDS_BLUE_TEST.
    void command(int team, const std::vector<xb_robot_command_t> &cmds);

    // Advances by one camera frame (20 ms), or until t_us.
    void frame();
    void run_for(double seconds, const std::function<void(Loop &)> &each_frame = nullptr);
    // Runs until pred or timeout (s); returns whether pred became true.
    bool run_until(const std::function<bool(Loop &)> &pred, double timeout);

    sim::World &world() { return runner_->world(); }
    double time() const { return runner_->time_us() * 1e-6; }
    // Truth of one robot: x, y, phi and velocity.
    Eigen::Vector3d pose(int team, int id);
    Eigen::Vector3d velocity(int team, int id);
    int index(int team, int id) const;
    void place_ball(double x, double y, double vx, double vy);
    void place_robot(int team, int id, double x, double y, double phi);
    // Robot-robot contacts since the start, from SIM_TRUTH (each event with the robots),
    // and SIM_TRUTH's running counter.
    const std::vector<sim::ContactEvent> &robot_contacts() const { return contacts_; }
    int64_t truth_robot_contacts() const { return truth_counter_; }
    // The last OBJECTS (C form, as actions saw it) and the last action state per team.
    const xb_objects_t *objects() const { return have_objects_ ? &objects_c_ : nullptr; }
    const xb_robot_action_state_t *state(int team, int id);
    int64_t frames() const { return frames_; }
    int64_t bad_reports() const { return bad_reports_; }

    struct Sink;

private:
    void on_detections(const xb::detections_t &d);
    void on_objects(const xb::objects_t &o);
    void radio_cycle(int64_t now);

    std::unique_ptr<sim::Runner> runner_;
    std::unique_ptr<xbt::Tracker> tracker_;
    radio_config_t radio_cfg_;
    radio_core_t radio_;
    std::unique_ptr<act_core_t> cores_[2];
    std::vector<uint8_t> state_buf_[2];
    std::vector<sim::ContactEvent> contacts_;
    xb_objects_t objects_c_{};
    bool have_objects_ = false;
    std::vector<uint8_t> objects_buf_;
    xb_action_state_t *last_state_[2] = {nullptr, nullptr};
    int64_t truth_counter_ = 0;
    int64_t frames_ = 0, bad_reports_ = 0, action_seq_ = 0, cmd_seq_ = 0;
    std::unique_ptr<Sink> sink_;
    friend struct Sink;
};

// The actions configuration the process would load (config/actions.cfg).
act_config_t default_config();

}  // namespace acttest
#endif
