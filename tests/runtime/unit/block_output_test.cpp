// After a lost slave the program function runs again from its start (master/recovery.h) and
// prints again what it printed before the loss: emit() leaves out those bytes, also when the
// run started again is lost too before it printed as much.
#include "slave/block_output.h"

#include <gtest/gtest.h>

namespace mssp {
namespace {

EmittedBytes since(EmittedBytes start) {
  const EmittedBytes now = emitted_bytes();
  return {now.out - start.out, now.err - start.err};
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

}  // namespace
}  // namespace mssp
