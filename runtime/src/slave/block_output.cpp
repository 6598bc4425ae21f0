#include "slave/block_output.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <utility>

namespace mssp {
namespace {
void flush_streams() {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(stdout);
  std::fflush(stderr);
}

[[noreturn]] void fail(const char* what) {
  throw std::runtime_error(std::string("mssp: cannot catch a block's output (") + what + "): " + std::strerror(errno));
}

void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the master's own stdout is gone: nothing better to do with it
    done += static_cast<std::size_t>(n);
  }
}

EmittedBytes emitted;  // by emit()
EmittedBytes to_skip;

// Writes `bytes` after leaving out the first `skip` of them (and fewer to skip after).
void write_after_skip(int fd, const std::string& bytes, std::size_t& skip) {
  const std::size_t skipped = std::min(skip, bytes.size());
  skip -= skipped;
  write_all(fd, bytes.substr(skipped));
}
}  // namespace

BlockOutput::BlockOutput() {
  for (int k = 0; k < 2; ++k) {
    Stream& s = streams_[k];
    s.fd = k + 1;
    s.capture = memfd_create(k == 0 ? "mssp-block-stdout" : "mssp-block-stderr", MFD_CLOEXEC);
    if (s.capture < 0) fail("memfd_create");
    s.saved = dup(s.fd);
    if (s.saved < 0) fail("dup");
  }
}

BlockOutput::~BlockOutput() {
  if (capturing_) restore();
  for (Stream& s : streams_) {
    if (s.capture >= 0) close(s.capture);
    if (s.saved >= 0) close(s.saved);
  }
}

void BlockOutput::begin() {
  flush_streams();
  for (Stream& s : streams_) {
    if (ftruncate(s.capture, 0) < 0 || lseek(s.capture, 0, SEEK_SET) < 0) fail("ftruncate");
    if (dup2(s.capture, s.fd) < 0) fail("dup2");
  }
  reports_.clear();
  outside_observer_ = on_progress([this](const Progress& report) { reports_.push_back(report); });
  capturing_ = true;
}

void BlockOutput::restore() {
  flush_streams();
  for (Stream& s : streams_) dup2(s.saved, s.fd);
  on_progress(std::move(outside_observer_));
  capturing_ = false;
}

void BlockOutput::abandon() {
  if (capturing_) restore();
}

std::string BlockOutput::read_all(int fd) {
  std::string bytes;
  const off_t size = lseek(fd, 0, SEEK_END);
  if (size < 0 || lseek(fd, 0, SEEK_SET) < 0) fail("lseek");
  bytes.resize(static_cast<std::size_t>(size));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("read");
    done += static_cast<std::size_t>(n);
  }
  return bytes;
}

CapturedOutput BlockOutput::take() {
  restore();
  return {read_all(streams_[0].capture), read_all(streams_[1].capture), std::move(reports_)};
}

void emit(const CapturedOutput& output) {
  if (!output.out.empty() || !output.err.empty()) {
    flush_streams();
    write_after_skip(1, output.out, to_skip.out);
    write_after_skip(2, output.err, to_skip.err);
    emitted.out += output.out.size();
    emitted.err += output.err.size();
  }
  for (const Progress& report : output.progress) {
    if (to_skip.progress > 0) --to_skip.progress;
    else report_progress(report.stage, report.done, report.total);
  }
  emitted.progress += output.progress.size();
}

EmittedBytes emitted_bytes() { return emitted; }
void skip_emitted(EmittedBytes more) {
  to_skip.out += more.out;
  to_skip.err += more.err;
  to_skip.progress += more.progress;
}

}  // namespace mssp
