// LmsSession against hand-made replies laid out as the LMS 2xx telegram
// listing documents them; no descriptor, no emulator.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "onboard/sick/lms_session.hpp"
#include "onboard/sick/lms_status.hpp"

namespace nbvscout::sick {
namespace {

struct Harness {
  SessionConfig config;
  LmsSession session{config};
  double t = 0.0;

  std::vector<Action> drain() {
    std::vector<Action> out;
    Action a;
    while (session.next_action(a)) out.push_back(a);
    return out;
  }
  bool reply(std::uint8_t command, std::vector<std::uint8_t> data, std::uint8_t status_byte = 0x10) {
    data.push_back(status_byte);
    const TelegramView v{kLmsToHost, command, std::span<const std::uint8_t>(data)};
    return session.on_event(TelegramFramer::Event::kTelegram, v, t);
  }
  // The single request sent since the last drain: command byte and data.
  std::vector<std::uint8_t> sent() {
    const auto actions = drain();
    EXPECT_EQ(actions.size(), 1U);
    if (actions.empty() || actions.back().kind != Action::Kind::kSend) return {};
    const auto& b = actions.back().bytes;
    return std::vector<std::uint8_t>(b.begin() + 4, b.end() - 2);
  }
};

std::vector<std::uint8_t> config_block(std::uint8_t units) {
  std::vector<std::uint8_t> c(kConfigBytes);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = static_cast<std::uint8_t>(0x40 + i);
  c[kConfigUnitsOffset] = units;
  return c;
}

// A status block as lms_status.hpp lays it out (offsets checked against
// sicktoolbox in tests/onboard/sick/lms_layouts_test.cpp).
std::vector<std::uint8_t> status_block(std::uint16_t angle, std::uint16_t res, std::uint8_t units,
                                       std::uint8_t device_status = 0, std::uint8_t operating_mode = mode::kStopStreaming,
                                       std::uint8_t variant = kVariantStandard) {
  LmsStatus st;
  st.operating_mode = operating_mode;
  st.variant = variant;
  st.device_status = device_status;
  st.angle_deg = angle;
  st.resolution_cdeg = res;
  st.units = units;
  std::vector<std::uint8_t> b(kStatusReplyData);
  EXPECT_TRUE(encode_status_block(st, b));
  return b;
}

// Answers the probe (0x31) and the error request that follows (0x32, no
// errors); the 0x3A request is then pending.
void answer_probe(Harness& h, std::vector<std::uint8_t> errors = {}) {
  EXPECT_FALSE(h.reply(reply::kStatus, status_block(180, 50, kConfigUnitsCentimetres)));
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kErrors}));
  EXPECT_EQ(h.session.state(), LinkState::kReadingErrors);
  EXPECT_FALSE(h.reply(reply::kErrors, std::move(errors)));
}

