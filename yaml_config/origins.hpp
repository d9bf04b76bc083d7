// Origins: for each key path of a composed configuration ("base.kinematics.
// wheel_radius_m", or relative to one section), the file its value came from.
// The composer (compose.hpp) fills it; --print-config prints it beside each
// value. A header of its own so that a loader's header can take one without
// yaml-cpp.
#pragma once

#include <iosfwd>
#include <map>
#include <string>

namespace nbvscout::yaml_config {

using Origins = std::map<std::string, std::string>;

}  // namespace nbvscout::yaml_config
