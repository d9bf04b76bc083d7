// The onboard loop's schedule: one constexpr table of every task with its
// period and its budget in microseconds, in the order the loop runs them
// when several are due at one wake-up (base control first: its cycle is the
// one with a hard start requirement).
//
// A task is released either by the timer (kPeriodic: at start + k * period)
// or by an event (kEvent: a scan queued, checked by the protective field
// and then fitted, a fit finished for the sensor server), or both (kPeriodicAndEvent: the link socket readable, and
// at least every period for its protocol timers). The Sick intake is
// periodic only: the serial port is read on the timer, not poll()ed
// (onboard/app/onboard_loop.hpp says why).
// For an event task, period_us is the shortest time between two releases
// that the loop must sustain (the LMS's fastest scan period, 75 scans/s).
//
// budget_us is a relative deadline: a run must end within budget_us of its
// release. The loop stamps every run with CLOCK_MONOTONIC (release, start,
// end); a run that ends later than release + budget is an overrun, counted
// per task and reported in the robot's Status. The base-control budget of
// 5 ms keeps SYNC and the RPDOs on a 20 ms grid; its hard deadline is the
// next release (20 ms): a cycle that slips past it is a skipped release, and
// the drives stop by themselves after 100 ms without the master heartbeat
// (base.yaml master_heartbeat_timeout_s). The fit
// budget is the paper's 32 ms scan period (a scan is fitted before the next
// one of 360 points is complete). The protective field runs on each scan
// before its fit (onboard/safety/protective_field.hpp: O(n), a few us for
// 361 beams); its 1 ms budget keeps the stop's reaction inside one intake
// tick.
//
// Memory: the table is constexpr data (7 rows). Look-ups are O(1).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace nbvscout::runtime {

enum class Task : std::uint8_t { kBaseControl, kSickIntake, kProtectiveField, kFit, kSensorServer, kLinkIo, kStatus };
inline constexpr std::size_t kTaskCount = 7;

enum class Trigger : std::uint8_t { kPeriodic, kEvent, kPeriodicAndEvent };

struct TaskSpec {
  Task task;
  std::string_view name;
  std::uint32_t period_us;
  std::uint32_t budget_us;
  Trigger trigger;
};

inline constexpr std::array<TaskSpec, kTaskCount> kSchedule{{
    {Task::kBaseControl, "base_control", 20'000, 5'000, Trigger::kPeriodic},
    {Task::kSickIntake, "sick_intake", 5'000, 2'000, Trigger::kPeriodic},
    {Task::kProtectiveField, "protective", 13'333, 1'000, Trigger::kEvent},
    {Task::kFit, "fit", 13'333, 32'000, Trigger::kEvent},
    {Task::kSensorServer, "sensor_server", 13'333, 2'000, Trigger::kEvent},
    {Task::kLinkIo, "link_io", 10'000, 5'000, Trigger::kPeriodicAndEvent},
    {Task::kStatus, "status", 100'000, 10'000, Trigger::kPeriodic},
}};

[[nodiscard]] constexpr std::size_t index(Task t) noexcept { return static_cast<std::size_t>(t); }
[[nodiscard]] constexpr const TaskSpec& spec(Task t) noexcept { return kSchedule[index(t)]; }
[[nodiscard]] constexpr bool periodic(const TaskSpec& s) noexcept { return s.trigger != Trigger::kEvent; }

// True if tick_us divides the period of every timer-released task, so each
// release falls on a timer expiry.
[[nodiscard]] constexpr bool tick_fits(std::uint32_t tick_us) noexcept {
  if (tick_us == 0) return false;
  for (const TaskSpec& s : kSchedule) {
    if (periodic(s) && s.period_us % tick_us != 0) return false;
  }
  return true;
}

namespace detail {
[[nodiscard]] constexpr bool rows_in_order() noexcept {
  for (std::size_t i = 0; i < kSchedule.size(); ++i) {
    if (index(kSchedule[i].task) != i || kSchedule[i].period_us == 0 || kSchedule[i].budget_us == 0) return false;
  }
  return true;
}
}  // namespace detail

static_assert(detail::rows_in_order(), "kSchedule rows are indexed by Task and need a period and a budget");
static_assert(spec(Task::kBaseControl).period_us == 20'000, "the base runs at 50 Hz");
static_assert(spec(Task::kBaseControl).budget_us < spec(Task::kBaseControl).period_us,
              "a control cycle ends before the next one is released");
static_assert(spec(Task::kFit).budget_us <= 32'000, "a scan is fitted within the 32 ms scan period");
static_assert(tick_fits(5'000), "the default 5 ms tick releases every periodic task");

}  // namespace nbvscout::runtime