// From power-on at 9600 to streaming at 500000, checking each request.
void start_to_streaming(Harness& h) {
  h.session.start(h.t);
  auto open = h.drain();
  ASSERT_EQ(open.size(), 1U);
  EXPECT_EQ(open[0].kind, Action::Kind::kOpenPort);
  EXPECT_EQ(open[0].baud, 9600U);
  h.session.on_port_opened(h.t);
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kStatus}));
  EXPECT_EQ(h.session.state(), LinkState::kProbing);
  answer_probe(h);
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kType}));
  EXPECT_FALSE(h.reply(reply::kType, std::vector<std::uint8_t>(kTypeReplyData, ' ')));
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kOperatingMode, mode::kStopStreaming}));
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kVariant, 180, 0, 50, 0}));
  EXPECT_FALSE(h.reply(reply::kVariant, {1, 180, 0, 50, 0}));
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kReadConfiguration}));
  EXPECT_FALSE(h.reply(reply::kConfiguration, config_block(kConfigUnitsCentimetres)));
  std::vector<std::uint8_t> install{command::kOperatingMode, mode::kInstallation};
  for (char c : std::string("SICK_LMS")) install.push_back(static_cast<std::uint8_t>(c));
  EXPECT_EQ(h.sent(), install);
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  std::vector<std::uint8_t> write{command::kWriteConfiguration};
  const auto mm = config_block(kConfigUnitsMillimetres);
  write.insert(write.end(), mm.begin(), mm.end());
  EXPECT_EQ(h.sent(), write);  // every other byte written back as read
  std::vector<std::uint8_t> written{1};
  written.insert(written.end(), mm.begin(), mm.end());
  EXPECT_FALSE(h.reply(reply::kConfigurationWritten, written));
  // The status again: what was set must be what the sensor reports.
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kStatus}));
  EXPECT_EQ(h.session.state(), LinkState::kVerifying);
  EXPECT_FALSE(h.reply(reply::kStatus, status_block(180, 50, kConfigUnitsMillimetres)));
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kOperatingMode, mode::kBaud500000}));
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  EXPECT_EQ(h.session.state(), LinkState::kBaudSettle);
  h.t += 0.01;
  h.session.tick(h.t);
  EXPECT_TRUE(h.drain().empty());  // still settling
  h.t += 0.05;
  h.session.tick(h.t);
  const auto switched = h.drain();
  ASSERT_EQ(switched.size(), 2U);
  EXPECT_EQ(switched[0].kind, Action::Kind::kSetBaud);
  EXPECT_EQ(switched[0].baud, 500000U);
  EXPECT_EQ(std::vector<std::uint8_t>(switched[1].bytes.begin() + 4, switched[1].bytes.end() - 2),
            (std::vector<std::uint8_t>{command::kOperatingMode, mode::kContinuous}));
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  EXPECT_EQ(h.session.state(), LinkState::kStreaming);
  EXPECT_TRUE(h.session.streaming());
  EXPECT_EQ(h.session.baud(), 500000U);
}

TEST(LmsSession, StartsFrom9600AndStreamsAt500000) {
  Harness h;
  start_to_streaming(h);
  EXPECT_TRUE(h.reply(reply::kMeasuredValues, {0x69, 0x41}));
  EXPECT_EQ(h.session.counters().scans, 1U);
  EXPECT_EQ(h.session.counters().restarts, 0U);
}

TEST(LmsSession, ProbesTheNextRateWhenNothingAnswersAndSkipsWhatIsAlreadySet) {
  Harness h;
  h.session.start(h.t);
  (void)h.drain();
  h.session.on_port_opened(h.t);
  (void)h.drain();
  h.t += 1.0;  // far past the 9600 probe's time-out
  h.session.tick(h.t);
  const auto next = h.drain();
  ASSERT_EQ(next.size(), 2U);
  EXPECT_EQ(next[0].kind, Action::Kind::kSetBaud);
  EXPECT_EQ(next[0].baud, 500000U);
  EXPECT_EQ(next[1].bytes[4], command::kStatus);
  EXPECT_EQ(h.session.counters().timeouts, 1U);
  answer_probe(h);
  (void)h.sent();
  EXPECT_FALSE(h.reply(reply::kType, std::vector<std::uint8_t>(kTypeReplyData, ' ')));
  (void)h.sent();
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  (void)h.sent();
  EXPECT_FALSE(h.reply(reply::kVariant, {1, 180, 0, 50, 0}));
  (void)h.sent();
  // Units already mm: no installation mode, no EEPROM write; already at
  // 500000: no baud switch. Straight to continuous output.
  EXPECT_FALSE(h.reply(reply::kConfiguration, config_block(kConfigUnitsMillimetres)));
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kStatus}));
  EXPECT_FALSE(h.reply(reply::kStatus, status_block(180, 50, kConfigUnitsMillimetres)));
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kOperatingMode, mode::kContinuous}));
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  EXPECT_EQ(h.session.state(), LinkState::kStreaming);
}

