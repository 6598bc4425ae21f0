// After a lost slave the program function runs again from its start (master/recovery.h) and
// prints and reports again what it did before the loss: emit() leaves those out, also when the
// run started again is lost too before it printed as much.
#include "slave/block_output.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "mssp/progress.h"

namespace mssp {
namespace {

EmittedBytes since(EmittedBytes start) {
  const EmittedBytes now = emitted_bytes();
  return {now.out - start.out, now.err - start.err, now.progress - start.progress};
}

TEST(Emit, LeavesOutWhatLostRunsPrinted) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  EmittedBytes start = emitted_bytes();
  emit({"one\n", "warning\n", {}});
  emit({"two\n", "", {}});
  skip_emitted(since(start));  // lost after two lines

  start = emitted_bytes();
  emit({"one\n", "warning\n", {}});
  skip_emitted(since(start));  // lost again, after one line only

  emit({"one\n", "warning\n", {}});
  emit({"two\n", "", {}});
  emit({"three\n", "done\n", {}});
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "one\ntwo\nthree\n");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "warning\ndone\n");
}

TEST(Emit, LeavesOutWhatLostRunsReported) {
  std::vector<std::int64_t> shown;
  const ProgressObserver before = on_progress([&](const Progress& p) { shown.push_back(p.done); });
  auto report = [](std::int64_t done) { return CapturedOutput{"", "", {Progress{"casting", done, 3}}}; };
  EmittedBytes start = emitted_bytes();
  emit(report(1));
  emit(report(2));
  skip_emitted(since(start));  // lost after two reports
  emit(report(1));
  emit(report(2));
  emit(report(3));
  on_progress(before);
  EXPECT_EQ(shown, (std::vector<std::int64_t>{1, 2, 3}));
}

}  // namespace
}  // namespace mssp
