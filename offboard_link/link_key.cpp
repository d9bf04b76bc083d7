#include "offboard_link/link_key.hpp"

#include <sodium.h>

namespace nbvscout::link {

static_assert(LinkKey::kBytes == crypto_auth_KEYBYTES);

LinkKey::LinkKey(std::span<const std::uint8_t, kBytes> bytes) noexcept {
  for (std::size_t i = 0; i < kBytes; ++i) bytes_[i] = bytes[i];
}

LinkKey::~LinkKey() { sodium_memzero(bytes_.data(), bytes_.size()); }

bool LinkKey::parse_hex(std::string_view text) noexcept {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ' ||
                           text.back() == '\t')) {
    text.remove_suffix(1);
  }
  if (text.size() != 2 * kBytes) return false;
  std::array<std::uint8_t, kBytes> parsed{};
  std::size_t length = 0;
  const char* end = nullptr;
  const int rc = sodium_hex2bin(parsed.data(), parsed.size(), text.data(), text.size(), nullptr, &length, &end);
  const bool ok = rc == 0 && length == kBytes && end == text.data() + text.size();
  if (ok) bytes_ = parsed;
  sodium_memzero(parsed.data(), parsed.size());
  return ok;
}

}  // namespace nbvscout::link
