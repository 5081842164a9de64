#include "sim_control.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace sim {

namespace {

bool finite_all(std::initializer_list<double> v)
{
    for (double x : v)
        if (!std::isfinite(x))
            return false;
    return true;
}

std::string fmt(const char *f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char *f, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, f);
    vsnprintf(buf, sizeof buf, f, ap);
    va_end(ap);
    return buf;
}

// Half extents of the carpet inside the boundary wall.
void carpet(const xb_field_params_t &f, double *hx, double *hy)
{
    *hx = f.length / 2 + f.boundary;
    *hy = f.width / 2 + f.boundary;
}

int find_robot(const World &w, int team, int id)
{
    for (int i = 0; i < w.num_robots(); i++)
        if (w.robot(i).team == team && w.robot(i).id == id)
            return i;
    return -1;
}

}  // namespace

void place_robot(SimRobot &r, double x, double y, double phi, double vx, double vy, double omega)
{
    RobotState &s = r.state;
    const Eigen::Rotation2Dd R(phi);
    const Vec2 arm = R * r.model.cog;
    s.phi = phi;
    s.cog_pos = Vec2(x, y) + arm;
    s.cog_vel = Vec2(vx, vy) + omega * Vec2(-arm.y(), arm.x());
    s.omega = omega;
    s.v_r = ground_speeds(r.model, s);
    s.slip.setZero();
    s.last_dz.setZero();  // the next step's Newton starts cold, as for a robot just added
}

void place_ball(World &w, double x, double y, double vx, double vy)
{
    BallState &b = w.ball();
    b.pos = Vec2(x, y);
    b.vel = Vec2(vx, vy);
    b.roll_vel = b.vel;
    b.held = false;
}

int apply_sim_control(World &w, const xb_sim_control_t &m, std::vector<std::string> *problems)
{
    double hx, hy;
    carpet(w.field(), &hx, &hy);
    int applied = 0;
    if (m.num_robots < 0 || (m.num_robots > 0 && !m.robots)) {
        problems->push_back(fmt("SIM_CONTROL: robot count %d", (int)m.num_robots));
        return 0;
    }
    for (int k = 0; k < m.num_robots; k++) {
        const xb_sim_robot_t &e = m.robots[k];
        const int i = find_robot(w, e.team, e.id);
        if (i < 0) {
            problems->push_back(fmt("SIM_CONTROL: no robot team %d id %d in the simulation", e.team, e.id));
            continue;
        }
        SimRobot &r = w.robot(i);
        const double rad = r.model.p.radius;
        if (!finite_all({e.x, e.y, e.phi, e.vx, e.vy, e.omega})) {
            problems->push_back(fmt("SIM_CONTROL: team %d id %d: a pose or velocity value is not finite", e.team, e.id));
            continue;
        }
        if (std::fabs(e.x) > hx - rad || std::fabs(e.y) > hy - rad) {
            problems->push_back(fmt("SIM_CONTROL: team %d id %d: (%.3f, %.3f) outside the walls", e.team, e.id, e.x, e.y));
            continue;
        }
        if (std::hypot(e.vx, e.vy) > kMaxPlaceSpeed || std::fabs(e.omega) > kMaxPlaceOmega) {
            problems->push_back(fmt("SIM_CONTROL: team %d id %d: speed %.1f m/s or %.1f rad/s beyond the limits",
                                    e.team, e.id, std::hypot(e.vx, e.vy), e.omega));
            continue;
        }
        place_robot(r, e.x, e.y, e.phi, e.vx, e.vy, e.omega);
        applied++;
    }
    if (m.ball_valid) {
        const double br = w.params().ball.radius;
        if (!finite_all({m.ball_x, m.ball_y, m.ball_z, m.ball_vx, m.ball_vy}))
            problems->push_back("SIM_CONTROL: a ball value is not finite");
        else if (std::fabs(m.ball_x) > hx - br || std::fabs(m.ball_y) > hy - br)
            problems->push_back(fmt("SIM_CONTROL: ball (%.3f, %.3f) outside the walls", m.ball_x, m.ball_y));
        else if (std::hypot(m.ball_vx, m.ball_vy) > kMaxPlaceSpeed)
            problems->push_back(fmt("SIM_CONTROL: ball speed %.1f m/s beyond the limit", std::hypot(m.ball_vx, m.ball_vy)));
        else {
            place_ball(w, m.ball_x, m.ball_y, m.ball_vx, m.ball_vy);
            applied++;
        }
    }
    if (applied)
        w.contacts().reset_touching();
    return applied;
}

}  // namespace sim
