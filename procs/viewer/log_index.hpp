/* Index of an LCM log file (the lcm-logger format of lcm/eventlog.h) for
 * instant seeking, built in one pass that trusts no length.
 * Contract: every event header is checked before it is used: sync word,
 * channel length 1..kMaxChannel of printable characters, data length that fits
 * in what remains of the file.  A bad header is skipped by resynchronising on
 * the next sync word that starts a valid header; the events lost there are
 * counted from the logger's event numbers.  A last event cut short (a log
 * still being written, a truncated copy) ends the index.  Events keep file
 * order; their times are made non-decreasing (a clock step back keeps the
 * previous time) so a binary search finds any moment.  Marks list what a
 * person jumps to: goals, referee commands, bad input reported on PROC_STATUS,
 * and corruption of the log itself.  Reads use pread, never mmap, so a file
 * that shrinks underneath gives short reads, not a crash. */
#ifndef VIEWER_LOG_INDEX_HPP
#define VIEWER_LOG_INDEX_HPP
#include <cstdint>
#include <string>
#include <vector>

namespace viewer {

struct LogEvent {
    int64_t utime;    /* non-decreasing log time, microseconds */
    int64_t offset;   /* file offset of the data bytes */
    uint32_t len;     /* data bytes */
    uint16_t channel; /* index into LogIndex::channels() */
};

struct LogMark {
    enum Kind { GOAL, REFEREE, BAD_INPUT, CORRUPT } kind;
    int64_t utime;
    std::string text;
};

class LogIndex {
  public:
    static constexpr int kMaxChannel = 256;
    static constexpr size_t npos = (size_t)-1;

    LogIndex() = default;
    LogIndex(const LogIndex &) = delete;
    LogIndex &operator=(const LogIndex &) = delete;
    ~LogIndex();

    /* 0, or -1 with a one-line reason naming the file in *err. */
    int open(const std::string &path, std::string *err);

    size_t size() const { return events_.size(); }
    const LogEvent &event(size_t i) const { return events_[i]; }
    const std::string &channel_name(size_t i) const { return channels_[events_[i].channel]; }
    const std::vector<std::string> &channels() const { return channels_; }
    int channel_id(const std::string &name) const; /* -1 if absent */
    /* The data of event i; false (and an empty buffer) if the file no longer holds it. */
    bool read(size_t i, std::vector<uint8_t> *buf) const;
    /* First event with time >= t (size() if none). */
    size_t lower_bound(int64_t t) const;
    /* First event with time > t. */
    size_t upper_bound(int64_t t) const;
    /* Last event of channel c with index < i, or npos. */
    size_t last_before(int c, size_t i) const;
    /* First event of channel c with index >= i, or npos. */
    size_t first_from(int c, size_t i) const;

    int64_t start_utime() const { return events_.empty() ? 0 : events_.front().utime; }
    int64_t end_utime() const { return events_.empty() ? 0 : events_.back().utime; }
    int64_t file_size() const { return file_size_; }
    int64_t lost_events() const { return lost_events_; }
    int64_t skipped_bytes() const { return skipped_bytes_; }
    int64_t resyncs() const { return resyncs_; }
    bool truncated() const { return truncated_; }
    const std::vector<LogMark> &marks() const { return marks_; }

  private:
    class Reader;
    void scan(Reader &r);
    void mark_from(const std::string &channel, const std::vector<uint8_t> &data, int64_t t);
    uint16_t intern(const std::string &name);

    int fd_ = -1;
    int64_t file_size_ = 0, lost_events_ = 0, skipped_bytes_ = 0, resyncs_ = 0;
    bool truncated_ = false;
    std::vector<LogEvent> events_;
    std::vector<std::string> channels_;
    std::vector<std::vector<uint32_t>> by_channel_;
    std::vector<LogMark> marks_;
    /* state of the mark detection */
    int32_t ref_counter_ = -1, score_[2] = {-1, -1};
    std::vector<std::pair<std::string, int64_t>> bad_seen_;
};

} // namespace viewer
#endif
