/* libFuzzer target of everything the viewer reads: the first byte chooses
 * what the rest is.  0: a whole LCM log file (indexed, then played through the
 * world model); otherwise one message on one of the viewer's channels, given
 * to World::apply (checked decoding and value checks). */
#include <cstddef>
#include <cstdint>
#include <sys/mman.h>
#include <unistd.h>

#include "../log_player.hpp"
#include "../world.hpp"

static const char *kChannels[] = {"OBJECTS", "DETECTIONS", "SIM_TRUTH", "PATHS", "SEGMENTS", "FRAME",
                                  "REFEREE", "PROC_STATUS", "STATUS", "FORMATION_YELLOW", "ACTION_STATE_BLUE",
                                  "REGIE_STATE_YELLOW", "COMMANDS_BLUE"};

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    viewer::World world;
    if (data[0] == 0) {
        int fd = memfd_create("log", 0);
        if (fd < 0)
            return 0;
        if (write(fd, data + 1, size - 1) == (ssize_t)(size - 1)) {
            viewer::LogIndex log;
            std::string err;
            if (log.open("/proc/self/fd/" + std::to_string(fd), &err) == 0) {
                viewer::LogPlayer p(log, world);
                p.seek(log.end_utime());
                p.seek(log.start_utime());
                p.advance_to(log.end_utime());
            }
        }
        close(fd);
        return 0;
    }
    const char *ch = kChannels[data[0] % (sizeof kChannels / sizeof *kChannels)];
    world.apply(ch, data + 1, size - 1, 1000000);
    return 0;
}
