// The stdin commands of nbvscout-sim: each verb parses, bad lines are
// refused with a message, blank lines are nothing.
#include "sim/hil/sim_command.hpp"

#include <gtest/gtest.h>

namespace nbvscout::hil {
namespace {

using Verb = SimCommand::Verb;
using Drives = SimCommand::Drives;

TEST(SimCommand, EveryVerbParses) {
  std::string error;
  struct Case {
    const char* line;
    Verb verb;
    Drives drives;
  };
  for (const Case& c :
       {Case{"unplug lms", Verb::kUnplugLms, Drives::kNone}, Case{"fault left", Verb::kFault, Drives::kLeft},
        Case{"  silent   right \r\n", Verb::kSilent, Drives::kRight}, Case{"resume both", Verb::kResume, Drives::kBoth},
        Case{"state", Verb::kState, Drives::kNone}, Case{"quit\n", Verb::kQuit, Drives::kNone}}) {
    const auto cmd = parse_sim_command(c.line, error);
    ASSERT_TRUE(cmd) << c.line << ": " << error;
    EXPECT_EQ(cmd->verb, c.verb) << c.line;
    EXPECT_EQ(cmd->drives, c.drives) << c.line;
    EXPECT_TRUE(error.empty());
  }
}

TEST(SimCommand, BadLinesSayWhatIsWrong) {
  std::string error;
  struct Case {
    const char* line;
    const char* says;
  };
  for (const Case& c : {Case{"fault", "usage: fault left|right|both"}, Case{"fault middle", "usage: fault"},
                        Case{"unplug", "usage: unplug lms"}, Case{"unplug drives", "usage: unplug lms"},
                        Case{"state now", "takes no argument"}, Case{"fly away now", "too many words"},
                        Case{"reboot", "unknown command 'reboot'"}}) {
    EXPECT_FALSE(parse_sim_command(c.line, error)) << c.line;
    EXPECT_NE(error.find(c.says), std::string::npos) << c.line << ": " << error;
  }
}

TEST(SimCommand, ABlankLineIsNoCommandAndNoError) {
  std::string error = "stale";
  EXPECT_FALSE(parse_sim_command("  \t\r\n", error));
  EXPECT_TRUE(error.empty());
  EXPECT_FALSE(parse_sim_command("", error));
  EXPECT_TRUE(error.empty());
}

}  // namespace
}  // namespace nbvscout::hil
