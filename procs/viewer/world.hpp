/* The viewer's world model: the newest state of every topic the field window
 * shows, built from LCM messages whether they come live or from a log.
 * Contract: apply(channel, bytes, len, rx_utime) is the only way in; it
 * decodes through decode.hpp, counts a message that does not decode as bad
 * input (reason in last_error) and keeps everything else as it was; it counts
 * seq gaps per sender.  rx_utime is the receive time (live) or the log event
 * time (replay); `now()` is the newest rx_utime, the reference for "stale".
 * Unknown channels are ignored.  No Qt, no LCM handle: unit tests feed it. */
#ifndef VIEWER_WORLD_HPP
#define VIEWER_WORLD_HPP
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "xb/action_state_t.hpp"
#include "xb/detections_t.hpp"
#include "xb/formation_t.hpp"
#include "xb/frame_t.hpp"
#include "xb/objects_t.hpp"
#include "xb/paths_t.hpp"
#include "xb/proc_status_t.hpp"
#include "xb/referee_t.hpp"
#include "xb/regie_state_t.hpp"
#include "xb/robot_status_t.hpp"
#include "xb/segments_t.hpp"
#include "xb/sim_truth_t.hpp"

namespace viewer {

constexpr int kTeams = 2;
const char *team_name(int team); /* "YELLOW", "BLUE", "?" */
/* Team of a channel named PREFIX_<team> ("FORMATION_BLUE" -> 1), -1 if it is not one. */
int channel_team(const std::string &channel, const std::string &prefix);

template <class T> struct Stamped {
    T msg;
    int64_t rx = 0; /* receive or log time, microseconds */
};

struct RobotKey {
    int team = 0, id = 0;
    bool operator<(const RobotKey &o) const { return std::tie(team, id) < std::tie(o.team, o.id); }
    bool operator==(const RobotKey &o) const { return team == o.team && id == o.id; }
};

/* One time series for the plots: (time, value), the newest `kPlotSeconds`. */
struct Series {
    std::deque<std::pair<int64_t, double>> points;
    void add(int64_t t, double v);
};
constexpr double kPlotSeconds = 10.0;

struct RobotHistory {
    Series speed, error;
    Series wheel[3];
};

/* Capture -> arrival latency of one stage (receive or log time - frame_utime), last samples. */
struct StageLatency {
    std::deque<double> samples; /* seconds */
    double mean() const;
    double max() const;
    void add(double s);
};

/* Radio link of one robot, from STATUS. */
struct RadioLink {
    Stamped<xb::robot_status_t> last;
    double ack_rate = 0;       /* accepted commands per second */
    double reject_rate = 0;    /* rejected packets per second */
    int64_t rate_since = 0;    /* start of the current rate window */
    int32_t accepted0 = -1, rejected0 = -1;
    int64_t messages = 0;
};

class World {
  public:
    /* false if the bytes were bad input (counted, reason in last_error()). */
    bool apply(const std::string &channel, const void *data, size_t len, int64_t rx_utime);
    void clear();

    int64_t now() const { return now_; }
    int64_t bad_input() const { return bad_input_; }
    int64_t seq_gaps() const { return seq_gaps_; }
    int64_t messages() const { return messages_; }
    const std::string &last_error() const { return last_error_; }

    bool has_objects = false;
    Stamped<xb::objects_t> objects;
    bool has_truth = false;
    Stamped<xb::sim_truth_t> truth;
    std::map<int, Stamped<xb::detections_t>> detections; /* per camera */
    std::map<int, Stamped<xb::segments_t>> segments;     /* per camera */
    std::map<int, Stamped<xb::frame_t>> frames;          /* per camera, newest only */
    /* (kind, object, team, id) -> newest path of that object from any publisher */
    std::map<std::tuple<int, int, int, int>, Stamped<xb::path_t>> paths;
    std::map<std::pair<int, int>, Stamped<xb::formation_t>> formations; /* (team, virtual id) */
    bool has_action_state[kTeams] = {false, false};
    Stamped<xb::action_state_t> action_state[kTeams];
    bool has_regie_state[kTeams] = {false, false};
    Stamped<xb::regie_state_t> regie_state[kTeams];
    bool has_referee = false;
    Stamped<xb::referee_t> referee;
    std::map<std::string, Stamped<xb::proc_status_t>> procs; /* by process name */
    std::map<RobotKey, RadioLink> radio;
    std::map<RobotKey, RobotHistory> history;
    std::map<std::string, StageLatency> latency; /* by stage (channel) */

  private:
    void bad(const std::string &channel, const std::string &why);
    void seq(const std::string &key, int64_t seq);
    void stage(const std::string &name, int64_t rx, int64_t frame_utime);
    template <class T> bool take(const std::string &ch, const void *d, size_t n, T *out);
    void on_objects(const xb::objects_t &m, int64_t rx);
    void on_truth(const xb::sim_truth_t &m, int64_t rx);
    void on_action_state(int team, const xb::action_state_t &m, int64_t rx);
    void on_status(const xb::robot_status_t &m, int64_t rx);

    int64_t now_ = 0, bad_input_ = 0, seq_gaps_ = 0, messages_ = 0;
    std::string last_error_;
    std::map<std::string, int64_t> last_seq_;
};

} // namespace viewer
#endif
