/* libFuzzer target: any bytes as a COMMANDS message on one of the owned
 * channels, through the checked decoder with finite values (as the harness
 * hands them over) into the radio's command side — ownership, absurd values,
 * clamping to the robot's limits, wire ranges — with push cycles after each.
 * The radio's shipped test configuration and robot file are loaded.  Every
 * cycle must still be whole, valid frames; no crash, no sanitizer report. */
#include <stdint.h>

#include "radio_core.h"
#include "fuzz_records.h"
#include "xb_msg_types.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static radio_config_t cfg;
    static radio_core_t core;
    static uint8_t cycle[RADIO_CYCLE_MAX_BYTES];
    static int loaded;
    if (!loaded++) {
        char err[512];
        must(radio_config_load(XB_SOURCE_CONFIG_DIR "/radio-test.cfg", &cfg, err, sizeof err) == 0);
    }
    radio_core_init(&core, &cfg, NULL, NULL);
    static const char *const channels[] = {"COMMANDS_YELLOW", "COMMANDS_YELLOW_B", "COMMANDS_BLUE", "COMMANDS_RED"};
    int64_t now = 1000000;
    /* records: channel byte, then a message record (fuzz_records.h) */
    xb_robot_cmd_t m;
    size_t at = 0;
    for (; at < size; now += 20000) {
        const char *ch = channels[data[at++] % 4];
        int got = fuzz_next_msg(&xb_msg_robot_cmd_t, data, size, &at, &m);
        if (got < 0)
            break;
        if (got == 0) {
            int refused = radio_core_commands(&core, ch, &m, now);
            must(refused >= 0 && refused <= m.num_commands);
            xb_msg_free(&xb_msg_robot_cmd_t, &m);
        }
        size_t k = radio_core_cycle(&core, now + 1000, cycle);
        must(k % XB_FRAME_LEN == 0 && k <= sizeof cycle);
        for (size_t i = 0; i < k; i += XB_FRAME_LEN) {
            xb_packet_t p;
            must(cycle[i] == XB_SYNC && xb_packet_unpack(cycle + i + 1, &p) == XB_OK);
        }
    }
    return 0;
}
