/* Benchmark: the time to build one push cycle for 16 robots (commands in,
 * framed bytes out, radio_core) and to write it to a tty (a pty), against
 * two baselines measured in the same run: the bare codec (xb_encode +
 * xb_frame_packet of the same messages) and a memcpy of the same bytes.
 * Also prints the line time of the cycle at common modem baud rates (§4.1:
 * the thesis pushes the whole team in about 3 ms). */
#include <pty.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "radio_core.h"
#include "radio_test_util.h"
#include "radio_tty.h"

#define ROBOTS 16
#define ITER 20000

static double mono_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void setup_core(radio_core_t *core, radio_config_t *cfg, xb_robot_cmd_t *m, xb_robot_command_t *c)
{
    char err[256];
    radio_config_defaults(cfg);
    radio_config_add_owner(cfg, "COMMANDS_YELLOW", 0, 0xFFFF, err, sizeof err);
    radio_core_init(core, cfg, NULL, NULL);
    rt_cmd_init(m, c, ROBOTS, 0, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    for (int i = 0; i < ROBOTS; i++) {
        c[i].vx = 0.1 * i;
        c[i].omega = -0.5;
    }
    /* Warm up: the first cycle carries every robot's AUX; acknowledge them. */
    static uint8_t buf[RADIO_CYCLE_MAX_BYTES];
    radio_core_commands(core, "COMMANDS_YELLOW", m, 0);
    radio_core_cycle(core, 1000, buf);
    for (int i = 0; i < ROBOTS; i++) {
        xb_msg_t a = rt_reply_msg(XB_CMD_ACK, (uint8_t)i);
        a.u.ack.cmd = XB_CMD_AUX;
        a.u.ack.accepted = 1;
        xb_packet_t p[XB_MAX_PARTS];
        uint8_t f[XB_FRAME_LEN];
        xb_encode(&a, 0, p);
        xb_frame_packet(&p[0], f);
        xb_robot_status_t st;
        radio_core_rx(core, f, sizeof f, 2000, &st, 1);
    }
}

int main(void)
{
    static radio_config_t cfg;
    static radio_core_t core;
    static uint8_t buf[RADIO_CYCLE_MAX_BYTES], copy[RADIO_CYCLE_MAX_BYTES];
    xb_robot_cmd_t m;
    xb_robot_command_t c[ROBOTS];
    setup_core(&core, &cfg, &m, c);

    size_t n = 0;
    double t0 = mono_s();
    for (int k = 0; k < ITER; k++) {
        int64_t now = 20000LL * (k + 1);
        radio_core_commands(&core, "COMMANDS_YELLOW", &m, now);
        n = radio_core_cycle(&core, now + 1000, buf);
    }
    double t_build = (mono_s() - t0) / ITER;

    /* Baseline 1: the bare codec for the same messages. */
    rt_decoded_t *dec = malloc(sizeof *dec);
    rt_decode(buf, n, dec);
    t0 = mono_s();
    for (int k = 0; k < ITER; k++)
        for (int i = 0; i < dec->n; i++) {
            xb_packet_t p[XB_MAX_PARTS];
            xb_encode(&dec->msg[i], 0, p);
            xb_frame_packet(&p[0], copy + (size_t)i * XB_FRAME_LEN);
        }
    double t_codec = (mono_s() - t0) / ITER;

    /* Baseline 2: memcpy of the same bytes. */
    t0 = mono_s();
    for (int k = 0; k < ITER; k++) {
        memcpy(copy, buf, n);
        __asm__ volatile("" : : "r"(copy) : "memory");
    }
    double t_memcpy = (mono_s() - t0) / ITER;

    /* The write: one cycle onto a pty (the kernel tty path a USB modem also takes). */
    int master, slave;
    double t_write = -1;
    if (openpty(&master, &slave, NULL, NULL, NULL) == 0) {
        char path[64], err[256];
        snprintf(path, sizeof path, "/proc/self/fd/%d", slave);
        int fd = radio_tty_open(path, 115200, err, sizeof err);
        double sum = 0;
        for (int k = 0; fd >= 0 && k < ITER / 10; k++) {
            double a = mono_s();
            radio_fd_write(fd, buf, n, 20);
            sum += mono_s() - a;
            ssize_t got = 0;
            while (got < (ssize_t)n) {
                ssize_t r = read(master, copy, sizeof copy);
                if (r <= 0)
                    break;
                got += r;
            }
        }
        t_write = fd >= 0 ? sum / (ITER / 10) : -1;
    }

    printf("cycle of %d robots: %zu bytes (%zu packets: motion + status poll)\n", ROBOTS, n, n / XB_FRAME_LEN);
    printf("build (radio_core_commands + radio_core_cycle): %8.2f us\n", (t_build) * 1e6);
    printf("write to a pty (radio_fd_write):                %8.2f us\n", t_write * 1e6);
    printf("build + write:                                  %8.2f us\n", (t_build + t_write) * 1e6);
    printf("baseline: bare codec of the same messages:      %8.2f us\n", t_codec * 1e6);
    printf("baseline: memcpy of the same bytes:             %8.3f us\n", t_memcpy * 1e6);
    static const int bauds[] = {38400, 115200, 230400, 500000, 1000000};
    for (size_t i = 0; i < sizeof bauds / sizeof bauds[0]; i++)
        printf("line time at %7d baud: %6.2f ms\n", bauds[i], radio_airtime(n, bauds[i]) * 1e3);
    printf("3 ms for the whole team needs >= %.0f baud\n", (double)n * 10.0 / 0.003);
    free(dec);
    return 0;
}
