// A progress bar on stderr for long stages, drawn only when stderr is a terminal.
#pragma once

#include <cstdint>

namespace radiosity {

void showProgress(const char* stage, std::int64_t done, std::int64_t total);

}  // namespace radiosity
