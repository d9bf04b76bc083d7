// MonitorCounters: what the monitor has done, for the process's report and
// for tests: connected event-stream clients, events sent, requests and how
// they ended, and bad input refused before it reached the session.
//
// Memory: nine integers. A plain aggregate.
#pragma once

#include <cstdint>

namespace nbvscout::monitor {

struct MonitorCounters {
  std::uint64_t clients = 0;        // event-stream clients connected now
  std::uint64_t events_sent = 0;    // state events written to clients
  std::uint64_t publishes = 0;      // states published by the session
  std::uint64_t requests = 0;       // requests queued for the session
  std::uint64_t refused = 0;        // requests the session answered "no"
  std::uint64_t unanswered = 0;     // requests that timed out or found the queue full
  std::uint64_t bad_requests = 0;   // malformed HTTP requests (400)
  std::uint64_t forbidden = 0;      // refused by the access policy (401, 403, 415)
  std::uint64_t expired = 0;        // requests past their deadline before they reached the session (503)
};

}  // namespace nbvscout::monitor
