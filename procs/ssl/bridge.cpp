/* ssl-bridge's directions: see bridge.h. */
#include "bridge.h"

#include <arpa/inet.h>
#include <sys/epoll.h>
#include <unistd.h>

#include "lcm_input.h"
#include "ssl_udp.h"
#include "xb_msg_types.h"
#include "xb/objects_t.hpp"
#include "xb/robot_cmd_t.hpp"
#include "xb/sim_control_t.hpp"

namespace sslb {

Bridge::Bridge(xb_proc_t *proc, lcm::LCM *lcm, const BridgeOptions &o) : proc_(proc), lcm_(lcm), o_(o) {}

Bridge::~Bridge()
{
    for (const Sock &s : rx_)
        close(s.fd);
    for (Tx *t : {&vision_tx_, &tracked_tx_, &referee_tx_, &blue_tx_, &yellow_tx_, &control_tx_})
        if (t->fd >= 0)
            close(t->fd);
    if (epfd_ >= 0)
        close(epfd_);
}

int64_t Bridge::now() const { return xb_proc_now(proc_); }

int Bridge::add_rx(const std::string &addr, Kind kind, std::string *err)
{
    char e[256];
    int fd = ssl_udp_open_rx(addr.c_str(), e, sizeof e);
    if (fd < 0) {
        *err = e;
        return -1;
    }
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.u32 = (uint32_t)rx_.size();
    rx_.push_back({fd, kind});
    if (epoll_ctl(epfd_, EPOLL_CTL_ADD, fd, &ev) != 0) {
        *err = "epoll_ctl failed";
        return -1;
    }
    return fd;
}

int Bridge::open_tx(const std::string &addr, Tx *tx, std::string *err)
{
    char e[256];
    tx->fd = ssl_udp_open_tx(addr.c_str(), o_.cfg.multicast_ttl, &tx->dst, e, sizeof e);
    if (tx->fd < 0) {
        *err = e;
        return -1;
    }
    return 0;
}

/* The replies of an SSL simulator come back to our sender sockets. */
static int watch_replies(int epfd, int fd, uint32_t tag)
{
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.u32 = tag;
    return epoll_ctl(epfd, EPOLL_CTL_ADD, fd, &ev);
}

int Bridge::open(std::string *err)
{
    epfd_ = epoll_create1(EPOLL_CLOEXEC);
    if (epfd_ < 0) {
        *err = "epoll_create1 failed";
        return -1;
    }
    const BridgeConfig &c = o_.cfg;
    auto host_port = [](const std::string &host, int port) { return host + ":" + std::to_string(port); };
    if (o_.vision_out && open_tx(c.vision_address, &vision_tx_, err))
        return -1;
    if (o_.tracked_out && open_tx(c.tracked_address, &tracked_tx_, err))
        return -1;
    if (o_.referee_out && open_tx(c.referee_address, &referee_tx_, err))
        return -1;
    if (o_.commands_out) {
        if (open_tx(host_port(c.sim_host, c.blue_port), &blue_tx_, err) ||
            open_tx(host_port(c.sim_host, c.yellow_port), &yellow_tx_, err))
            return -1;
    }
    if (o_.sim_control_out && open_tx(host_port(c.sim_host, c.sim_control_port), &control_tx_, err))
        return -1;
    for (Tx *t : {&blue_tx_, &yellow_tx_, &control_tx_}) {
        if (t->fd < 0)
            continue;
        rx_.push_back({t->fd, SIM_REPLY});
        if (watch_replies(epfd_, t->fd, (uint32_t)(rx_.size() - 1)) != 0) {
            *err = "epoll_ctl failed";
            return -1;
        }
    }
    if (o_.vision_in && add_rx(c.vision_address, VISION_IN, err) < 0)
        return -1;
    if (o_.referee_in && add_rx(c.referee_address, REFEREE_IN, err) < 0)
        return -1;
    if (o_.sim_in) {
        if (add_rx(host_port(c.sim_bind, c.sim_control_port), SIM_CONTROL_IN, err) < 0 ||
            add_rx(host_port(c.sim_bind, c.blue_port), BLUE_IN, err) < 0 ||
            add_rx(host_port(c.sim_bind, c.yellow_port), YELLOW_IN, err) < 0)
            return -1;
    }
    /* The harness checks every message and counts seq gaps per sender. */
    if ((o_.vision_out && subscribe<&Bridge::on_detections>("DETECTIONS", XB_MSG(detections_t))) ||
        ((o_.tracked_out || o_.sim_in) && subscribe<&Bridge::on_objects>("OBJECTS", XB_MSG(objects_t))) ||
        (o_.referee_out && subscribe<&Bridge::on_referee>("REFEREE", XB_MSG(referee_t))) ||
        (o_.commands_out && subscribe<&Bridge::on_commands>("COMMANDS_(YELLOW|BLUE)", XB_MSG(robot_cmd_t))) ||
        (o_.sim_control_out && subscribe<&Bridge::on_sim_control>("SIM_CONTROL", XB_MSG(sim_control_t)))) {
        *err = "cannot subscribe";
        return -1;
    }
    return 0;
}

void Bridge::bad(const Problems &pr, int64_t before)
{
    int64_t k = pr.count - before;
    if (k <= 0)
        return;
    n_.bad += k;
    /* One report per message, however many of its entries were bad. */
    xb_proc_bad_input(proc_, "%s", pr.last.c_str());
    proc_->bad_input += k - 1;
}

void Bridge::send(const Tx &tx, const std::string &bytes)
{
    if (ssl_udp_send(tx.fd, &tx.dst, bytes.data(), bytes.size()) != 0) {
        xb_proc_bad_input(proc_, "cannot send %zu bytes to %s:%d", bytes.size(), inet_ntoa(tx.dst.sin_addr),
                          ntohs(tx.dst.sin_port));
        return;
    }
    n_.packets_out++;
    proc_->messages_out++;
}

void Bridge::drain()
{
    epoll_event evs[16];
    int n = epoll_wait(epfd_, evs, 16, 0);
    static thread_local uint8_t buf[kMaxPacket + 1];
    for (int i = 0; i < n; i++) {
        const Sock &s = rx_[evs[i].data.u32];
        for (int k = 0; k < 1000; k++) { /* bounded: LCM gets its turn under a flood */
            int truncated = 0;
            sockaddr_in from{};
            long len = ssl_udp_recv(s.fd, buf, sizeof buf, &truncated, &from);
            if (len == SSL_UDP_NONE || len == SSL_UDP_ERROR)
                break;
            n_.packets_in++;
            proc_->messages_in++;
            proc_->window_in++;
            if (truncated) {
                n_.bad++;
                xb_proc_bad_input(proc_, "datagram longer than %zu bytes dropped", kMaxPacket);
                continue;
            }
            on_packet(s, buf, (size_t)len, from);
        }
    }
}

void Bridge::on_packet(const Sock &s, const uint8_t *data, size_t len, const sockaddr_in &from)
{
    switch (s.kind) {
    case VISION_IN: vision_packet(data, len); break;
    case REFEREE_IN: referee_packet(data, len); break;
    case SIM_CONTROL_IN: sim_control_packet(s.fd, data, len, from); break;
    case BLUE_IN: robot_control_packet(s.fd, kBlue, data, len, from); break;
    case YELLOW_IN: robot_control_packet(s.fd, kYellow, data, len, from); break;
    case SIM_REPLY: reply_packet(data, len); break;
    }
}

void Bridge::vision_packet(const uint8_t *data, size_t len)
{
    int64_t before = pr_.count;
    VisionDecoded v;
    if (decode_vision(data, len, o_.vision, now(), seq_["DETECTIONS"], &v, &pr_)) {
        if (v.has_detections) {
            lcm_->publish("DETECTIONS", &v.detections);
            seq_["DETECTIONS"]++;
            proc_->messages_out++;
        }
        if (v.has_geometry && n_.geometry_in++ == 0)
            fprintf(stderr, "%s: SSL geometry: %.2f x %.2f m field, %d camera(s)\n", proc_->name, v.field.length,
                    v.field.width, v.cameras);
    }
    bad(pr_, before);
}

void Bridge::referee_packet(const uint8_t *data, size_t len)
{
    int64_t before = pr_.count;
    xb::referee_t r;
    if (decode_referee(data, len, seq_["REFEREE"], &r, &pr_)) {
        lcm_->publish("REFEREE", &r);
        seq_["REFEREE"]++;
        proc_->messages_out++;
    }
    bad(pr_, before);
}

static void reply(int fd, const sockaddr_in &to, const google::protobuf::MessageLite &m)
{
    std::string bytes = m.SerializeAsString();
    (void)ssl_udp_send(fd, &to, bytes.data(), bytes.size());
}

void Bridge::sim_control_packet(int fd, const uint8_t *data, size_t len, const sockaddr_in &from)
{
    int64_t before = pr_.count;
    ssl::SimulatorCommand cmd;
    ssl::SimulatorResponse resp;
    if (!parse_packet(data, len, &cmd, "simulator command", &pr_)) {
        ssl::SimulatorError *e = resp.add_errors();
        e->set_code("INVALID_MESSAGE");
        e->set_message(pr_.last);
    } else {
        xb::sim_control_t sc;
        if (ssl_to_sim_control(cmd, now(), seq_["SIM_CONTROL"], &sc, &resp, &pr_)) {
            lcm_->publish("SIM_CONTROL", &sc);
            seq_["SIM_CONTROL"]++;
            proc_->messages_out++;
        }
    }
    reply(fd, from, resp);
    bad(pr_, before);
}

void Bridge::robot_control_packet(int fd, int team, const uint8_t *data, size_t len, const sockaddr_in &from)
{
    int64_t before = pr_.count;
    const std::string chan = team == kBlue ? "COMMANDS_BLUE" : "COMMANDS_YELLOW";
    ssl::RobotControl rc;
    ssl::RobotControlResponse resp;
    if (!parse_packet(data, len, &rc, "robot control", &pr_)) {
        ssl::SimulatorError *e = resp.add_errors();
        e->set_code("INVALID_MESSAGE");
        e->set_message(pr_.last);
    } else {
        auto pose = [this](int t, int id, double *phi) {
            auto it = phi_.find(t * 16 + id);
            if (it == phi_.end())
                return false;
            *phi = it->second;
            return true;
        };
        xb::robot_cmd_t cmd;
        if (ssl_to_commands(rc, team, o_.sim, pose, now(), seq_[chan], &cmd, &resp, &pr_)) {
            lcm_->publish(chan, &cmd);
            seq_[chan]++;
            proc_->messages_out++;
        }
        for (const xb::robot_command_t &c : cmd.commands)
            resp.add_feedback()->set_id((uint32_t)c.id);
    }
    reply(fd, from, resp);
    bad(pr_, before);
}

void Bridge::reply_packet(const uint8_t *data, size_t len)
{
    /* A response of the SSL simulator we command: its errors are its
     * refusals of our commands, reported, not counted as bad input. */
    n_.responses_in++;
    ssl::RobotControlResponse r;
    Problems pr;
    if (!parse_packet(data, len, &r, "simulator response", &pr)) {
        n_.bad++;
        xb_proc_bad_input(proc_, "%s", pr.last.c_str());
        return;
    }
    for (const ssl::SimulatorError &e : r.errors()) {
        if (n_.peer_errors++ < 10)
            fprintf(stderr, "%s: SSL simulator: %s %s\n", proc_->name, e.code().c_str(), e.message().c_str());
        snprintf(proc_->last_error, sizeof proc_->last_error, "SSL simulator: %s", e.code().c_str());
    }
}

template <void (Bridge::*M)(const void *, int, const std::string &)>
int Bridge::subscribe(const char *channel, const xb_msg_type_t *type)
{
    auto on = [](void *ctx, const char *chan, const void *data, int len, int64_t) {
        (static_cast<Bridge *>(ctx)->*M)(data, len, chan);
    };
    return xb_proc_subscribe_raw(proc_, channel, type, on, this);
}

template <typename T>
static bool decode_in(xb_proc_t *p, const void *data, int len, const std::string &chan, T *msg)
{
    std::string why;
    if (!lcm_decode(data, len, msg, &why)) {
        xb_proc_bad_input(p, "%s: %s", chan.c_str(), why.c_str());
        return false;
    }
    return true;
}

void Bridge::on_detections(const void *data, int len, const std::string &chan)
{
    xb::detections_t d;
    if (!decode_in(proc_, data, len, chan, &d))
        return;
    /* The harness checked utime against the clock; the capture time goes out as
     * t_capture and must be as close, or SSL receivers take a frame a day ahead as newest. */
    int64_t lag = d.utime - d.frame_utime;
    if (proc_->max_skew_us > 0 && (lag > proc_->max_skew_us || lag < -proc_->max_skew_us)) {
        xb_proc_bad_input(proc_, "%s: frame_utime %.3f s from utime (limit %.3f s)", chan.c_str(), (double)lag * 1e-6,
                          (double)proc_->max_skew_us * 1e-6);
        return;
    }
    int64_t before = pr_.count;
    if (frames_out_++ % o_.cfg.geometry_every == 0)
        send(vision_tx_, encode_geometry(o_.field, o_.robot_radius, o_.cameras));
    send(vision_tx_, encode_detections(d, o_.vision, &pr_));
    bad(pr_, before);
}

void Bridge::on_objects(const void *data, int len, const std::string &chan)
{
    xb::objects_t o;
    if (!decode_in(proc_, data, len, chan, &o))
        return;
    for (const xb::robot_state_t &r : o.robots)
        if (valid_team(r.team) && valid_id(r.id) && std::isfinite(r.phi))
            phi_[r.team * 16 + r.id] = r.phi;
    if (!o_.tracked_out)
        return;
    int64_t before = pr_.count;
    send(tracked_tx_, encode_objects(o, o_.tracked, &pr_));
    bad(pr_, before);
}

void Bridge::on_referee(const void *data, int len, const std::string &chan)
{
    xb::referee_t r;
    if (!decode_in(proc_, data, len, chan, &r))
        return;
    int64_t before = pr_.count;
    send(referee_tx_, encode_referee(r, o_.referee, &pr_));
    bad(pr_, before);
}

void Bridge::on_commands(const void *data, int len, const std::string &chan)
{
    xb::robot_cmd_t c;
    if (!decode_in(proc_, data, len, chan, &c))
        return;
    /* Our own translation of an SSL AI's commands must not loop back out. */
    if (c.source == o_.sim.source)
        return;
    int64_t before = pr_.count;
    ssl::RobotControl rc;
    commands_to_ssl(c, o_.sim, &rc, &pr_);
    send(chan == "COMMANDS_BLUE" ? blue_tx_ : yellow_tx_, rc.SerializeAsString());
    bad(pr_, before);
}

void Bridge::on_sim_control(const void *data, int len, const std::string &chan)
{
    xb::sim_control_t c;
    if (!decode_in(proc_, data, len, chan, &c))
        return;
    int64_t before = pr_.count;
    ssl::SimulatorCommand cmd;
    sim_control_to_ssl(c, &cmd, &pr_);
    send(control_tx_, cmd.SerializeAsString());
    bad(pr_, before);
}

} // namespace sslb
