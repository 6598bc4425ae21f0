#include "report/stats_file.h"

#include <nlohmann/json.hpp>

namespace mssp {

std::string stats_json(const Stats& s, int slaves, bool speculation) {
  const nlohmann::json json = {{"program_runs", s.program_runs},
                               {"instances_issued", s.instances_issued},
                               {"instances_committed", s.instances_committed},
                               {"instances_squashed", s.instances_squashed},
                               {"value_predictions", s.value_predictions},
                               {"value_mispredictions", s.value_mispredictions},
                               {"branch_predictions", s.branch_predictions},
                               {"branch_mispredictions", s.branch_mispredictions},
                               {"bytes_sent", s.bytes_sent},
                               {"bytes_received", s.bytes_received},
                               {"rows_between_slaves", s.rows_between_slaves},
                               {"fields_relayed", s.fields_relayed},
                               {"master_idle_seconds", s.master_idle_seconds},
                               {"wall_seconds", s.wall_seconds},
                               {"recoveries", s.recoveries},
                               {"recovery_seconds", s.recovery_seconds},
                               {"slaves", slaves},
                               {"speculation", speculation}};
  return json.dump(2) + "\n";
}

}  // namespace mssp
