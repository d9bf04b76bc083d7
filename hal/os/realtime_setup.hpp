// Real-time set-up of the onboard process, asked for in config/robot.yaml
// (runtime:) and applied once, after initialisation and before the loop:
//   - CPU affinity: pin the loop's thread to one CPU (sched_setaffinity);
//   - memory locking: mlockall(MCL_CURRENT | MCL_FUTURE), then touch
//     prefault_stack_bytes of stack so the loop never takes a page fault on
//     it (everything on the heap was touched when it was initialised);
//   - SCHED_FIFO at the given priority (sched_setscheduler).
// Each request that the kernel refuses (no CAP_SYS_NICE / CAP_IPC_LOCK, an
// RLIMIT_RTPRIO or RLIMIT_MEMLOCK too small, no such CPU) is reported with
// its errno and the program carries on without it, with a warning.
//
// Memory: none kept; the stack pre-fault uses prefault_stack_bytes of stack
// for the duration of the call. O(prefault_stack_bytes).
#pragma once

#include <cstddef>
#include <cstdint>

namespace nbvscout::hal::os {

struct RealtimeRequest {
  bool sched_fifo = false;
  int priority = 50;  // SCHED_FIFO priority, 1..99
  bool lock_memory = false;
  int cpu = -1;  // -1: any CPU
  std::size_t prefault_stack_bytes = 256 * 1024;
};

enum class RealtimeResult : std::uint8_t { kNotAsked, kApplied, kRefused };

struct RealtimeOutcome {
  RealtimeResult affinity = RealtimeResult::kNotAsked;
  RealtimeResult lock_memory = RealtimeResult::kNotAsked;
  RealtimeResult sched_fifo = RealtimeResult::kNotAsked;
  int affinity_errno = 0;
  int lock_errno = 0;
  int sched_errno = 0;
};

[[nodiscard]] RealtimeOutcome apply_realtime(const RealtimeRequest& request) noexcept;
[[nodiscard]] const char* describe(RealtimeResult r) noexcept;

// The scheduling policy of the calling thread now (SCHED_OTHER, SCHED_FIFO, ...).
[[nodiscard]] int current_policy() noexcept;

}  // namespace nbvscout::hal::os
