/* libFuzzer target: arbitrary bytes from the line into the radio's reply
 * side (deframer, decoder, ACK matching, STATUS), with push cycles in
 * between.  Every STATUS must name a real robot, and every cycle must still
 * be whole, valid frames, whatever the robots (or the noise) sent. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "radio_core.h"

static void must(int ok)
{
    if (!ok)
        abort();
}

static void check_cycle(const uint8_t *buf, size_t n)
{
    must(n % XB_FRAME_LEN == 0);
    for (size_t i = 0; i < n; i += XB_FRAME_LEN) {
        xb_packet_t p;
        must(buf[i] == XB_SYNC && xb_packet_unpack(buf + i + 1, &p) == XB_OK);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static radio_config_t cfg;
    static radio_core_t core;
    static uint8_t buf[RADIO_CYCLE_MAX_BYTES];
    char err[128];
    radio_config_defaults(&cfg);
    radio_config_add_owner(&cfg, "COMMANDS_YELLOW", 0, 0x00FF, err, sizeof err);
    radio_core_init(&core, &cfg, NULL, NULL);
    xb_robot_command_t c[2] = {{.id = 1, .level = XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY, .vx = 0.5},
                               {.id = 2, .level = XB_ROBOT_COMMAND_T_LEVEL_LISSAJOUS,
                                .lissajous = {.period_x = 1, .period_y = 1, .end_x = 1, .end_y = 1}}};
    xb_robot_cmd_t m = {.team = 0, .source = (char *)"fuzz", .num_commands = 2, .commands = c};
    int64_t now = 1000000;
    for (size_t at = 0; at < size; at += 64, now += 20000) {
        radio_core_commands(&core, "COMMANDS_YELLOW", &m, now);
        size_t len = size - at < 64 ? size - at : 64;
        const uint8_t *line = data + at;
        uint8_t framed[XB_FRAME_LEN];
        if ((line[0] & 1) && len >= 11) {
            /* Give the CRC a pass: bytes 1..10 as a packet with a correct
             * checksum, so the decoder and the ACK/STATUS logic get explored. */
            xb_packet_t p = {.dst = line[1], .src = line[2], .cmd = line[3], .param = line[4]};
            memcpy(p.data, line + 5, XB_DATA_LEN);
            xb_frame_packet(&p, framed);
            line = framed;
            len = sizeof framed;
        }
        xb_robot_status_t st[8];
        int k = radio_core_rx(&core, line, len, now, st, 8);
        must(k >= 0 && k <= 8);
        for (int i = 0; i < k; i++)
            must(st[i].team >= 0 && st[i].team <= 1 && st[i].id >= 0 && st[i].id <= 15);
        check_cycle(buf, radio_core_cycle(&core, now + 1000, buf));
    }
    return 0;
}
