// MSSP_STATS=FILE: the counters of mssp::Stats as one JSON object.
#pragma once

#include <string>

#include "mssp/master.h"

namespace mssp {

// Throws std::runtime_error if the file cannot be written.
void write_stats(const std::string& path, const Stats& stats, int slaves, bool speculation);

}  // namespace mssp
