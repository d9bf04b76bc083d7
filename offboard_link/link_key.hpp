// LinkKey: the link's 32-byte pre-shared key for libsodium crypto_auth
// (HMAC-SHA512-256). It is wiped (sodium_memzero) when destroyed. Parsing
// takes exactly 64 hex digits, optionally followed by whitespace, which is
// the key file format (offboard_link/driver/key_file.hpp reads the file).
//
// Memory: 32 bytes inline. O(1) per call.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace nbvscout::link {

class LinkKey {
 public:
  static constexpr std::size_t kBytes = 32;  // crypto_auth_KEYBYTES

  LinkKey() noexcept = default;
  explicit LinkKey(std::span<const std::uint8_t, kBytes> bytes) noexcept;
  LinkKey(const LinkKey&) noexcept = default;
  LinkKey& operator=(const LinkKey&) noexcept = default;
  ~LinkKey();

  // False (key unchanged) unless `text` is 64 hex digits plus optional whitespace.
  [[nodiscard]] bool parse_hex(std::string_view text) noexcept;
  [[nodiscard]] std::span<const std::uint8_t, kBytes> bytes() const noexcept { return bytes_; }

 private:
  std::array<std::uint8_t, kBytes> bytes_{};
};

}  // namespace nbvscout::link
