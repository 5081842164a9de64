#include "ball.h"

#include <cmath>

namespace sim {

namespace {
constexpr double kGravity = 9.81;
// Spin-up per unit of linear slow-down for a solid sphere: m r^2 / I.
constexpr double kSpinRatio = 2.5;
}  // namespace

void ball_step(const BallParams &p, BallState &b, double dt)
{
    if (b.held)
        return;
    const Eigen::Vector2d v0 = b.vel;
    const Eigen::Vector2d w = b.vel - b.roll_vel;
    const double slip = w.norm(), dv = p.mu_slide * kGravity * dt;
    if (slip > 0 && slip > (1 + kSpinRatio) * dv) {
        const Eigen::Vector2d n = w / slip;
        b.vel -= dv * n;
        b.roll_vel += kSpinRatio * dv * n;
    } else {
        // Slip ends within this step: what is left of it goes into rolling.
        if (slip > 0) {
            const Eigen::Vector2d x = w / (1 + kSpinRatio);
            b.vel -= x;
            b.roll_vel = b.vel;
        }
        const double speed = b.vel.norm(), dr = p.mu_roll * kGravity * dt;
        b.vel = speed > dr ? Eigen::Vector2d(b.vel * (1 - dr / speed)) : Eigen::Vector2d::Zero();
        b.roll_vel = b.vel;
    }
    b.pos += 0.5 * dt * (v0 + b.vel);
}

double ball_stop_distance(const BallParams &p, double v0)
{
    const double v1 = v0 / (1 + kSpinRatio) * kSpinRatio;  // 5/7 v0 when rolling starts
    const double slide = (v0 * v0 - v1 * v1) / (2 * p.mu_slide * kGravity);
    return slide + v1 * v1 / (2 * p.mu_roll * kGravity);
}

}  // namespace sim
