/* The robot's limits on what an agent may ask (config/robot-lukas.cfg, the
 * one place for the numbers): commands beyond them are clamped, not sent as
 * asked — an OBJECTS pose of 1e300 m must not become "full speed".  Wire
 * ranges are checked after this by radio_map (refused, never clipped).
 * Pure functions, C11. */
#ifndef RADIO_LIMITS_H
#define RADIO_LIMITS_H
#include "xb_params.h"
#include "xb_robot_command_t.h"

typedef struct {
    double voltage;     /* V, |wheel| at LEVEL_VOLTAGE: the drive battery */
    double wheel_speed; /* rad/s, |wheel| at LEVEL_WHEEL_SPEED: the motors' no-load speed */
    double speed;       /* m/s, |(vx, vy)| and track element speed: control.max_speed */
    double omega;       /* rad/s, |omega|: max_speed at the outermost wheel */
    double distance;    /* m, |(dx, dy)| at LEVEL_LOCAL_POSITION: across the largest field */
    double kick_speed;  /* m/s: kicker.ball_speed_max */
} radio_limits_t;

/* 0 everywhere: nothing clamped (no robot file loaded). */
void radio_limits_none(radio_limits_t *l);
void radio_limits_from_robot(const xb_robot_params_t *p, radio_limits_t *l);

/* A value no robot could be meant to take (xb_sane.h: 15 m/s, 100 rad/s,
 * 10 m, 1000 V or rad/s at a wheel): the command is refused and counted,
 * not clamped.  The field's name, or NULL when every value is plausible. */
const char *radio_limits_absurd(const xb_robot_command_t *c);

/* Clamps the values c's level uses; returns how many were changed. */
int radio_limits_clamp(const radio_limits_t *l, xb_robot_command_t *c);
#endif
