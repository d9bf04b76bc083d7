#include "offboard/monitor/access_policy.hpp"

#include <sodium.h>

#include <algorithm>
#include <array>
#include <cctype>

namespace nbvscout::monitor {

namespace {

std::string to_hex(const unsigned char* bytes, std::size_t n) {
  std::string hex(2 * n + 1, '\0');
  sodium_bin2hex(hex.data(), hex.size(), bytes, n);
  hex.pop_back();
  return hex;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

bool is_wildcard(std::string_view name) { return name == "0.0.0.0" || name == "::" || name == "[::]"; }

}  // namespace

AccessPolicy::AccessPolicy(std::string token, std::uint16_t port, bool tls, const std::vector<std::string>& names)
    : token_(token.empty() ? random_token() : std::move(token)),
      cookie_name_("nbvscout_monitor_" + std::to_string(port)),
      tls_(tls) {
  const std::string personal = "nbvscout monitor session cookie:" + token_;
  std::array<unsigned char, 32> digest{};
  crypto_generichash(digest.data(), digest.size(), reinterpret_cast<const unsigned char*>(personal.data()),
                     personal.size(), nullptr, 0);
  session_ = to_hex(digest.data(), digest.size());
  std::vector<std::string> all{"localhost", "127.0.0.1", "[::1]"};
  for (const std::string& n : names) {
    if (n.empty() || is_wildcard(n)) continue;  // a wildcard listen address is no Host name
    // A bare IPv6 address (the listen address "::1", say) is written in brackets in a Host header.
    all.push_back(n.find(':') != std::string::npos && n.front() != '[' ? "[" + n + "]" : n);
  }
  const std::uint16_t default_port = tls ? 443 : 80;
  for (const std::string& n : all) {
    hosts_.push_back(n + ":" + std::to_string(port));
    if (port == default_port) hosts_.push_back(n);
  }
}

std::string AccessPolicy::random_token() {
  std::array<unsigned char, 32> bytes{};
  randombytes_buf(bytes.data(), bytes.size());
  std::string hex = to_hex(bytes.data(), bytes.size());
  sodium_memzero(bytes.data(), bytes.size());
  return hex;
}

std::string AccessPolicy::set_cookie() const {
  return cookie_name_ + "=" + session_ + "; Path=/; HttpOnly; SameSite=Strict" + (tls_ ? "; Secure" : "");
}

bool AccessPolicy::host_allowed(std::string_view host) const {
  return std::any_of(hosts_.begin(), hosts_.end(), [&](const std::string& h) { return iequals(h, host); });
}

bool AccessPolicy::equal_secret(std::string_view a, const std::string& b) const {
  return a.size() == b.size() && sodium_memcmp(a.data(), b.data(), b.size()) == 0;
}

bool AccessPolicy::token_matches(std::string_view candidate) const { return equal_secret(candidate, token_); }

std::string_view AccessPolicy::cookie_value(std::string_view cookies) const {
  while (!cookies.empty()) {
    const std::size_t end = std::min(cookies.find(';'), cookies.size());
    const std::string_view pair = trim(cookies.substr(0, end));
    const std::size_t eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == cookie_name_) return pair.substr(eq + 1);
    cookies.remove_prefix(std::min(end + 1, cookies.size()));
  }
  return {};
}

bool AccessPolicy::has_session(const AccessRequest& r) const {
  const std::string_view auth = trim(r.authorization);
  if (!auth.empty()) return auth.size() > 6 && iequals(auth.substr(0, 6), "token ") && token_matches(trim(auth.substr(6)));
  const std::string_view cookie = cookie_value(r.cookie);
  return !cookie.empty() && equal_secret(cookie, session_);
}

AccessDecision AccessPolicy::check_api(const AccessRequest& r) const {
  if (!host_allowed(r.host)) return {403, "Host '" + std::string(r.host) + "' is not this monitor"};
  const bool by_header = !trim(r.authorization).empty();
  if (!by_header && cookie_value(r.cookie).empty()) {
    return {401, "not signed in: open the monitor URL with ?token=... that nbvscout-nbv printed"};
  }
  if (!has_session(r)) return {403, by_header ? "wrong token" : "the session cookie is not this run's"};
  const bool post = r.method == "POST";
  if (r.has_origin) {
    const std::string own = std::string(tls_ ? "https://" : "http://") + std::string(r.host);
    if (!iequals(r.origin, own)) return {403, "requests from " + std::string(r.origin) + " are not allowed"};
  } else if (post && !by_header) {
    return {403, "a POST with the session cookie must carry this monitor's Origin"};
  }
  if (post) {
    std::string_view type = r.content_type.substr(0, std::min(r.content_type.find(';'), r.content_type.size()));
    type = trim(type);
    if (!iequals(type, "application/json")) return {415, "the body must be Content-Type: application/json"};
  }
  return {};
}

}  // namespace nbvscout::monitor
