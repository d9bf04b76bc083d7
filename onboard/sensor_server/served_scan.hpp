// ServedScan: what the Sick sensor server hands a client, a raw scan and,
// when fitting is on, its polylines (2.5 cm bound by default).
//
// sequence counts the scans the server has handed out; ready_ns is the
// CLOCK_MONOTONIC time the polylines were ready, so ready_ns - raw.stamp_ns
// is the latency from the telegram's last byte to its polylines.
// Memory: about 8 KiB inline (LmsScan + FitResult).
#pragma once

#include <cstdint>

#include "onboard/fit/scan_fitter.hpp"
#include "onboard/sick/lms_scan.hpp"

namespace nbvscout::sensor_server {

struct ServedScan {
  sick::LmsScan raw;
  fit::FitResult fit;
  bool fitted = false;
  std::int64_t ready_ns = 0;
  std::uint64_t sequence = 0;
};

}  // namespace nbvscout::sensor_server