TEST(LmsSession, NakResendsThenRestartsTheSequence) {
  Harness h;
  h.session.start(h.t);
  (void)h.drain();
  h.session.on_port_opened(h.t);
  (void)h.drain();
  answer_probe(h);
  const auto type_request = h.drain();
  ASSERT_EQ(type_request.size(), 1U);
  for (int i = 0; i < 2; ++i) {
    EXPECT_FALSE(h.session.on_event(TelegramFramer::Event::kNakByte, {}, h.t));
    const auto resent = h.drain();
    ASSERT_EQ(resent.size(), 1U);
    EXPECT_EQ(std::vector<std::uint8_t>(resent[0].bytes.begin(), resent[0].bytes.end()),
              std::vector<std::uint8_t>(type_request[0].bytes.begin(), type_request[0].bytes.end()));
  }
  EXPECT_FALSE(h.session.on_event(TelegramFramer::Event::kNakByte, {}, h.t));
  EXPECT_EQ(h.session.counters().naks, 3U);
  EXPECT_EQ(h.session.counters().restarts, 1U);
  EXPECT_EQ(h.session.state(), LinkState::kProbing);
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kStatus}));
}

TEST(LmsSession, WatchdogEntersNoDataRecoversAndRestarts) {
  Harness h;
  start_to_streaming(h);
  const double period = h.session.scan_period_s();
  EXPECT_NEAR(period, 2.0 / 75.0, 1e-12);
  h.t += 2.5 * period;
  h.session.tick(h.t);
  EXPECT_EQ(h.session.state(), LinkState::kStreaming);
  h.t += 1.0 * period;  // 3.5 periods without a valid telegram
  h.session.tick(h.t);
  EXPECT_EQ(h.session.state(), LinkState::kNoData);
  EXPECT_EQ(h.session.counters().nodata, 1U);
  EXPECT_TRUE(h.reply(reply::kMeasuredValues, {0x69, 0x41}));  // a valid scan: back
  EXPECT_EQ(h.session.state(), LinkState::kStreaming);
  h.t += 4.0 * period;
  h.session.tick(h.t);
  EXPECT_EQ(h.session.state(), LinkState::kNoData);
  h.t += 0.6;  // past nodata_restart_s as well
  h.session.tick(h.t);
  EXPECT_EQ(h.session.state(), LinkState::kProbing);
  EXPECT_EQ(h.session.counters().restarts, 1U);
  const auto probe = h.drain();
  ASSERT_EQ(probe.size(), 1U);  // at the current rate: no baud change first
  EXPECT_EQ(probe[0].bytes[4], command::kStatus);
}

TEST(LmsSession, RefusedVariantIsAFaultThatRetriesLater) {
  Harness h;
  h.session.start(h.t);
  (void)h.drain();
  h.session.on_port_opened(h.t);
  (void)h.drain();
  answer_probe(h);
  (void)h.drain();
  EXPECT_FALSE(h.reply(reply::kType, std::vector<std::uint8_t>(kTypeReplyData, ' ')));
  (void)h.drain();
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  (void)h.drain();
  EXPECT_FALSE(h.reply(reply::kVariant, {0, 100, 0, 100, 0}));
  EXPECT_EQ(h.session.state(), LinkState::kFault);
  EXPECT_EQ(h.session.counters().refusals, 1U);
  h.t += 1.0;
  h.session.tick(h.t);
  EXPECT_EQ(h.session.state(), LinkState::kFault);
  h.t += 5.0;
  h.session.tick(h.t);
  EXPECT_EQ(h.session.state(), LinkState::kProbing);
}

TEST(LmsSession, LostPortReopensAtTheLastRateThatWorked) {
  Harness h;
  start_to_streaming(h);
  h.session.on_port_lost(h.t);
  EXPECT_EQ(h.session.state(), LinkState::kReconnecting);
  EXPECT_FALSE(h.session.streaming());
  h.session.tick(h.t + 0.1);
  EXPECT_TRUE(h.drain().empty());
  h.t += 0.3;
  h.session.tick(h.t);
  const auto open = h.drain();
  ASSERT_EQ(open.size(), 1U);
  EXPECT_EQ(open[0].kind, Action::Kind::kOpenPort);
  EXPECT_EQ(open[0].baud, 500000U);
  h.session.on_port_opened(h.t);
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kStatus}));
  EXPECT_EQ(h.session.counters().reconnects, 1U);
}

