// LmsScan: one decoded LMS 2xx scan as the driver hands it out.
//
// The ranges are in metres along REP-103 bearings (beam 0 rightmost, angle
// increasing counter-clockwise); invalid beams are NaN. stamp_ns is the
// CLOCK_MONOTONIC time sampled just before the read that delivered the
// telegram's last byte. Memory: a core::Scan (about 1.6 KiB) inline.
#pragma once

#include <cstdint>

#include "core/scan.hpp"
#include "onboard/sick/measured_values.hpp"

namespace nbvscout::sick {

struct LmsScan {
  core::Scan scan;
  MeasuredValuesHeader header;
  std::int64_t stamp_ns = 0;
  std::uint64_t sequence = 0;  // scans handed out by this driver so far
};

}  // namespace nbvscout::sick
