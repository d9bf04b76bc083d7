// Point2f: a point of the plane in metres (REP-103 axes), in float. It is the
// one float point type, kept beside core::Vec2 (double) because the onboard
// fitter's fixed-capacity, preallocated vertex storage and the link's
// payloads hold many of them: float halves that memory and is still finer
// than the 1 mm the link carries and the sensor's 10 mm resolution.
//
// Memory: 8 bytes, trivially copyable. Complexity: none (no behaviour).
#pragma once

namespace nbvscout::core {

struct Point2f {
  float x = 0.0F;  // metres
  float y = 0.0F;  // metres
};

}  // namespace nbvscout::core
