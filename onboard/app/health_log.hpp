// HealthLog: says on stderr what the robot program's three links to the
// world are doing, once per change and with the reason, so a wrong key, a
// missing LMS, missing drives or a dead simulator are not silent:
//   link    authenticated with the base; refused (the base closed the
//           connection during the handshake: most likely different keys;
//           the base's Hello tag does not verify; no Hello in time; a
//           protocol error); cannot connect (errno, time-out); lost (no
//           authenticated frame in rx_timeout_s, connection closed);
//   LMS     streaming; cannot open the device; the device vanished; no
//           answer at any probed rate; no scan telegram (NoData); a fault
//           (the sensor refused the configuration or reports an error);
//           the sensor's 0x32 error list as the start-up read it (once,
//           before a device-error refusal it explains, and again only when
//           a later start-up reads a different list);
//   drives  operational; bring-up failed (which nodes, SDO counters);
//           halted (heartbeat loss, drive fault, bus-off, no data);
//           bus-off; no process data; waiting for heartbeats.
// It is a pure observer: each on_*() compares what it is given (states and
// counters of LinkClient, its driver, the LMS session and driver, the base
// controller) with what it saw last, works out the reason from which
// counter moved, and adds a line to the EventLog only when the reason
// differs from the one it reported last. Retries that fail the same way
// are therefore one line, and a recovery is one line.
//
// Memory: the counters it last saw, the error list it last logged and two
// short names, about 350 bytes.
// Every call O(1); no allocation after configure(), no exceptions.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "offboard_link/driver/link_client_driver.hpp"
#include "offboard_link/link_client.hpp"
#include "onboard/app/event_log.hpp"
#include "onboard/base/base_status.hpp"
#include "onboard/sick/lms_driver.hpp"

namespace nbvscout::app {

class HealthLog {
 public:
  struct Settings {
    double connect_timeout_s = 2.0;
    double handshake_timeout_s = 2.0;
    double rx_timeout_s = 3.0;
    double reopen_interval_s = 0.25;
    double nodata_periods = 3.0;
    double fault_retry_s = 5.0;
  };

  // Start-up: the base's address and the LMS device, as they appear in the lines.
  void configure(std::string_view server, std::string_view device, const Settings& settings) noexcept;

  void on_link(const link::LinkClient& client, const link::LinkClientDriver& driver, EventLog& log) noexcept;
  void on_sensor(const sick::LmsDriver& driver, EventLog& log) noexcept;
  void on_drives(const base::BaseStatus& status, EventLog& log) noexcept;

 private:
  enum class LinkReason : std::uint8_t {
    kNone, kUp, kConnectFailed, kConnectTimeout, kHandshakeTimeout, kClosedInHandshake, kBadBaseTag, kProtocol,
    kRxTimeout, kLost,
  };
  enum class SensorReason : std::uint8_t { kNone, kStreaming, kCannotOpen, kVanished, kNoAnswer, kNoData, kFault };
  enum class DrivesReason : std::uint8_t {
    kNone, kUp, kBringUpFailed, kHalted, kBusOff, kNoData, kReconnecting,
  };

  void log_errors(const sick::LmsSession& session, EventLog& log) noexcept;
  void log_link(LinkReason r, const link::LinkClient& client, const link::LinkClientDriver& driver,
                EventLog& log) noexcept;

  std::array<char, 64> server_{};
  std::array<char, 128> device_{};
  Settings settings_{};

  LinkReason link_reported_ = LinkReason::kNone;
  link::LinkClient::State link_state_ = link::LinkClient::State::kUnconfigured;
  link::LinkClient::Counters link_seen_{};
  link::LinkClientDriver::Counters driver_seen_{};

  SensorReason sensor_reported_ = SensorReason::kNone;
  sick::LmsDriver::Counters sensor_seen_{};
  std::uint64_t error_lists_seen_ = 0;  // LmsSession::Counters::error_lists
  bool errors_logged_ = false;
  std::array<sick::LmsError, sick::LmsSession::kMaxLoggedErrors> errors_{};  // the list last logged
  std::size_t error_count_ = 0;

  DrivesReason drives_reported_ = DrivesReason::kNone;
  base::HaltReason halt_reported_ = base::HaltReason::kNone;
};

}  // namespace nbvscout::app
