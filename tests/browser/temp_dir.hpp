// TempDir: a fresh directory under $TMPDIR (or /tmp), made with mkdtemp and
// removed with everything in it when the object goes: Chromium's
// --user-data-dir for one test. Test tooling.
//
// Memory: the path. Complexity: O(1) to make, O(files) to remove.
#pragma once

#include <filesystem>
#include <string>

namespace nbvscout::browser_test {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] bool ok() const noexcept { return !path_.empty(); }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace nbvscout::browser_test