TEST(LmsSession, SwitchesToMeanValuesWhileStreaming) {
  Harness h;
  start_to_streaming(h);
  h.session.request_output(OutputMode{5});
  h.session.tick(h.t);
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kOperatingMode, mode::kMeanValues, 5}));
  EXPECT_TRUE(h.reply(reply::kMeasuredValues, {0x69, 0x41}));  // still the old stream until 0xA0
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  EXPECT_EQ(h.session.output_mode().mean_of, 5);
  EXPECT_NEAR(h.session.scan_period_s(), 5 * 2.0 / 75.0, 1e-12);
  EXPECT_TRUE(h.reply(reply::kMeanMeasuredValues, {5, 0x69, 0x41}));
  EXPECT_FALSE(h.reply(reply::kMeasuredValues, {0x69, 0x41}));
  EXPECT_EQ(h.session.counters().unexpected, 1U);
}

TEST(LmsSession, RefusesASensorWhoseStatusReportsADeviceErrorAndKeepsItsErrorList) {
  Harness h;
  h.session.start(h.t);
  (void)h.drain();
  h.session.on_port_opened(h.t);
  (void)h.drain();
  EXPECT_FALSE(h.reply(reply::kStatus, status_block(180, 50, kConfigUnitsCentimetres, 0x01)));
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kErrors}));
  EXPECT_FALSE(h.reply(reply::kErrors, {0x04, 0x01, 0x03, 0x07}));
  EXPECT_EQ(h.session.state(), LinkState::kFault);
  EXPECT_EQ(h.session.refusal(), Refusal::kDeviceError);
  EXPECT_NE(std::string(describe(h.session.refusal())).find("device error"), std::string::npos);
  ASSERT_EQ(h.session.error_count(), 2U);
  ASSERT_EQ(h.session.errors().size(), 2U);
  EXPECT_EQ(h.session.errors()[1].type, 0x03);
  EXPECT_EQ(h.session.errors()[1].number, 0x07);
  EXPECT_TRUE(h.drain().empty());  // nothing more is sent to a broken sensor
}

// Takes the session from power-on through the probe, the type, the variant
// and the configuration (a cm sensor also gets the mm write) to the
// verifying status request.
void configure_until_verifying(Harness& h, std::uint8_t units) {
  h.session.start(h.t);
  (void)h.drain();
  h.session.on_port_opened(h.t);
  (void)h.drain();
  answer_probe(h);
  (void)h.sent();
  EXPECT_FALSE(h.reply(reply::kType, std::vector<std::uint8_t>(kTypeReplyData, ' ')));
  (void)h.sent();
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  (void)h.sent();
  EXPECT_FALSE(h.reply(reply::kVariant, {1, 180, 0, 50, 0}));
  (void)h.sent();
  EXPECT_FALSE(h.reply(reply::kConfiguration, config_block(units)));
  if (units == kConfigUnitsCentimetres) {
    (void)h.sent();
    EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
    (void)h.sent();
    std::vector<std::uint8_t> written{1};
    const auto mm = config_block(kConfigUnitsMillimetres);
    written.insert(written.end(), mm.begin(), mm.end());
    EXPECT_FALSE(h.reply(reply::kConfigurationWritten, written));
  }
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kStatus}));
  EXPECT_EQ(h.session.state(), LinkState::kVerifying);
}

