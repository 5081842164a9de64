/* The info displays' contents as rows of text, from the world model alone
 * (the tables only show them; tests read them): every process of
 * PROC_STATUS, the latency of every stage, the radio link of every robot. */
#ifndef VIEWER_INFO_HPP
#define VIEWER_INFO_HPP
#include <string>
#include <vector>

#include "world.hpp"

namespace viewer {

struct InfoRow {
    std::vector<std::string> cells;
    bool alarm = false; /* bad input in the last report, stale, link lost */
};

struct InfoTable {
    std::vector<std::string> header;
    std::vector<InfoRow> rows;
};

/* A process whose last PROC_STATUS is older than this is shown as silent. */
constexpr int64_t kProcSilentUs = 3000000;
/* A robot without STATUS for this long has lost its link. */
constexpr int64_t kLinkLostUs = 1000000;

InfoTable process_table(const World &w);
InfoTable latency_table(const World &w);
InfoTable radio_table(const World &w);

} // namespace viewer
#endif
