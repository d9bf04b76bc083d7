// The guard of the offline commands against writing an output over one of
// their own inputs (`fit --out` equal to `--carmen` overwrote the log): two
// paths name the same file when stat(2) gives both the same device and inode,
// so another spelling of the path, a symlink or a hard link is caught too. An
// output that does not exist yet cannot be an input.
//
// Tool-side: one stat per path, O(inputs * outputs).
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace nbvscout::cli {

struct NamedPath {
  std::string_view option;  // "--carmen"
  std::filesystem::path path;  // empty: the option was not given
};

// "" if no output is an input; otherwise the message naming both options and
// the file, e.g. "--out is the same file as --carmen (log.gz): refusing to
// overwrite an input".
[[nodiscard]] std::string output_overwrites_input(std::initializer_list<NamedPath> inputs,
                                                  std::initializer_list<NamedPath> outputs);

}  // namespace nbvscout::cli
