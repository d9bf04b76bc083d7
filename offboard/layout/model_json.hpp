// JSON export and import of a whole layout model (nlohmann::json):
//   {"format": "nbvscout-layout", "version": 1,
//    "units": {...},
//    "region": [{"vertices": [[x_mm, y_mm], ...], "labels": "SFF..."}, ...],
//    "small_objects": [{"x": m, "y": m, "radius_m": m, "sightings": n}, ...],
//    "transients": [{"step": n, "polyline": [[x_m, y_m], ...]}, ...],
//    "path": [{"t": s, "x": m, "y": m, "theta": rad, "merged": b, "reliable": b}, ...],
//    "views": [{"step": n, "x": m, "y": m, "theta": rad,
//               "segments": [[ax, ay, bx, by, a_real_end, b_real_end, a_half_gap_m, b_half_gap_m], ...]}, ...]}
// (views: each merged local model's polylines in its sensor frame, metres,
// the ends' flags 0 or 1; the alignment reference).
// The region keeps Clipper's integer millimetres, so export then import is
// exact; labels[i] ('S' solid, 'F' free) is the edge from vertex i to i+1.
// Import checks every field and reports the first problem with its place;
// a model that fails to import is left untouched.
//
// Memory: the JSON document (O(model)). Complexity: O(model).
#pragma once

#include <iosfwd>
#include <string>

#include "offboard/layout/layout_model.hpp"

namespace nbvscout::layout {

void write_model_json(const LayoutModel& model, std::ostream& out);
[[nodiscard]] bool read_model_json(std::istream& in, LayoutModel& model, std::string& error);

}  // namespace nbvscout::layout
