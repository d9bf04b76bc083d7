#include "hal/os/realtime_setup.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace nbvscout::hal::os {

namespace {

// Touches `bytes` of stack below the caller's frame, one write per page.
[[gnu::noinline]] void prefault_stack(std::size_t bytes) noexcept {
  constexpr std::size_t kChunk = 16 * 1024;
  [[maybe_unused]] volatile unsigned char chunk[kChunk];
  for (std::size_t i = 0; i < kChunk; i += 4096) chunk[i] = 0;
  chunk[kChunk - 1] = 0;
  if (bytes > kChunk) prefault_stack(bytes - kChunk);
  chunk[1] = 0;  // after the call: no tail call, each level keeps its frame
}

}  // namespace

RealtimeOutcome apply_realtime(const RealtimeRequest& request) noexcept {
  RealtimeOutcome out;
  if (request.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(request.cpu, &set);
    if (::sched_setaffinity(0, sizeof(set), &set) == 0) {
      out.affinity = RealtimeResult::kApplied;
    } else {
      out.affinity = RealtimeResult::kRefused;
      out.affinity_errno = errno;
    }
  }
  if (request.lock_memory) {
    if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      out.lock_memory = RealtimeResult::kApplied;
      prefault_stack(request.prefault_stack_bytes);
    } else {
      out.lock_memory = RealtimeResult::kRefused;
      out.lock_errno = errno;
    }
  }
  if (request.sched_fifo) {
    sched_param p{};
    p.sched_priority = request.priority;
    if (::sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
      out.sched_fifo = RealtimeResult::kApplied;
    } else {
      out.sched_fifo = RealtimeResult::kRefused;
      out.sched_errno = errno;
    }
  }
  return out;
}

const char* describe(RealtimeResult r) noexcept {
  switch (r) {
    case RealtimeResult::kNotAsked:
      return "not asked for";
    case RealtimeResult::kApplied:
      return "applied";
    case RealtimeResult::kRefused:
      return "refused";
  }
  return "unknown";
}

int current_policy() noexcept { return ::sched_getscheduler(0); }

}  // namespace nbvscout::hal::os