TEST(LmsSession, RefusesWhenTheStatusAfterConfiguringDisagreesWithWhatWasSet) {
  Harness h;
  configure_until_verifying(h, kConfigUnitsMillimetres);
  EXPECT_FALSE(h.reply(reply::kStatus, status_block(180, 100, kConfigUnitsMillimetres)));  // 1 deg, not 0.5
  EXPECT_EQ(h.session.state(), LinkState::kFault);
  EXPECT_EQ(h.session.refusal(), Refusal::kStatusMismatch);
  EXPECT_EQ(h.session.sensor_status().resolution_cdeg, 100);
}

// The operating mode in the verifying status must be one this sequence set:
// 0x25 (values on request, after the stop) or, after a configuration
// write, 0x00 (installation: sicktoolbox switches back to 0x25 after 0x77,
// so the LMS stays in installation mode). A sensor still streaming (0x24)
// is driven by someone else, or did not take the stop.
TEST(LmsSession, RefusesAnOperatingModeAfterConfiguringThatItDidNotSet) {
  {
    Harness h;
    configure_until_verifying(h, kConfigUnitsMillimetres);
    EXPECT_FALSE(h.reply(reply::kStatus, status_block(180, 50, kConfigUnitsMillimetres, 0, mode::kContinuous)));
    EXPECT_EQ(h.session.state(), LinkState::kFault);
    EXPECT_EQ(h.session.refusal(), Refusal::kOperatingModeMismatch);
    EXPECT_NE(std::string(describe(h.session.refusal())).find("operating mode"), std::string::npos);
    EXPECT_TRUE(h.drain().empty());
  }
  {
    Harness h;  // no configuration write: installation mode was never entered
    configure_until_verifying(h, kConfigUnitsMillimetres);
    EXPECT_FALSE(h.reply(reply::kStatus, status_block(180, 50, kConfigUnitsMillimetres, 0, mode::kInstallation)));
    EXPECT_EQ(h.session.refusal(), Refusal::kOperatingModeMismatch);
  }
  {
    Harness h;  // after writing mm: installation mode is what it set
    configure_until_verifying(h, kConfigUnitsCentimetres);
    EXPECT_FALSE(h.reply(reply::kStatus, status_block(180, 50, kConfigUnitsMillimetres, 0, mode::kInstallation)));
    EXPECT_EQ(h.session.state(), LinkState::kSwitchingBaud);
    EXPECT_EQ(h.session.refusal(), Refusal::kNone);
  }
}

// A variant byte other than 0 (sicktoolbox: 1 is a special LMS211-/221-
// S19/-S20) is refused at the probe, before anything is configured.
TEST(LmsSession, RefusesASpecialVariantBeforeConfiguringIt) {
  Harness h;
  h.session.start(h.t);
  (void)h.drain();
  h.session.on_port_opened(h.t);
  (void)h.drain();
  EXPECT_FALSE(h.reply(reply::kStatus, status_block(180, 50, kConfigUnitsCentimetres, 0, mode::kStopStreaming, 0x01)));
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kErrors}));
  EXPECT_FALSE(h.reply(reply::kErrors, {}));
  EXPECT_EQ(h.session.state(), LinkState::kFault);
  EXPECT_EQ(h.session.refusal(), Refusal::kUnsupportedVariant);
  EXPECT_NE(std::string(describe(h.session.refusal())).find("standard LMS 2xx type 6"), std::string::npos);
  EXPECT_EQ(h.session.sensor_status().variant, 0x01);
  EXPECT_EQ(h.session.counters().error_lists, 1U);
  EXPECT_TRUE(h.drain().empty());  // no 0x3A, no 0x3B, no 0x77
}

TEST(LmsSession, TheTrailingStatusByteIsTheSensorsHealth) {
  Harness h;
  start_to_streaming(h);
  EXPECT_TRUE(h.session.health().healthy());
  EXPECT_EQ(h.session.health().unhealthy_telegrams, 0U);
  EXPECT_TRUE(h.reply(reply::kMeasuredValues, {0x69, 0x41}, 0x90));  // pollution
  EXPECT_FALSE(h.session.health().healthy());
  EXPECT_EQ(h.session.health().last_status_byte, 0x90);
  EXPECT_TRUE(h.reply(reply::kMeasuredValues, {0x69, 0x41}, 0x12));  // warning
  EXPECT_EQ(h.session.health().unhealthy_telegrams, 2U);
  EXPECT_TRUE(h.reply(reply::kMeasuredValues, {0x69, 0x41}, 0x10));
  EXPECT_TRUE(h.session.health().healthy());
}

