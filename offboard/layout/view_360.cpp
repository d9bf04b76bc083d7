#include "offboard/layout/view_360.hpp"

namespace nbvscout::layout {

View360 merge_four_views(std::span<const LocalModel, 4> views, std::span<const double, 4> headings_rad,
                         Vec2 position, const LayoutParams& params) {
  LayoutBuilder builder(params);
  View360 out;
  for (std::size_t k = 0; k < 4; ++k) {
    out.steps[k] = builder.add_at(views[k], Pose2{position.x, position.y, headings_rad[k]}, k > 0);
  }
  out.model = builder.model();
  return out;
}

}  // namespace nbvscout::layout
