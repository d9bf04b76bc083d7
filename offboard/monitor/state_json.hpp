// The monitor's state document, the JSON the page draws (nlohmann::json):
//   {"format": "nbvscout-monitor", "version": 1, "seq": n, "units": {...},
//    "region": [{"points": [[x, y], ...], "labels": "SSF..."}, ...],
//    "small_objects": [{"x", "y", "radius_m"}], "transients": [[[x, y], ...], ...],
//    "bounds": [min_x, min_y, max_x, max_y] | null,
//    "robot": {"x", "y", "theta"}, "trail": [[x, y]], "sensing": [[x, y]],
//    "path": [[x, y]], "goal": {"x", "y"} | null,
//    "candidates": [[x, y, gain, goodness]],
//    "views": n, "path_m": m,
//    "free_edges": {"count": n, "longest_m": m},
//    "phase": "...", "paused": b, "continuous": b, "robot_connected": b,
//    "message": "...", "scan": [[[x, y], ...], ...]}
// World frame, metres, radians counter-clockwise (REP-103). The region is
// the safe region's rings converted from Clipper's millimetres (outer rings
// counter-clockwise, holes clockwise; labels[i] 'S' solid or 'F' free is the
// edge from point i to i + 1); bounds cover region, objects, robot, trail,
// path, goal and candidates. The layout's own export (model_json) keeps
// millimetres and every view's segments for exact re-import; the page needs
// neither, so this document is smaller and in metres.
//
// Memory: the document, O(model + view). Complexity: O(model + view).
#pragma once

#include <cstdint>
#include <string>

#include "offboard/layout/layout_model.hpp"
#include "offboard/monitor/monitor_view.hpp"

namespace nbvscout::monitor {

[[nodiscard]] std::string monitor_state_json(const layout::LayoutModel& model, const MonitorView& view,
                                             std::uint64_t seq);

}  // namespace nbvscout::monitor
