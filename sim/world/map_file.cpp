#include "sim/world/map_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace nbvscout::world {

std::optional<std::string> read_map_file(const std::filesystem::path& path, const char* what, std::string& error,
                                         std::size_t max_bytes) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) {
    error = std::string("cannot open ") + what + " " + path.string() + (ec ? ": " + ec.message() : "");
    return std::nullopt;
  }
  if (!std::filesystem::is_regular_file(st)) {
    error = path.string() + ": the " + what + " is not a regular file" +
            (std::filesystem::is_directory(st) ? " (a directory)" : "");
    return std::nullopt;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    error = std::string("cannot read ") + what + " " + path.string() + ": " + ec.message();
    return std::nullopt;
  }
  if (size > max_bytes) {
    error = path.string() + ": the " + what + " is " + std::to_string(size) + " bytes, over the limit of " +
            std::to_string(max_bytes);
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = std::string("cannot open ") + what + " " + path.string() + ": " + std::strerror(errno);
    return std::nullopt;
  }
  std::string data(static_cast<std::size_t>(size), '\0');
  in.read(data.data(), static_cast<std::streamsize>(data.size()));  // sets badbit on a read error, no throw
  if (static_cast<std::size_t>(in.gcount()) != data.size()) {
    error = std::string("cannot read ") + what + " " + path.string() + ": read " + std::to_string(in.gcount()) +
            " of " + std::to_string(size) + " bytes";
    return std::nullopt;
  }
  return data;
}

}  // namespace nbvscout::world
