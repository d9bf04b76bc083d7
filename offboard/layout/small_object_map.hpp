// SmallObjectMap: the secondary map of the paper, holding the apexes of the
// inward spikes of local safe regions (chair legs, tripods, thin bars) in
// the world frame, apart from the layout. A sighting within merge_radius of
// a known object updates it (running mean of the centre, largest radius,
// one more sighting); otherwise it is a new object.
//
// Memory: O(k) for k objects. Complexity: add O(k) (a linear nearest
// search; small-object counts stay in the hundreds).
#pragma once

#include <cstddef>
#include <vector>

#include "offboard/layout/local_model.hpp"

namespace nbvscout::layout {

class SmallObjectMap {
 public:
  explicit SmallObjectMap(double merge_radius_m = 0.25) noexcept : merge_radius_(merge_radius_m) {}

  void add(const SmallObject& sighting);
  [[nodiscard]] const std::vector<SmallObject>& objects() const noexcept { return objects_; }
  // For model import: replaces the content.
  void assign(std::vector<SmallObject> objects) { objects_ = std::move(objects); }

 private:
  double merge_radius_;
  std::vector<SmallObject> objects_;
};

}  // namespace nbvscout::layout
