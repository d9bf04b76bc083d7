// EventLog: lines come out whole and in order, partly written lines resume
// where they stopped, an overlong line is cut with "...", and a full ring
// drops (and counts) the new line rather than blocking or allocating.
#include <gtest/gtest.h>

#include <string>

#include "onboard/app/event_log.hpp"

namespace nbvscout::app {
namespace {

std::string take(EventLog& log, std::size_t at_most) {
  const auto f = log.front();
  const std::size_t n = f.size() < at_most ? f.size() : at_most;
  std::string out(f.data(), n);
  log.consume(n);
  return out;
}

TEST(EventLog, LinesInOrderResumedCutAndDroppedWhenFull) {
  EventLog log;
  EXPECT_TRUE(log.empty());
  EXPECT_TRUE(log.front().empty());
  log.add("link: %s (session %d)", "authenticated", 1);
  log.add("LMS: streaming at %u baud", 500000U);
  EXPECT_EQ(log.size(), 2U);
  EXPECT_EQ(take(log, 6), "link: ");
  EXPECT_EQ(take(log, 1000), "authenticated (session 1)\n");
  EXPECT_EQ(take(log, 1000), "LMS: streaming at 500000 baud\n");
  EXPECT_TRUE(log.empty());

  log.add("%s", std::string(1000, 'x').c_str());
  const std::string cut = take(log, 1000);
  EXPECT_EQ(cut.size(), EventLog::kLineBytes - 1);
  EXPECT_EQ(cut.substr(cut.size() - 4), "...\n");

  for (std::size_t i = 0; i < EventLog::kLines + 3; ++i) log.add("line %zu", i);
  EXPECT_EQ(log.size(), EventLog::kLines);
  EXPECT_EQ(log.dropped(), 3U);
  EXPECT_EQ(take(log, 1000), "line 0\n") << "the oldest stay; the newest are dropped";
  EXPECT_EQ(log.added(), 3U + EventLog::kLines);
}

}  // namespace
}  // namespace nbvscout::app
