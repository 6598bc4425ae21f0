// MSSP_STATS=FILE: the counters of mssp::Stats as one JSON object.
#pragma once

#include <string>

#include "mssp/master.h"

namespace mssp {

// The file's text (the master writes it when it ends: report/output_file.h).
std::string stats_json(const Stats& stats, int slaves, bool speculation);

}  // namespace mssp