TEST(LmsSession, StreamsASubrangeAndAMeanSubrange) {
  Harness h;
  start_to_streaming(h);
  h.session.request_output(OutputMode{0, 11, 21});
  h.session.tick(h.t);
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kOperatingMode, mode::kSubrange, 11, 0, 21, 0}));
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  EXPECT_TRUE(h.reply(reply::kSubrangeValues, {11, 0, 21, 0, 11, 0x40}));
  EXPECT_FALSE(h.reply(reply::kMeasuredValues, {0x69, 0x41}));
  h.session.request_output(OutputMode{4, 1, 361});
  h.session.tick(h.t);
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kOperatingMode, mode::kMeanSubrange, 4, 1, 0, 0x69, 1}));
  EXPECT_FALSE(h.reply(reply::kModeChange, {kModeChangeDone}));
  EXPECT_TRUE(h.reply(reply::kMeanSubrangeValues, {4, 1, 0, 0x69, 1, 0x69, 0x41}));
  h.session.request_output(OutputMode{0, 300, 362});  // beyond the 361 beams: the whole scan
  h.session.tick(h.t);
  EXPECT_EQ(h.sent(), (std::vector<std::uint8_t>{command::kOperatingMode, mode::kContinuous}));
}

TEST(LmsSession, ScanTelegramsDuringStartUpAreNotHandedOut) {
  Harness h;
  h.session.start(h.t);
  (void)h.drain();
  h.session.on_port_opened(h.t);
  (void)h.drain();
  EXPECT_FALSE(h.reply(reply::kMeasuredValues, {0x69, 0x41}));
  EXPECT_EQ(h.session.state(), LinkState::kProbing);
  EXPECT_EQ(h.session.counters().scans, 0U);
}

TEST(TelegramFramer, SaysHowManyBytesTheFrameUnderWayStillNeeds) {
  std::array<std::uint8_t, kMaxTelegramBytes> t{};
  const std::vector<std::uint8_t> data(20, 0x33);
  const std::size_t n = encode_telegram(kLmsToHost, reply::kMeasuredValues, data, t);
  TelegramFramer framer;
  int telegrams = 0;
  auto count = [&](TelegramFramer::Event, const TelegramView&) { ++telegrams; };
  EXPECT_EQ(framer.bytes_to_complete(), 0U);
  framer.feed(std::span<const std::uint8_t>(t.data(), 3), count);  // length not known yet
  EXPECT_EQ(framer.bytes_to_complete(), 0U);
  framer.feed(std::span<const std::uint8_t>(t.data() + 3, 7), count);
  EXPECT_EQ(framer.bytes_to_complete(), n - 10);
  framer.feed(std::span<const std::uint8_t>(t.data() + 10, n - 10), count);
  EXPECT_EQ(telegrams, 1);
  EXPECT_EQ(framer.bytes_to_complete(), 0U);
}

TEST(LmsSession, ValidatesItsConfiguration) {
  SessionConfig c;
  EXPECT_EQ(validate(c), SessionConfigError::kOk);
  c.target_baud = 115200;
  EXPECT_EQ(validate(c), SessionConfigError::kBaud);
  c = SessionConfig{};
  c.resolution_cdeg = 25;
  EXPECT_EQ(validate(c), SessionConfigError::kVariant);
  c = SessionConfig{};
  c.nodata_periods = 0.5;
  EXPECT_EQ(validate(c), SessionConfigError::kTimes);
}

}  // namespace
}  // namespace nbvscout::sick
