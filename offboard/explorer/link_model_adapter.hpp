// LinkModelAdapter: a LocalModel as the robot sends it over the link (its
// fitted polylines, the odometry pose and the sensing model alpha, r, R,
// eta) to the layout's local model m = (p, f) of Gonzalez-Banos et al.
// (1999), section 3. The robot does not send f (offboard_link/local_model.hpp),
// so the base rebuilds it with the same LocalModelBuilder the offline tools
// use: the polylines are cast at regularly spaced bearings across alpha
// (beam_increment_rad) to give the readings a scan would have had on them,
// beams whose first polyline is at R or farther returned beyond R (+inf,
// core/scan.hpp: free up to R, as the robot's laser saw a surface there),
// beams that meet no polyline carry no reading unless they lie in one of
// the model's open sectors (the robot's laser saw no object within its
// range there: +inf too), and each polyline covers the beams between its
// end bearings. So the robot sends its polylines to the
// laser's physical range, not cut at R: a room wider than 2R is then still
// known free in its middle, and a wall that leaves the range circle is not
// taken for a wall's real end. The readings the robot's fitter left out of
// every polyline come as apexes (onboard/fit_link: the ends of each run of
// discarded beams); each is a reading on the beam nearest its bearing,
// unless a polyline is nearer there. They bound f but claim no surface:
// the builder finds small objects in the readings. Without them, a thin
// wall seen end-on (its faces grazing, its end too short to fit) left f
// free through the wall.
//
// Memory: a core::Scan and fit::FitResult (about 10 KiB) and the builder's
// vectors, reused. Complexity: O(beams * segments) ray casts per model plus
// LocalModelBuilder::build.
#pragma once

#include <memory>

#include "core/scan.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/local_model.hpp"
#include "offboard_link/local_model.hpp"
#include "onboard/fit/scan_fitter.hpp"

namespace nbvscout::explorer {

class LinkModelAdapter {
 public:
  // `beam_increment_rad` > 0; at most core::kMaxBeams beams are cast.
  LinkModelAdapter(const layout::LocalModelParams& params, double beam_increment_rad);

  // False (and `out` empty) when the model's sensing parameters are not usable.
  [[nodiscard]] bool convert(const link::LocalModel& in, layout::LocalModel& out);

 private:
  layout::LocalModelParams params_;
  double increment_;
  std::unique_ptr<core::Scan> scan_;
  std::unique_ptr<fit::FitResult> fit_;
};

}  // namespace nbvscout::explorer
