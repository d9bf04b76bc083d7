// AccessPolicy: who may use the navigation monitor, decided per HTTP request
// as Jupyter does. A random access token per run (256 bits from libsodium's
// randombytes, or a fixed one from the configuration) is printed in the URL
// the program logs; GET /?token=T exchanges it for an HttpOnly,
// SameSite=Strict session cookie and redirects to the clean URL. Every /api
// and /events request then needs that cookie, or the header
// `Authorization: token T` (scripts). On top of that, because a page from
// any other site can send "simple" requests and cookies travel between
// ports of one host:
//   - the Host header must name this server (localhost, 127.0.0.1, [::1],
//     the listen address or a configured name, with this port): a DNS
//     rebinding attack arrives with a foreign Host;
//   - an Origin, when present, must be this server's own origin
//     (scheme://Host); a POST without Origin is accepted only with the
//     Authorization header (browsers always send Origin on a POST);
//   - a POST must be `Content-Type: application/json`, which no page from
//     another origin can send without a CORS preflight (that this server
//     never grants).
// The session cookie is a hash of the token (BLAKE2b with a fixed
// personal string), so it is not the token, is the same for every browser
// and survives a restart with a fixed token; its name carries the port, so
// two monitors on one host do not overwrite each other's cookie.
// Comparisons of secrets are constant-time (sodium_memcmp).
//
// Memory: the token, the cookie and the allowed Host names. Complexity:
// O(headers' length) per request.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace nbvscout::monitor {

// What a request carries that the policy looks at (empty: absent).
struct AccessRequest {
  std::string_view method;
  std::string_view host;
  std::string_view origin;
  std::string_view authorization;
  std::string_view cookie;
  std::string_view content_type;
  bool has_origin = false;
};

struct AccessDecision {
  int status = 0;  // 0: allowed; else 401, 403 or 415
  std::string message;
};

class AccessPolicy {
 public:
  // `token` empty: a random one. `names`: host names besides the loopback ones.
  AccessPolicy(std::string token, std::uint16_t port, bool tls, const std::vector<std::string>& names);

  [[nodiscard]] const std::string& token() const noexcept { return token_; }
  [[nodiscard]] const std::string& cookie_name() const noexcept { return cookie_name_; }
  // The Set-Cookie header value that opens a session.
  [[nodiscard]] std::string set_cookie() const;

  [[nodiscard]] bool host_allowed(std::string_view host) const;
  [[nodiscard]] bool token_matches(std::string_view candidate) const;
  // The request's session cookie or Authorization header is valid.
  [[nodiscard]] bool has_session(const AccessRequest& r) const;
  // For /api and /events: allowed (status 0), or why not.
  [[nodiscard]] AccessDecision check_api(const AccessRequest& r) const;

  // 32 random bytes as 64 lower-case hex digits.
  [[nodiscard]] static std::string random_token();

 private:
  [[nodiscard]] bool equal_secret(std::string_view a, const std::string& b) const;
  [[nodiscard]] std::string_view cookie_value(std::string_view cookies) const;

  std::string token_;
  std::string session_;
  std::string cookie_name_;
  bool tls_;
  std::vector<std::string> hosts_;  // "name:port" (and "name" on the scheme's default port)
};

}  // namespace nbvscout::monitor
