#include "process/doorbells.h"

#include <fcntl.h>
#include <linux/futex.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstdlib>
#include <string>

namespace mssp {
namespace {

// One cache line per rank: a ring must not invalidate the line another rank sleeps on.
struct alignas(64) Bell {
  std::atomic<std::uint32_t> rings;     // the futex word
  std::atomic<std::uint32_t> sleepers;  // a ringer wakes only when someone sleeps
};
// The file starts with the count of ranks that have mapped it: the last one removes the name,
// so a job that ends in any way (MPI_Abort, a signal) leaves nothing in /dev/shm once every
// rank started.
struct alignas(64) Header {
  std::atomic<std::uint32_t> mapped;
};
static_assert(std::atomic<std::uint32_t>::is_always_lock_free, "bells live in memory shared between processes");

Bell* bells = nullptr;  // the job's ranks' bells on this node
int own_rank = -1;
std::atomic<std::uint32_t> taken{0};  // messages this rank received (its slave's heartbeat thread receives none)
std::string file_name;

long futex(std::atomic<std::uint32_t>* word, int operation, std::uint32_t value, const timespec* timeout) {
  // Not FUTEX_PRIVATE_FLAG: the word is shared between processes.
  return syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(word), operation, value, timeout, nullptr, 0);
}

void unlink_file() {
  if (!file_name.empty()) shm_unlink(file_name.c_str());
}

}  // namespace

bool Doorbells::open(int rank, int size) {
  // Open MPI's launcher names the job; both launch styles of a program share it.
  const char* job = std::getenv("OMPI_MCA_ess_base_jobid");
  if (!job || size < 2) return false;
  const std::string name = std::string("/mssp-doorbells-") + job;
  const int fd = shm_open(name.c_str(), O_RDWR | O_CREAT, 0600);
  if (fd < 0) return false;
  const std::size_t bytes = sizeof(Header) + sizeof(Bell) * static_cast<std::size_t>(size);
  // Every rank sizes the file alike; a new file reads as zeros, which are bells never rung.
  void* mapped = MAP_FAILED;
  if (ftruncate(fd, static_cast<off_t>(bytes)) == 0)
    mapped = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (mapped == MAP_FAILED) return false;
  auto* header = static_cast<Header*>(mapped);
  bells = reinterpret_cast<Bell*>(header + 1);
  own_rank = rank;
  file_name = name;
  if (header->mapped.fetch_add(1) + 1 == static_cast<std::uint32_t>(size)) {
    forget_name();
  } else if (rank == 0) {
    // For a job whose last rank never maps it: the master at its handshake, else at its exit.
    std::atexit(unlink_file);
  }
  return true;
}

bool Doorbells::available() { return bells != nullptr; }

void Doorbells::forget_name() {
  unlink_file();
  file_name.clear();
}

void Doorbells::ring(int rank, bool wake) {
  if (!bells) return;
  Bell& bell = bells[rank];
  // Sequentially consistent, against wait(): either the sleeper's load of `rings` sees this
  // ring, or this load sees the sleeper and wakes it.
  bell.rings.fetch_add(1);
  if (wake && bell.sleepers.load() != 0) futex(&bell.rings, FUTEX_WAKE, INT_MAX, nullptr);
}

void Doorbells::note_received() { ++taken; }

bool Doorbells::wait(std::chrono::nanoseconds longest) {
  if (!bells) return false;
  Bell& bell = bells[own_rank];
  bell.sleepers.fetch_add(1);
  const std::uint32_t rings = bell.rings.load();
  // Each message rings once (counters wrap alike).
  const bool on_its_way = static_cast<std::int32_t>(rings - taken.load()) > 0;
  if (!on_its_way) {
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(longest);
    const timespec timeout{static_cast<time_t>(seconds.count()), static_cast<long>((longest - seconds).count())};
    // Sleeps only while the word still holds `rings`: a ring since returns at once.
    futex(&bell.rings, FUTEX_WAIT, rings, &timeout);
  }
  bell.sleepers.fetch_sub(1);
  return !on_its_way;
}

}  // namespace mssp
