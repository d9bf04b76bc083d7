#include "offboard/cli/same_file_guard.hpp"

#include <sys/stat.h>

namespace nbvscout::cli {

namespace {

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  struct stat sa {};
  struct stat sb {};
  if (a.empty() || b.empty() || ::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace

std::string output_overwrites_input(std::initializer_list<NamedPath> inputs, std::initializer_list<NamedPath> outputs) {
  for (const NamedPath& out : outputs) {
    for (const NamedPath& in : inputs) {
      if (same_file(out.path, in.path)) {
        return std::string(out.option) + " is the same file as " + std::string(in.option) + " (" + in.path.string() +
               "): refusing to overwrite an input";
      }
    }
  }
  return {};
}

}  // namespace nbvscout::cli
