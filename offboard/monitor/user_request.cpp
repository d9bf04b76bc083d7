#include "offboard/monitor/user_request.hpp"

namespace nbvscout::monitor {

const char* to_string(RequestKind kind) noexcept {
  switch (kind) {
    case RequestKind::kPlanNext:
      return "plan-next";
    case RequestKind::kGoTo:
      return "go-to";
    case RequestKind::kPause:
      return "pause";
    case RequestKind::kResume:
      return "resume";
    case RequestKind::kContinuous:
      return "continuous";
  }
  return "unknown";
}

}  // namespace nbvscout::monitor
