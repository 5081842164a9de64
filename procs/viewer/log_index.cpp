/* LCM log index (log_index.hpp).  The lcm-logger event layout, big endian:
 * sync 0xEDA1DA01 (4), event number (8), timestamp us (8), channel length (4),
 * data length (4), channel bytes, data bytes. */
#include "log_index.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "decode.hpp"
#include "names.hpp"
#include "xb/proc_status_t.hpp"
#include "xb/referee_t.hpp"

namespace viewer {

namespace {

constexpr uint32_t kSync = 0xEDA1DA01u;
constexpr int kHeader = 28;
constexpr size_t kChunk = 4 << 20;
/* An event number jump beyond this is not a count of lost events but garbage. */
constexpr int64_t kMaxPlausibleLoss = 1 << 24;

uint32_t be32(const uint8_t *p) { return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]; }
int64_t be64(const uint8_t *p) { return (int64_t)((uint64_t)be32(p) << 32 | be32(p + 4)); }

} // namespace

/* Sequential pread through a chunk buffer; get() returns nullptr past the end. */
class LogIndex::Reader {
  public:
    Reader(int fd, int64_t size) : fd_(fd), size_(size), buf_(kChunk) {}
    const uint8_t *get(int64_t off, size_t n)
    {
        if (off < 0 || n > kChunk || off + (int64_t)n > size_)
            return nullptr;
        if (off < start_ || off + (int64_t)n > start_ + (int64_t)have_) {
            ssize_t r = pread(fd_, buf_.data(), kChunk, off);
            start_ = off;
            have_ = r > 0 ? (size_t)r : 0;
            if (have_ < n)
                return nullptr;
        }
        return buf_.data() + (off - start_);
    }
    int64_t size() const { return size_; }

  private:
    int fd_;
    int64_t size_, start_ = 0;
    std::vector<uint8_t> buf_;
    size_t have_ = 0;
};

LogIndex::~LogIndex()
{
    if (fd_ >= 0)
        close(fd_);
}

int LogIndex::open(const std::string &path, std::string *err)
{
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st;
    if (fd_ < 0 || fstat(fd_, &st) != 0) {
        *err = path + ": " + strerror(errno);
        return -1;
    }
    if (!S_ISREG(st.st_mode)) {
        *err = path + ": not a regular file";
        return -1;
    }
    file_size_ = st.st_size;
    Reader r(fd_, file_size_);
    scan(r);
    if (events_.empty()) {
        *err = path + ": no LCM log events in " + std::to_string(file_size_) + " bytes";
        return -1;
    }
    return 0;
}

uint16_t LogIndex::intern(const std::string &name)
{
    for (size_t i = 0; i < channels_.size(); i++)
        if (channels_[i] == name)
            return (uint16_t)i;
    channels_.push_back(name);
    by_channel_.emplace_back();
    return (uint16_t)(channels_.size() - 1);
}

void LogIndex::scan(Reader &r)
{
    const int64_t size = r.size();
    int64_t off = 0, last_num = -1, last_t = INT64_MIN;
    bool resyncing = false;
    std::string name;
    std::vector<uint8_t> data;
    while (off + kHeader <= size) {
        const uint8_t *h = r.get(off, kHeader);
        if (!h)
            break;
        uint32_t chlen = be32(h + 20), dlen = be32(h + 24);
        bool header_ok = be32(h) == kSync && chlen >= 1 && chlen <= (uint32_t)kMaxChannel;
        const uint8_t *ch = header_ok ? r.get(off + kHeader, chlen) : nullptr;
        if (ch)
            for (uint32_t i = 0; i < chlen; i++)
                if (ch[i] < 0x21 || ch[i] > 0x7e)
                    header_ok = false;
        if (!ch)
            header_ok = false;
        /* Data running past the end is a corrupt length or a cut log: resync either way;
         * finding no header up to the end means the log was cut. */
        int64_t end = off + kHeader + chlen + (int64_t)dlen;
        if (!header_ok || end > size) {
            resyncing = true;
            off++;
            skipped_bytes_++;
            continue;
        }
        int64_t num = be64(h + 4), t = be64(h + 12);
        if (resyncing) {
            int64_t lost = num - last_num - 1;
            lost_events_ += (last_num >= 0 && lost > 0 && lost < kMaxPlausibleLoss) ? lost : 1;
            marks_.push_back({LogMark::CORRUPT, std::max(t, last_t), "log corrupt: resynchronised"});
            resyncs_++;
            resyncing = false;
        } else if (last_num >= 0 && num > last_num + 1 && num - last_num < kMaxPlausibleLoss) {
            lost_events_ += num - last_num - 1; /* the logger dropped events */
        }
        last_num = num;
        last_t = std::max(t, last_t);
        name.assign((const char *)ch, chlen);
        uint16_t c = intern(name);
        by_channel_[c].push_back((uint32_t)events_.size());
        events_.push_back({last_t, off + kHeader + chlen, dlen, c});
        if (name == "REFEREE" || name == "PROC_STATUS") {
            const uint8_t *d = r.get(off + kHeader + chlen, dlen);
            if (d) {
                data.assign(d, d + dlen);
                mark_from(name, data, last_t);
            }
        }
        off = end;
    }
    if (resyncing || off < size) { /* corrupt or cut short up to the end */
        truncated_ = true;
        lost_events_++;
        skipped_bytes_ += size - off;
    }
}

