#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace radiosity {

void showProgress(const char* stage, std::int64_t done, std::int64_t total) {
  static const bool terminal = isatty(STDERR_FILENO) == 1;
  if (!terminal || total < 8) return;
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(kWidth * done / total);
  const int previous = static_cast<int>(kWidth * (done - 1) / total);
  if (filled == previous && done != total) return;
  std::fprintf(stderr, "\r%-14s [%.*s%*s] %3d%%", stage, filled, "########################################",
               kWidth - filled, "", static_cast<int>(100 * done / total));
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace radiosity
