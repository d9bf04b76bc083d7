// A tiny hand-made layout model for the monitor's tests: one 4 m x 3 m room
// (integer millimetres, counter-clockwise from the origin) whose edges are
// solid except the last, (0, 3) -> (0, 0), which is free; one small object
// and one transient.
#pragma once

#include "offboard/layout/layout_model.hpp"

namespace nbvscout::monitor::test {

inline layout::LayoutModel tiny_model() {
  layout::LayoutModel m;
  layout::LabelledRing ring;
  ring.path = {{0, 0}, {4000, 0}, {4000, 3000}, {0, 3000}};
  ring.labels = {layout::EdgeLabel::kSolid, layout::EdgeLabel::kSolid, layout::EdgeLabel::kSolid,
                 layout::EdgeLabel::kFree};
  m.region.rings.push_back(ring);
  m.small_objects.add(layout::SmallObject{{1.5, 2.0}, 0.05, 1});
  m.transients.push_back(layout::TransientObject{{{3.0, 0.5}, {3.5, 0.5}}, 2});
  return m;
}

}  // namespace nbvscout::monitor::test
