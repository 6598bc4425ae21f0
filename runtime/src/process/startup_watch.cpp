#include "process/startup_watch.h"

#include <dirent.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "process/process_world.h"

namespace mssp {
namespace {

constexpr auto kPeriod = std::chrono::milliseconds(100);
constexpr const char* kThreadName = "mssp-startup";  // in top -H, gdb, /proc/PID/task/*/comm
// mpirun starts a node's ranks together: one not among them by then was lost before the first look.
constexpr double kUnseenSeconds = 3;
// A master that ends the job for a lost slave has mpirun end every rank: a slave that saw it go
// first would print a second line. A slave whose master is gone for this long was not ended.
constexpr double kMasterGoneSeconds = 2;
constexpr auto kLineForwarded = std::chrono::milliseconds(500);
constexpr int kLostStatus = 3;  // as MasterSession::kFailureStatus: the job ended by a fault

std::mutex watch_mutex;  // held while a look acts, so that nothing acts once startup_over returns
bool watching = false;

int environment_number(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : -1;
}

// The OMPI_COMM_WORLD_RANK in process `pid`'s environment, or -1.
int rank_of(int pid) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/environ", std::ios::binary);
  const std::string environment((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::string key = "OMPI_COMM_WORLD_RANK=";
  for (std::size_t at = 0; at < environment.size(); at = environment.find('\0', at) + 1) {
    if (environment.compare(at, key.size(), key) == 0) return std::atoi(environment.c_str() + at + key.size());
    if (environment.find('\0', at) == std::string::npos) break;
  }
  return -1;
}

// The launcher's children: every rank it started on this node (this process too).
std::vector<int> launcher_children() {
  std::vector<int> children;
  const std::string tasks = "/proc/" + std::to_string(getppid()) + "/task";
  DIR* dir = opendir(tasks.c_str());
  if (!dir) return children;
  while (const dirent* task = readdir(dir)) {
    if (task->d_name[0] == '.') continue;
    std::ifstream list(tasks + "/" + task->d_name + "/children");
    for (int pid; list >> pid;) children.push_back(pid);
  }
  closedir(dir);
  return children;
}

// Gone, or a zombie its launcher has not reaped yet.
bool gone(int pid) {
  if (kill(pid, 0) != 0 && errno == ESRCH) return true;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  const std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t end_of_name = text.rfind(')');
  return end_of_name == std::string::npos || text.compare(end_of_name + 2, 1, "Z") == 0;
}

[[noreturn]] void end_job(const std::string& line) {
  std::fprintf(stderr, "mssp: %s\n", line.c_str());
  std::fflush(stderr);
  // mpirun forwards what a rank prints as it reads it: signalled at once, it ended before it had
  // read the line in 2 of 6 runs.
  std::this_thread::sleep_for(kLineForwarded);
  make_launcher_fail();
  std::_Exit(kLostStatus);
}

void watch(int my_rank, int world_size, bool every_rank_here) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::map<int, int> pid_of;  // rank -> pid, once seen
  const auto started = std::chrono::steady_clock::now();
  auto seconds_since = [](std::chrono::steady_clock::time_point from) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
  };
  std::chrono::steady_clock::time_point master_gone_at{};
  for (;; std::this_thread::sleep_for(kPeriod)) {
    const std::lock_guard<std::mutex> lock(watch_mutex);
    if (!watching) return;
    for (int pid : launcher_children()) {
      const int rank = rank_of(pid);
      if (rank >= 0 && rank < world_size) pid_of.emplace(rank, pid);
    }
    const bool unseen_is_lost = every_rank_here && seconds_since(started) > kUnseenSeconds;
    for (int rank = 0; rank < world_size; ++rank) {
      if (rank == my_rank || (my_rank != 0 && rank != 0)) continue;  // the master judges slaves
      const auto seen = pid_of.find(rank);
      const bool lost = seen == pid_of.end() ? unseen_is_lost : gone(seen->second);
      if (!lost) continue;
      if (my_rank != 0) {
        if (master_gone_at == std::chrono::steady_clock::time_point{}) master_gone_at = std::chrono::steady_clock::now();
        if (seconds_since(master_gone_at) < kMasterGoneSeconds) continue;
      }
      const std::string pid = seen == pid_of.end() ? "not seen" : "pid " + std::to_string(seen->second);
      if (my_rank == 0)
        end_job("slave rank " + std::to_string(rank) + " (" + pid + " on " + host +
                ") died while the job started, before its hello; the job ends");
      end_job("slave rank " + std::to_string(my_rank) + ": the master (rank 0, " + pid + ") is gone; the slave ends");
    }
  }
}

}  // namespace

void watch_startup() {
  const int my_rank = environment_number("OMPI_COMM_WORLD_RANK");
  const int world_size = environment_number("OMPI_COMM_WORLD_SIZE");
  if (my_rank < 0 || world_size < 2) return;  // not started by Open MPI's launcher
  watching = true;
  const bool every_rank_here = environment_number("OMPI_COMM_WORLD_LOCAL_SIZE") == world_size;
  std::thread watcher(watch, my_rank, world_size, every_rank_here);
  pthread_setname_np(watcher.native_handle(), kThreadName);
  watcher.detach();
}

void startup_over() {
  const std::lock_guard<std::mutex> lock(watch_mutex);
  watching = false;
}

}  // namespace mssp
