// Issue 13, item 3: the monitor's options around access. A fixed token from
// a file (and the file's checks), extra Host names, HTTPS with a configured
// certificate (a self-signed one made here with the openssl command, the
// client verifying it), and the warning for a monitor that listens beyond
// loopback without TLS.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "offboard/monitor/monitor_server.hpp"

namespace nbvscout::monitor {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "nbvscout-monitor-XXXXXX").string();
    if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const fs::path& path() const noexcept { return path_; }

 private:
  fs::path path_;
};

void write(const fs::path& p, const std::string& text, fs::perms mode) {
  std::ofstream(p) << text;
  fs::permissions(p, mode);
}

const std::string kToken = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff";

TEST(MonitorAccessConfig, AFixedTokenComesFromAnOwnerOnlyFile) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const fs::path good = dir.path() / "token";
  write(good, kToken + "\n", fs::perms::owner_read | fs::perms::owner_write);
  std::string error;
  const auto c = parse_monitor_config("token_file: " + good.string() + "\n", error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->token, kToken);
  MonitorHub hub;
  MonitorConfig config = *c;
  config.port = 0;
  MonitorServer server(hub, config);
  ASSERT_TRUE(server.start(error)) << error;
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/?token=" + kToken);
  httplib::Client client("127.0.0.1", server.port());
  const auto r = client.Get("/api/state", httplib::Headers{{"Authorization", "token " + kToken}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);

  const fs::path open = dir.path() / "open";
  write(open, kToken, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_FALSE(parse_monitor_config("token_file: " + open.string() + "\n", error));
  EXPECT_NE(error.find("chmod 600 " + open.string()), std::string::npos) << error;
  const fs::path short_token = dir.path() / "short";
  write(short_token, "abcd", fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_FALSE(parse_monitor_config("token_file: " + short_token.string() + "\n", error));
  EXPECT_NE(error.find("32 to 128 hex digits"), std::string::npos) << error;
  EXPECT_FALSE(parse_monitor_config("token_file: " + (dir.path() / "missing").string() + "\n", error));
  EXPECT_NE(error.find("missing"), std::string::npos) << error;
}

TEST(MonitorAccessConfig, OptionsAndTheirErrors) {
  std::string error;
  const auto c = parse_monitor_config("max_event_streams: 3\nallowed_hosts: [robot-base.local, '[fe80::1]']\n", error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->max_event_streams, 3U);
  ASSERT_EQ(c->allowed_hosts.size(), 2U);
  EXPECT_EQ(c->allowed_hosts[0], "robot-base.local");
  EXPECT_FALSE(parse_monitor_config("allowed_hosts: [robot-base.local:8080]\n", error));
  EXPECT_NE(error.find("allowed_hosts"), std::string::npos);
  EXPECT_FALSE(parse_monitor_config("tls_cert_file: cert.pem\n", error));
  EXPECT_NE(error.find("both or neither"), std::string::npos);
  EXPECT_FALSE(parse_monitor_config("max_event_streams: 0\n", error));
}

TEST(MonitorAccessConfig, AConfiguredHostNameIsAllowed) {
  MonitorHub hub;
  MonitorConfig config;
  config.port = 0;
  config.allowed_hosts = {"robot-base.local"};
  MonitorServer server(hub, config);
  std::string error;
  ASSERT_TRUE(server.start(error)) << error;
  httplib::Client client("127.0.0.1", server.port());
  const httplib::Headers auth{{"Authorization", "token " + server.token()}};
  httplib::Headers named = auth;
  named.emplace("Host", "robot-base.local:" + std::to_string(server.port()));
  const auto ok = client.Get("/api/state", named);
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  httplib::Headers other = auth;
  other.emplace("Host", "robot-base.local.evil.example:" + std::to_string(server.port()));
  const auto refused = client.Get("/api/state", other);
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 403);
}

TEST(MonitorAccessConfig, ListeningBeyondLoopbackWithoutTlsWarns) {
  MonitorHub hub;
  MonitorConfig config;
  config.port = 0;
  MonitorServer loopback(hub, config);
  std::string error;
  ASSERT_TRUE(loopback.start(error)) << error;
  EXPECT_TRUE(loopback.warnings().empty());
  config.host = "0.0.0.0";
  MonitorServer everywhere(hub, config);
  ASSERT_TRUE(everywhere.start(error)) << error;
  ASSERT_EQ(everywhere.warnings().size(), 1U);
  EXPECT_NE(everywhere.warnings()[0].find("without TLS"), std::string::npos) << everywhere.warnings()[0];
}

TEST(MonitorTls, ServesHttpsWithTheConfiguredCertificate) {
  const fs::path openssl = "/usr/bin/openssl";
  if (!fs::exists(openssl)) GTEST_SKIP() << openssl << " is missing (apt-get install openssl) to make a test certificate";
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const fs::path cert = dir.path() / "cert.pem";
  const fs::path key = dir.path() / "key.pem";
  const std::string make = openssl.string() +
                           " req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 -subj /CN=127.0.0.1"
                           " -addext subjectAltName=IP:127.0.0.1 -keyout " +
                           key.string() + " -out " + cert.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(make.c_str()), 0) << make;
  MonitorHub hub;
  MonitorConfig config;
  config.port = 0;
  config.tls_cert_file = cert;
  config.tls_key_file = key;
  MonitorServer server(hub, config);
  std::string error;
  ASSERT_TRUE(server.start(error)) << error;
  EXPECT_EQ(server.url().rfind("https://127.0.0.1:", 0), 0U) << server.url();
  httplib::SSLClient client("127.0.0.1", server.port());
  client.set_ca_cert_path(cert.c_str());
  client.enable_server_certificate_verification(true);
  client.set_read_timeout(5, 0);
  const auto login = client.Get(("/?token=" + server.token()).c_str());
  ASSERT_TRUE(login) << httplib::to_string(login.error());
  EXPECT_EQ(login->status, 302);
  EXPECT_NE(login->get_header_value("Set-Cookie").find("; Secure"), std::string::npos);
  const auto state = client.Get("/api/state", httplib::Headers{{"Authorization", "token " + server.token()}});
  ASSERT_TRUE(state);
  EXPECT_EQ(state->status, 200);
  EXPECT_EQ(nlohmann::json::parse(state->body)["format"], "nbvscout-monitor");
  // Plain HTTP to the TLS port gets nothing.
  httplib::Client plain("127.0.0.1", server.port());
  plain.set_read_timeout(2, 0);
  const auto clear = plain.Get("/api/state", httplib::Headers{{"Authorization", "token " + server.token()}});
  EXPECT_FALSE(clear && clear->status == 200);
  // A bad certificate file is an error at start.
  MonitorConfig bad = config;
  bad.tls_cert_file = key;
  bad.tls_key_file = cert;
  MonitorServer broken(hub, bad);
  EXPECT_FALSE(broken.start(error));
  EXPECT_NE(error.find("TLS"), std::string::npos) << error;
}

}  // namespace
}  // namespace nbvscout::monitor
