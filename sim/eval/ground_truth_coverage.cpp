#include "sim/eval/ground_truth_coverage.hpp"

#include <utility>
#include <vector>

#include "offboard/layout/millimetres.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/world_config.hpp"

namespace nbvscout::eval {

std::optional<GroundTruthCoverage> GroundTruthCoverage::load(const std::filesystem::path& map, core::Pose2 start,
                                                             double robot_radius_m, std::string& error) {
  const world::WorldConfig wc;
  std::optional<world::FloorPlan> plan = world::FloorPlan::load(map, wc.map, error);
  if (!plan) return std::nullopt;
  std::optional<world::ReachableArea> truth =
      world::ReachableArea::compute(*plan, {start.x, start.y}, robot_radius_m, error);
  if (!truth) return std::nullopt;
  return GroundTruthCoverage(std::move(*truth), start);
}

double GroundTruthCoverage::of(const layout::LayoutModel& model) const {
  std::vector<world::Ring> rings;
  for (const layout::LabelledRing& ring : model.region.rings) {
    world::Ring r;
    for (const ClipperLib::IntPoint& p : ring.path) {
      const core::Vec2 w = start_.apply({layout::to_m(p.X), layout::to_m(p.Y)});
      r.push_back({w.x, w.y});
    }
    rings.push_back(std::move(r));
  }
  return truth_.fraction_inside(rings);
}

}  // namespace nbvscout::eval
