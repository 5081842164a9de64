/* How fast a path may run on this robot (§3.5.5: track fidelity first, even
 * if the motion is slower than asked).
 *
 * The acceleration the robot can transmit depends on its direction: every
 * wheel within mu f_Z with the load transfer of eq. 3.32 (rc_dyn_limit), and
 * the dynamics controller's max_accel.  A generator's path may use
 * RC_PATH_SHARE of that in every direction it needs; the rest stays for the
 * feedback and the forces the model does not know (roller friction). */
#ifndef RC_PATHSPEED_H
#define RC_PATHSPEED_H
#include "rc_lissajous.h"
#include "rc_params.h"

/* Share of the reachable acceleration a path may use (chosen). */
#define RC_PATH_SHARE 0.9f
/* Share of the weakest direction's reach for speeding up and slowing down
 * along the path at its start and end (chosen). */
#define RC_PATH_RAMP_SHARE 0.2f

/* Largest acceleration (m/s^2) the robot transmits from rest in the
 * direction of `acc` (robot frame, +x forward), at most max_accel. */
float rc_accel_reach(const rc_params_t *p, float ax, float ay);
/* Speed profile of a started Lissajous figure: the clock's bound (the
 * figure's acceleration sampled over one period, turned by the pirouette,
 * stays within RC_PATH_SHARE of the reach in its direction; speed within
 * max_speed, rotation within max_omega) and its ramp per tick. */
void rc_liss_speed(const rc_liss_t *g, const rc_params_t *p, float *sigma_max, float *ramp);
#endif