void LogIndex::mark_from(const std::string &channel, const std::vector<uint8_t> &data, int64_t t)
{
    std::string why;
    if (channel == "REFEREE") {
        xb::referee_t m;
        if (!decode(data.data(), data.size(), &m, &why))
            return;
        int32_t score[2] = {m.yellow.score, m.blue.score};
        for (int k = 0; k < 2; k++)
            if (score_[k] >= 0 && score[k] > score_[k])
                marks_.push_back({LogMark::GOAL, t,
                                  std::string("goal ") + (k ? "BLUE " : "YELLOW ") + std::to_string(score[0]) + ":" +
                                      std::to_string(score[1])});
        score_[0] = score[0];
        score_[1] = score[1];
        if (m.command_counter != ref_counter_) {
            if (ref_counter_ >= 0)
                marks_.push_back({LogMark::REFEREE, t,
                                  "referee " + referee_command_name(m.command) + (m.reason.empty() ? "" : ": " + m.reason)});
            ref_counter_ = m.command_counter;
        }
    } else {
        xb::proc_status_t m;
        if (!decode(data.data(), data.size(), &m, &why))
            return;
        auto it = std::find_if(bad_seen_.begin(), bad_seen_.end(), [&](const auto &e) { return e.first == m.name; });
        if (it == bad_seen_.end()) {
            bad_seen_.emplace_back(m.name, m.bad_input);
            if (m.bad_input > 0)
                marks_.push_back({LogMark::BAD_INPUT, t, "bad input " + m.name + ": " + m.last_error});
        } else if (m.bad_input > it->second) {
            marks_.push_back({LogMark::BAD_INPUT, t,
                              "bad input " + m.name + " +" + std::to_string(m.bad_input - it->second) + ": " + m.last_error});
            it->second = m.bad_input;
        } else {
            it->second = m.bad_input;
        }
    }
}

int LogIndex::channel_id(const std::string &name) const
{
    for (size_t i = 0; i < channels_.size(); i++)
        if (channels_[i] == name)
            return (int)i;
    return -1;
}

bool LogIndex::read(size_t i, std::vector<uint8_t> *buf) const
{
    buf->clear();
    if (i >= events_.size())
        return false;
    const LogEvent &e = events_[i];
    buf->resize(e.len);
    ssize_t n = e.len ? pread(fd_, buf->data(), e.len, e.offset) : 0;
    if (n != (ssize_t)e.len) {
        buf->clear();
        return false;
    }
    return true;
}

size_t LogIndex::lower_bound(int64_t t) const
{
    return std::lower_bound(events_.begin(), events_.end(), t, [](const LogEvent &e, int64_t v) { return e.utime < v; }) -
           events_.begin();
}

size_t LogIndex::upper_bound(int64_t t) const
{
    return std::upper_bound(events_.begin(), events_.end(), t, [](int64_t v, const LogEvent &e) { return v < e.utime; }) -
           events_.begin();
}

size_t LogIndex::last_before(int c, size_t i) const
{
    if (c < 0 || c >= (int)by_channel_.size())
        return npos;
    const auto &v = by_channel_[c];
    auto it = std::lower_bound(v.begin(), v.end(), (uint32_t)std::min(i, (size_t)UINT32_MAX));
    return it == v.begin() ? npos : *(it - 1);
}

size_t LogIndex::first_from(int c, size_t i) const
{
    if (c < 0 || c >= (int)by_channel_.size())
        return npos;
    const auto &v = by_channel_[c];
    auto it = std::lower_bound(v.begin(), v.end(), (uint32_t)std::min(i, (size_t)UINT32_MAX));
    return it == v.end() ? npos : *it;
}

} // namespace viewer
