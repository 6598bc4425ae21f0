#include "mssp/progress.h"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace mssp {
namespace {
ProgressObserver& observer() {
  static ProgressObserver current = draw_progress_bar;
  return current;
}
}  // namespace

void report_progress(const std::string& stage, std::int64_t done, std::int64_t total) {
  if (observer()) observer()(Progress{stage, done, total});
}

ProgressObserver on_progress(ProgressObserver replacement) { return std::exchange(observer(), std::move(replacement)); }

void draw_progress_bar(const Progress& progress) {
  static const bool terminal = isatty(STDERR_FILENO) == 1;
  const std::int64_t done = progress.done, total = progress.total;
  if (!terminal || total < 8) return;
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(kWidth * done / total);
  const int previous = static_cast<int>(kWidth * (done - 1) / total);
  if (filled == previous && done != total) return;
  std::fprintf(stderr, "\r%-14s [%.*s%*s] %3d%%", progress.stage.c_str(), filled,
               "########################################", kWidth - filled, "", static_cast<int>(100 * done / total));
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace mssp
