// The LMS 2xx telegram: layout, limits and an encoder into caller storage.
//
//   STX 0x02 | address | length (u16 LE) | command | data ... | CRC-16 (LE)
//
// The address is 0x00 from host to LMS and 0x80 (+ device address) from LMS
// to host. The length counts the command byte and the data; in replies the
// data ends with the sensor's status byte. The CRC (crc16.hpp) covers STX up
// to the last data byte. Replies carry the request's command + 0x80; a single
// ACK (0x06) or NAK (0x15) byte may precede them.
//
// Memory: encode_telegram writes into the caller's span, never allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace nbvscout::sick {

inline constexpr std::uint8_t kStx = 0x02;
inline constexpr std::uint8_t kAck = 0x06;
inline constexpr std::uint8_t kNak = 0x15;
inline constexpr std::uint8_t kHostToLms = 0x00;
inline constexpr std::uint8_t kLmsToHost = 0x80;
inline constexpr std::uint8_t kReplyBit = 0x80;

// Largest length field the framer accepts (command + data + status).
inline constexpr std::size_t kMaxPayload = 812;
inline constexpr std::size_t kHeaderBytes = 4;  // STX, address, length
inline constexpr std::size_t kCrcBytes = 2;
inline constexpr std::size_t kMaxTelegramBytes = kHeaderBytes + kMaxPayload + kCrcBytes;

// Command bytes (host to LMS). Replies are command | kReplyBit.
namespace command {
inline constexpr std::uint8_t kOperatingMode = 0x20;
inline constexpr std::uint8_t kRequestMeasuredValues = 0x30;
inline constexpr std::uint8_t kStatus = 0x31;
inline constexpr std::uint8_t kErrors = 0x32;
inline constexpr std::uint8_t kType = 0x3A;
inline constexpr std::uint8_t kVariant = 0x3B;
inline constexpr std::uint8_t kReadConfiguration = 0x74;
inline constexpr std::uint8_t kWriteConfiguration = 0x77;
}  // namespace command

// Operating modes (the first data byte of command 0x20).
namespace mode {
inline constexpr std::uint8_t kInstallation = 0x00;  // followed by "SICK_LMS"
inline constexpr std::uint8_t kContinuous = 0x24;
inline constexpr std::uint8_t kStopStreaming = 0x25;
inline constexpr std::uint8_t kMeanValues = 0x26;  // followed by n, replies 0xB6
inline constexpr std::uint8_t kSubrange = 0x27;    // followed by start, stop (u16), replies 0xB7
inline constexpr std::uint8_t kMeanSubrange = 0x28;  // followed by n, start, stop, replies 0xBF
inline constexpr std::uint8_t kBaud38400 = 0x40;
inline constexpr std::uint8_t kBaud9600 = 0x42;
inline constexpr std::uint8_t kBaud500000 = 0x48;
}  // namespace mode

// Reply command bytes.
namespace reply {
inline constexpr std::uint8_t kMeasuredValues = 0xB0;
inline constexpr std::uint8_t kMeanMeasuredValues = 0xB6;
inline constexpr std::uint8_t kSubrangeValues = 0xB7;
inline constexpr std::uint8_t kMeanSubrangeValues = 0xBF;
}  // namespace reply

// A decoded telegram. `data` is everything after the command byte and before
// the CRC (so in replies it ends with the status byte). It views the framer's
// buffer and is valid only while the framer's callback runs.
struct TelegramView {
  std::uint8_t address = 0;
  std::uint8_t command = 0;
  std::span<const std::uint8_t> data;
};

// Writes a complete telegram (header, command, data, CRC) into `out`.
// Returns the number of bytes written, or 0 if `out` is too small or the
// data exceed kMaxPayload.
[[nodiscard]] std::size_t encode_telegram(std::uint8_t address, std::uint8_t command,
                                          std::span<const std::uint8_t> data,
                                          std::span<std::uint8_t> out) noexcept;

}  // namespace nbvscout::sick
