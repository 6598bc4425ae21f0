// The doorbells a sleeping rank waits on (process/doorbells.h): a ring from another process
// ends the wait, a ring not yet matched by a message taken keeps the rank from sleeping, and
// the file's name goes once every rank has mapped it, or the master says so. The two ranks are this process and a child.
#include "process/doorbells.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

namespace mssp {
namespace {

using std::chrono::steady_clock;

// A job id of its own for each test, as each test may run in this same process.
std::string use_job(const char* test) {
  const std::string job = std::string("unit-test-") + test + "-" + std::to_string(getpid());
  setenv("OMPI_MCA_ess_base_jobid", job.c_str(), 1);
  return job;
}

bool file_exists(const std::string& job) { return access(("/dev/shm/mssp-doorbells-" + job).c_str(), F_OK) == 0; }

double seconds_since(steady_clock::time_point start) {
  return std::chrono::duration<double>(steady_clock::now() - start).count();
}

TEST(Doorbells, NeedOpenMpisJobId) {
  unsetenv("OMPI_MCA_ess_base_jobid");
  EXPECT_FALSE(Doorbells::open(0, 2));
  EXPECT_FALSE(Doorbells::available());
  EXPECT_FALSE(Doorbells::wait(std::chrono::milliseconds(1)));  // the caller sleeps its own way
}

TEST(Doorbells, ARingFromAnotherProcessEndsTheWait) {
  const std::string job = use_job("ring");
  ASSERT_TRUE(Doorbells::open(0, 2));
  EXPECT_TRUE(file_exists(job));  // until the other rank has it
  int report[2];
  ASSERT_EQ(pipe(report), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // rank 1: sleeps on its bell for at most 20 s
    Doorbells::open(1, 2);
    const auto start = steady_clock::now();
    const bool slept = Doorbells::wait(std::chrono::seconds(20));
    const double waited = slept ? seconds_since(start) : -1;
    _exit(write(report[1], &waited, sizeof waited) == sizeof waited ? 0 : 1);
  }
  usleep(200000);  // the child is asleep by now (if not, its wait returns at once all the same)
  Doorbells::ring(1);
  double waited = 0;
  ASSERT_EQ(read(report[0], &waited, sizeof waited), static_cast<ssize_t>(sizeof waited));
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_EQ(status, 0);
  EXPECT_GE(waited, 0);   // it slept ...
  EXPECT_LT(waited, 10);  // ... and the ring, not the 20 s, woke it
  EXPECT_FALSE(file_exists(job));  // the last of the two ranks to map it removed the name
}

TEST(Doorbells, ARingNotYetTakenKeepsTheRankAwake) {
  use_job("awake");
  ASSERT_TRUE(Doorbells::open(0, 2));
  Doorbells::ring(0);  // a message to this rank, not yet taken
  const auto start = steady_clock::now();
  EXPECT_FALSE(Doorbells::wait(std::chrono::seconds(20)));
  EXPECT_LT(seconds_since(start), 10);
  Doorbells::note_received();
  EXPECT_TRUE(Doorbells::wait(std::chrono::milliseconds(1)));  // nothing on its way: it sleeps
  Doorbells::forget_name();  // the other rank never comes
}

TEST(Doorbells, TheMasterRemovesTheName) {  // when a rank never mapped the file
  const std::string job = use_job("master");
  ASSERT_TRUE(Doorbells::open(0, 2));
  EXPECT_TRUE(file_exists(job));
  Doorbells::forget_name();
  EXPECT_FALSE(file_exists(job));
  Doorbells::ring(0);  // the mapping stays
  Doorbells::note_received();
}

}  // namespace
}  // namespace mssp
