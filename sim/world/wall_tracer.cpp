#include "sim/world/wall_tracer.hpp"

#include <potracelib.h>

#include <climits>
#include <cstdlib>
#include <memory>

namespace nbvscout::world {

namespace {

struct ParamDeleter {
  void operator()(potrace_param_t* p) const noexcept { potrace_param_free(p); }
};
struct StateDeleter {
  void operator()(potrace_state_t* s) const noexcept { potrace_state_free(s); }
};

}  // namespace

std::optional<std::vector<Ring>> trace_walls(const OccupancyGrid& grid, const TraceParams& params,
                                             std::string& error) {
  if (grid.width() <= 0 || grid.height() <= 0) {
    error = "cannot trace an empty grid";
    return std::nullopt;
  }
  // One obstacle cell of padding all round closes every free region.
  const int w = grid.width() + 2;
  const int h = grid.height() + 2;
  constexpr int kBits = static_cast<int>(sizeof(potrace_word) * CHAR_BIT);
  const int dy = (w + kBits - 1) / kBits;
  std::vector<potrace_word> map(static_cast<std::size_t>(dy) * static_cast<std::size_t>(h), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (grid.free(x - 1, y - 1)) continue;
      map[static_cast<std::size_t>(y) * static_cast<std::size_t>(dy) + static_cast<std::size_t>(x / kBits)] |=
          potrace_word{1} << (kBits - 1 - x % kBits);
    }
  }
  const potrace_bitmap_t bitmap{w, h, dy, map.data()};
  const std::unique_ptr<potrace_param_t, ParamDeleter> param(potrace_param_default());
  if (!param) {
    error = "potrace: out of memory";
    return std::nullopt;
  }
  param->turdsize = params.despeckle_cells;
  param->turnpolicy = POTRACE_TURNPOLICY_BLACK;
  param->alphamax = 0.0;
  param->opticurve = 0;
  const std::unique_ptr<potrace_state_t, StateDeleter> state(potrace_trace(param.get(), &bitmap));
  if (!state || state->status != POTRACE_STATUS_OK) {
    error = "potrace failed to trace the map";
    return std::nullopt;
  }
  // The padding's outer boundary is the path of largest area; it is not a wall.
  const potrace_path_t* frame = state->plist;
  for (const potrace_path_t* p = state->plist; p != nullptr; p = p->next) {
    if (std::abs(p->area) > std::abs(frame->area)) frame = p;
  }
  std::vector<Ring> rings;
  for (const potrace_path_t* p = state->plist; p != nullptr; p = p->next) {
    if (p == frame) continue;
    Ring ring;
    ring.reserve(static_cast<std::size_t>(p->curve.n));
    for (int i = 0; i < p->curve.n; ++i) {
      const potrace_dpoint_t& v = p->curve.tag[i] == POTRACE_CORNER ? p->curve.c[i][1] : p->curve.c[i][2];
      ring.push_back(grid.to_world(v.x - 1.0, v.y - 1.0));
    }
    if (ring.size() >= 3) rings.push_back(std::move(ring));
  }
  return rings;
}

}  // namespace nbvscout::world
