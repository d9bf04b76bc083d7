// SimCommand: the fault-injection and query commands nbvscout-sim takes on
// stdin, one per line, as the LMS and drive emulators do:
//   unplug lms                  the LMS cable is pulled (the pty closes; a new
//                               one is linked at the same path after
//                               lms.replug_after_s)
//   fault left|right|both       the drive faults (EMCY 0x5530, CiA 402 fault reaction)
//   silent left|right|both      the drive stops transmitting (frames still received)
//   resume left|right|both      it transmits again
//   state                       print the state line now
//   quit                        stop cleanly (as SIGINT / SIGTERM)
// parse_sim_command() turns one line into a command, or an error naming what
// is wrong. Words are separated by blanks; an empty line is no command.
//
// Value types; parsing allocates only the error text, O(line length).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace nbvscout::hil {

struct SimCommand {
  enum class Verb : std::uint8_t { kUnplugLms, kFault, kSilent, kResume, kState, kQuit };
  enum class Drives : std::uint8_t { kNone, kLeft, kRight, kBoth };
  Verb verb = Verb::kState;
  Drives drives = Drives::kNone;
};

// nullopt with `error` empty for a blank line, set for a bad one.
[[nodiscard]] std::optional<SimCommand> parse_sim_command(std::string_view line, std::string& error);

}  // namespace nbvscout::hil
