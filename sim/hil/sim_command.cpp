#include "sim/hil/sim_command.hpp"

#include <array>
#include <cstddef>
#include <initializer_list>

namespace nbvscout::hil {

namespace {

// Splits `line` into at most `words.size()` blank-separated words; returns
// the word count, or words.size() + 1 if there are more.
std::size_t split(std::string_view line, std::array<std::string_view, 2>& words) {
  std::size_t n = 0;
  std::size_t i = 0;
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (n == words.size()) return n + 1;
    words[n++] = line.substr(start, i - start);
  }
  return n;
}

// Joins the parts (GCC 12 warns falsely about "literal" + std::string at -O3).
std::string join(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view p : parts) out.append(p);
  return out;
}

}  // namespace

std::optional<SimCommand> parse_sim_command(std::string_view line, std::string& error) {
  error.clear();
  std::array<std::string_view, 2> w{};
  const std::size_t n = split(line, w);
  if (n == 0) return std::nullopt;
  const std::string_view text = line.substr(0, line.find_last_not_of(" \t\r\n") + 1);
  if (n > 2) {
    error = join({"too many words in '", text, "'"});
    return std::nullopt;
  }
  SimCommand c;
  const std::string_view verb = w[0];
  if (verb == "state" || verb == "quit") {
    if (n != 1) {
      error = join({"'", verb, "' takes no argument"});
      return std::nullopt;
    }
    c.verb = verb == "state" ? SimCommand::Verb::kState : SimCommand::Verb::kQuit;
    return c;
  }
  if (verb == "unplug") {
    if (n != 2 || w[1] != "lms") {
      error = "usage: unplug lms";
      return std::nullopt;
    }
    c.verb = SimCommand::Verb::kUnplugLms;
    return c;
  }
  if (verb == "fault" || verb == "silent" || verb == "resume") {
    c.verb = verb == "fault"    ? SimCommand::Verb::kFault
             : verb == "silent" ? SimCommand::Verb::kSilent
                                : SimCommand::Verb::kResume;
    const std::string_view side = n == 2 ? w[1] : std::string_view();
    if (side == "left") {
      c.drives = SimCommand::Drives::kLeft;
    } else if (side == "right") {
      c.drives = SimCommand::Drives::kRight;
    } else if (side == "both") {
      c.drives = SimCommand::Drives::kBoth;
    } else {
      error = join({"usage: ", verb, " left|right|both"});
      return std::nullopt;
    }
    return c;
  }
  error = join({"unknown command '", text, "' (unplug lms, fault|silent|resume left|right|both, state, quit)"});
  return std::nullopt;
}

}  // namespace nbvscout::hil
