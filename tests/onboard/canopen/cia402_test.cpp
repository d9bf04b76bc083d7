// The CiA 402 statusword decoding, the master's enabling steps and the
// drive-side state machine, on hand-made statuswords and controlwords.
#include <gtest/gtest.h>

#include "onboard/canopen/cia402.hpp"
#include "onboard/canopen/cia402_device.hpp"

namespace nbvscout::canopen::cia402 {
namespace {

TEST(Cia402, DecodesStatuswordsOfTheStandard) {
  // Values as real drives report them (extra bits: voltage, remote, target reached).
  EXPECT_EQ(decode_state(0x0000), State::kNotReadyToSwitchOn);
  EXPECT_EQ(decode_state(0x0250), State::kSwitchOnDisabled);
  EXPECT_EQ(decode_state(0x0231), State::kReadyToSwitchOn);
  EXPECT_EQ(decode_state(0x0233), State::kSwitchedOn);
  EXPECT_EQ(decode_state(0x0637), State::kOperationEnabled);
  EXPECT_EQ(decode_state(0x0617), State::kQuickStopActive);
  EXPECT_EQ(decode_state(0x021F), State::kFaultReactionActive);
  EXPECT_EQ(decode_state(0x0218), State::kFault);
  EXPECT_EQ(decode_state(0x0003), State::kUnknown);
}

TEST(Cia402, EnableCommandWalksToOperationEnabled) {
  EXPECT_EQ(enable_command(State::kSwitchOnDisabled, 0), controlword::kShutdown);
  EXPECT_EQ(enable_command(State::kReadyToSwitchOn, 0x06), controlword::kSwitchOn);
  EXPECT_EQ(enable_command(State::kSwitchedOn, 0x07), controlword::kEnableOperation);
  EXPECT_EQ(enable_command(State::kOperationEnabled, 0x0F), controlword::kEnableOperation);
  EXPECT_EQ(enable_command(State::kQuickStopActive, 0x02), controlword::kDisableVoltage);
  // Fault reset needs a rising edge of bit 7.
  EXPECT_EQ(enable_command(State::kFault, 0x00), controlword::kFaultReset);
  EXPECT_EQ(enable_command(State::kFault, 0x80), controlword::kDisableVoltage);
}

TEST(Cia402Device, MasterEnablingSequenceReachesOperationEnabledFromEveryState) {
  // Drive the device with the master's own enable_command until enabled; the
  // starting states cover the fault and quick stop exits.
  for (int start = 0; start < 3; ++start) {
    Cia402Device d;
    if (start == 1) {
      d.raise_fault();
      d.fault_reaction_done();
    }
    if (start == 2) {
      for (const int cw : {0x06, 0x07, 0x0F, 0x02}) d.on_controlword(static_cast<std::uint16_t>(cw));
      ASSERT_EQ(d.state(), State::kQuickStopActive);
    }
    std::uint16_t cw = 0;
    int steps = 0;
    while (decode_state(d.statusword()) != State::kOperationEnabled && steps < 10) {
      cw = enable_command(decode_state(d.statusword()), cw);
      d.on_controlword(cw);
      ++steps;
    }
    EXPECT_EQ(d.state(), State::kOperationEnabled) << "start " << start;
    EXPECT_LE(steps, 6);
  }
}

TEST(Cia402Device, TransitionsOfTheStandard) {
  Cia402Device d;
  EXPECT_EQ(decode_state(d.statusword()), State::kSwitchOnDisabled);
  d.on_controlword(controlword::kEnableOperation);  // no transition from Switch on disabled
  EXPECT_EQ(d.state(), State::kSwitchOnDisabled);
  d.on_controlword(controlword::kShutdown);  // 2
  EXPECT_EQ(d.state(), State::kReadyToSwitchOn);
  d.on_controlword(controlword::kSwitchOn);  // 3
  EXPECT_EQ(d.state(), State::kSwitchedOn);
  d.on_controlword(controlword::kEnableOperation);  // 4
  EXPECT_EQ(d.state(), State::kOperationEnabled);
  d.on_controlword(controlword::kSwitchOn);  // 5
  EXPECT_EQ(d.state(), State::kSwitchedOn);
  d.on_controlword(controlword::kEnableOperation);
  d.on_controlword(controlword::kQuickStop);  // 11
  EXPECT_EQ(decode_state(d.statusword()), State::kQuickStopActive);
  d.on_controlword(controlword::kEnableOperation);  // 16
  EXPECT_EQ(d.state(), State::kOperationEnabled);
  d.on_controlword(controlword::kDisableVoltage);  // 9
  EXPECT_EQ(d.state(), State::kSwitchOnDisabled);
  d.raise_fault();  // 13
  EXPECT_EQ(decode_state(d.statusword()), State::kFaultReactionActive);
  d.fault_reaction_done();  // 14
  EXPECT_EQ(decode_state(d.statusword()), State::kFault);
  d.on_controlword(controlword::kShutdown);  // ignored in Fault
  EXPECT_EQ(d.state(), State::kFault);
  d.on_controlword(controlword::kFaultReset);  // 15, rising edge
  EXPECT_EQ(d.state(), State::kSwitchOnDisabled);
}

TEST(Cia402Device, FaultResetNeedsARisingEdge) {
  Cia402Device d;
  d.on_controlword(controlword::kFaultReset);  // bit 7 already high
  d.raise_fault();
  d.fault_reaction_done();
  d.on_controlword(controlword::kFaultReset);  // still high: no edge
  EXPECT_EQ(d.state(), State::kFault);
  d.on_controlword(controlword::kDisableVoltage);
  d.on_controlword(controlword::kFaultReset);
  EXPECT_EQ(d.state(), State::kSwitchOnDisabled);
}

}  // namespace
}  // namespace nbvscout::canopen::cia402
