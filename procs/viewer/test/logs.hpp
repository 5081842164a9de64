/* Test logs made with lcm/eventlog.h: encoded messages written as lcm-logger
 * writes them, so the viewer's reader meets the real format. */
#ifndef VIEWER_TEST_LOGS_HPP
#define VIEWER_TEST_LOGS_HPP
#include <cstdint>
#include <string>
#include <vector>

#include <lcm/eventlog.h>

#include "xb/objects_t.hpp"

namespace viewer_test {

class LogWriter {
  public:
    explicit LogWriter(const std::string &path);
    ~LogWriter();
    template <class T> void write(const std::string &channel, const T &msg, int64_t utime)
    {
        std::vector<uint8_t> buf(msg.getEncodedSize());
        msg.encode(buf.data(), 0, (int)buf.size());
        write_raw(channel, buf, utime);
    }
    void write_raw(const std::string &channel, const std::vector<uint8_t> &data, int64_t utime);

  private:
    lcm_eventlog_t *log_;
};

/* n robots (team = i % 2, id = i / 2) on a circle, moving; the ball at the centre. */
xb::objects_t objects_at(int n, int64_t utime, int64_t seq);

} // namespace viewer_test
#endif
