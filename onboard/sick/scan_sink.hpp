// ScanSink: whoever takes the LmsDriver's scans (the sensor server, a test,
// a tool). on_scan() is called from LmsDriver::update() once per decoded scan
// telegram; it must not block or allocate. The scan is valid only during the
// call. No memory of its own.
#pragma once

#include "onboard/sick/lms_scan.hpp"

namespace nbvscout::sick {

class ScanSink {
 public:
  virtual ~ScanSink() = default;
  virtual void on_scan(const LmsScan& scan) noexcept = 0;
};

}  // namespace nbvscout::sick
