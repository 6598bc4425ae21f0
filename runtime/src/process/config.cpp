#include "process/config.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace mssp {
namespace {

const char* variable(const char* name) {
  const char* value = std::getenv(name);
  return value && *value ? value : nullptr;
}

[[noreturn]] void bad(const char* name, const char* value, const char* expected) {
  throw std::runtime_error(std::string("mssp: ") + name + "='" + value + "': expected " + expected);
}

long integer(const char* name, long fallback, long min, long max) {
  const char* value = variable(name);
  if (!value) return fallback;
  char* end = nullptr;
  const long parsed = std::strtol(value, &end, 10);
  if (*end != '\0' || parsed < min || parsed > max)
    bad(name, value, ("an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]").c_str());
  return parsed;
}

bool choice(const char* name, const char* yes, const char* no, bool fallback) {
  const char* value = variable(name);
  if (!value) return fallback;
  if (std::string(value) == yes) return true;
  if (std::string(value) == no) return false;
  bad(name, value, (std::string(yes) + " or " + no).c_str());
}

}  // namespace

Config Config::from_environment() {
  Config c;
  c.speculation = choice("MSSP_SPECULATION", "on", "off", true);
  c.predict_always = choice("MSSP_PREDICT", "always", "confident", false);
  c.version_cache = choice("MSSP_CACHE", "on", "off", true);
  c.head_on_master = choice("MSSP_HEAD_ON_MASTER", "on", "off", true);
  c.owner_residence = choice("MSSP_RESIDENCE", "owner", "master", true);
  c.doorbells = choice("MSSP_DOORBELL", "on", "off", true);
  c.pin_slaves = choice("MSSP_PIN", "on", "off", true);
  c.rob_size = static_cast<std::size_t>(integer("MSSP_ROB", 0, 1, 1 << 20));
  c.slave_queue = static_cast<int>(integer("MSSP_SLAVE_QUEUE", 2, 1, 1024));
  c.context_order = static_cast<int>(integer("MSSP_FCM_ORDER", 2, 1, 16));
  c.instance_iterations = integer("MSSP_INSTANCE_ITERATIONS", 0, 1, 1L << 40);
  if (const char* wait = variable("MSSP_WAIT")) {
    const std::string w = wait;
    if (w == "spin") c.wait = WaitMode::Spin;
    else if (w == "yield") c.wait = WaitMode::Yield;
    else if (w == "sleep") c.wait = WaitMode::Sleep;
    else bad("MSSP_WAIT", wait, "spin, yield or sleep");
  }
  if (const char* timeout = variable("MSSP_SLAVE_TIMEOUT")) {
    char* end = nullptr;
    c.slave_timeout = std::strtod(timeout, &end);
    // inf (or a nan, or 1e400) would turn the detection of a frozen slave off without a word.
    if (*end != '\0' || !(c.slave_timeout > 0) || !std::isfinite(c.slave_timeout))
      bad("MSSP_SLAVE_TIMEOUT", timeout, "a finite positive number of seconds");
  }
  if (const char* merges = variable("MSSP_MERGES")) {
    const std::string m = merges;
    if (m == "slaves") c.merges = Merges::Slaves;
    else if (m == "master") c.merges = Merges::Master;
    else bad("MSSP_MERGES", merges, "slaves or master");
  }
  if (const char* broadcast = variable("MSSP_BROADCAST")) {
    const std::string b = broadcast;
    if (b == "tree") c.broadcast = Broadcast::Tree;
    else if (b == "master") c.broadcast = Broadcast::Master;
    else bad("MSSP_BROADCAST", broadcast, "tree or master");
  }
  if (const char* path = variable("MSSP_STATS")) c.stats_path = path;
  if (const char* path = variable("MSSP_TRACE")) c.trace_path = path;
  return c;
}

std::chrono::microseconds Config::heartbeat_period() const {
  const double seconds = std::min(1.0, slave_timeout / 4);
  return std::chrono::microseconds(std::max<long long>(1, static_cast<long long>(seconds * 1e6)));
}

bool Config::partials_on_slaves(std::size_t slaves) const {
  if (merges != Merges::Auto) return merges == Merges::Slaves;
  return slaves >= kMergeOnSlavesFrom;
}

bool Config::broadcast_down_tree(std::size_t slaves) const {
  if (broadcast != Broadcast::Auto) return broadcast == Broadcast::Tree;
  return slaves >= kBroadcastTreeFrom;
}

std::size_t Config::rob_entries(std::size_t slaves) const {
  if (rob_size != 0) return rob_size;
  return std::max<std::size_t>(64, 2 * static_cast<std::size_t>(slave_queue) * slaves);
}

}  // namespace mssp
