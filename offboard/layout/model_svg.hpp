// SVG drawing of a layout model: the safe region filled, solid edges (the
// layout's polylines) in black, free edges in red, small objects as boxes
// around their apexes, transient objects in orange, and the robot's path
// with its sensing positions (filled: merged; hollow: not merged, e.g. an
// unreliable alignment). One SVG unit is one metre; y is flipped so the
// drawing keeps REP-103's counter-clockwise sense on screen.
//
// Memory: O(1) beyond the stream. Complexity: O(size of the model).
#pragma once

#include <iosfwd>

#include "offboard/layout/layout_model.hpp"

namespace nbvscout::layout {

// Pixels per metre of the drawing's nominal size (viewers scale freely).
void write_svg(const LayoutModel& model, std::ostream& out, double pixels_per_metre = 20.0);

}  // namespace nbvscout::layout
