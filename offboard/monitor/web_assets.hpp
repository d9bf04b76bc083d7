// The monitor page's static files (web/*), embedded in the binary at build
// time by embed_web.cmake, so the installed program needs no files beside
// it and the page needs no network.
//
// Memory: the files' bytes, in read-only data. Complexity: find O(files).
#pragma once

#include <span>
#include <string_view>

namespace nbvscout::monitor {

struct WebAsset {
  std::string_view path;          // URL path, e.g. "/monitor.js"
  std::string_view content_type;
  std::string_view body;
};

[[nodiscard]] std::span<const WebAsset> web_assets() noexcept;

}  // namespace nbvscout::monitor
