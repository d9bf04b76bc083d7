#include "offboard/nbv/planner_config.hpp"

#include <array>

#include "yaml_config/field_table.hpp"

namespace nbvscout::nbv {

namespace {

using yaml_config::field;
using P = PlannerParams;

constexpr yaml_config::Range kAny{};

constexpr std::array<yaml_config::Choice, 3> kStrategies{{{"nbv", static_cast<int>(Strategy::kNbv)},
                                                          {"nearest-frontier", static_cast<int>(Strategy::kNearestFrontier)},
                                                          {"explore-lite", static_cast<int>(Strategy::kExploreLite)}}};

// planner.yaml; every key optional (the structs' initialisers are the
// defaults); the ranges are validate()'s, after the read.
constexpr std::array<yaml_config::Field<P>, 27> kFields{
    field<&P::strategy>("strategy", "", kAny, "who picks the next position: nbv, nearest-frontier or explore-lite", kStrategies),
    field<&P::sensing, &PlannerSensing::fov_rad>("sensing.fov_rad", "rad", kAny, "alpha: not used (a view is 360 deg)"),
    field<&P::sensing, &PlannerSensing::min_range_m>("sensing.min_range_m", "m", kAny, "r: shorter returns are dropped"),
    field<&P::sensing, &PlannerSensing::max_range_m>("sensing.max_range_m", "m", kAny, "R: longest return trusted"),
    field<&P::sensing, &PlannerSensing::max_incidence_rad>("sensing.max_incidence_rad", "rad", kAny, "eta: most grazing incidence trusted"),
    field<&P::candidates, &CandidateParams::samples>("candidates.samples", "", kAny, "random positions drawn in shrunk F"),
    field<&P::candidates, &CandidateParams::seed>("candidates.seed", "", kAny, "sampler seed"),
    field<&P::candidates, &CandidateParams::rays>("candidates.rays", "", kAny, "rays of the new-space and overlap estimates"),
    field<&P::candidates, &CandidateParams::min_overlap_m>("candidates.min_overlap_m", "m", kAny, "visible solid edges needed for alignment"),
    field<&P::candidates, &CandidateParams::overlap_range_m>("candidates.overlap_range_m", "m", kAny, "known walls count for the overlap up to this range"),
    field<&P::candidates, &CandidateParams::wall_gap_m>("candidates.wall_gap_m", "m", kAny, "gaps between fitted walls this narrow block the estimate's rays"),
    field<&P::candidates, &CandidateParams::refine_rays>("candidates.refine_rays", "", kAny, "rays of the best candidates' second estimate (0: none)"),
    field<&P::candidates, &CandidateParams::refine_top>("candidates.refine_top", "", kAny, "candidates estimated again before one is chosen"),
    field<&P::candidates, &CandidateParams::min_gain_m>("candidates.min_gain_m", "m", kAny, "new space a candidate must see"),
    field<&P::candidates, &CandidateParams::min_gain_m2>("candidates.min_gain_m2", "m^2", kAny,
                                                         "new area a candidate must see"),
    field<&P::candidates, &CandidateParams::lambda_per_m>("candidates.lambda_per_m", "1/m", kAny, "goodness = gain * exp(-lambda * path length)"),
    field<&P::candidates, &CandidateParams::revisit_radius_m>("candidates.revisit_radius_m", "m", kAny, "samples this close to a past view or failed goal are dropped"),
    field<&P::path, &PathParams::robot_radius_m>("path.robot_radius_m", "m", kAny, "F is shrunk by this for the robot's centre"),
    field<&P::path, &PathParams::clearance_m>("path.clearance_m", "m", kAny, "extra distance from F's boundary"),
    field<&P::path, &PathParams::simplify_m>("path.simplify_m", "m", kAny, "shrunk F's vertices this close to a chord are dropped"),
    field<&P::max_free_edge_m>("termination.max_free_edge_m", "m", kAny, "complete when no free edge of F is longer"),
    field<&P::frontier, &FrontierParams::min_length_m>("frontier.min_length_m", "m", kAny, "shorter frontiers are ignored"),
    field<&P::frontier, &FrontierParams::potential_scale>("frontier.potential_scale", "", kAny, "explore-lite distance weight"),
    field<&P::frontier, &FrontierParams::gain_scale>("frontier.gain_scale", "", kAny, "explore-lite size weight"),
    field<&P::frontier, &FrontierParams::blacklist_radius_m>("frontier.blacklist_radius_m", "m", kAny, "frontier goals this close to a past view are not chosen"),
    field<&P::exploration, &ExplorationParams::max_views>("exploration.max_views", "", kAny, "360 deg views before the run gives up"),
    field<&P::exploration, &ExplorationParams::beams>("exploration.beams", "", kAny, "beams per 180 deg scan"),
};

}  // namespace

std::optional<PlannerParams> parse_planner_config(std::string_view yaml, std::string& error) {
  PlannerParams p;
  try {
    error = yaml_config::read_table<P>(YAML::Load(std::string(yaml)), kFields, p, "", yaml_config::Presence::kOptional);
  } catch (const YAML::Exception& e) {
    error = std::string("YAML: ") + e.what();
  }
  if (error.empty()) error = std::string(validate(p));
  if (!error.empty()) return std::nullopt;
  return p;
}

std::optional<PlannerParams> load_planner_config(const std::filesystem::path& path, std::string& error) {
  const std::optional<YAML::Node> root = yaml_config::load_composed(path, error);
  if (!root) return std::nullopt;
  std::optional<PlannerParams> p = parse_planner_config(yaml_config::emit(*root), error);
  if (!p) error = path.string() + ": " + error;
  return p;
}

void print_planner_config(std::ostream& out, const PlannerParams& p, const std::string& prefix,
                          const yaml_config::Origins& origins) {
  yaml_config::print_table<P>(out, kFields, p, prefix, origins);
}

}  // namespace nbvscout::nbv
