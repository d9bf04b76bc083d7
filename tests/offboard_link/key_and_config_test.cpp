// The key file's permission and format checks, and config/link.yaml.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "offboard_link/driver/key_file.hpp"
#include "offboard_link/link_config.hpp"

namespace nbvscout {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "nbvscout-link-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  [[nodiscard]] const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& text, fs::perms mode) const {
    const fs::path p = path_ / name;
    std::ofstream(p) << text;
    fs::permissions(p, mode);
    return p;
  }

 private:
  fs::path path_;
};

const std::string kHexKey = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff\n";
constexpr fs::perms kOwnerRw = fs::perms::owner_read | fs::perms::owner_write;

TEST(KeyFile, LoadsAnOwnerOnlyKey) {
  TempDir dir;
  const fs::path p = dir.write("link.key", kHexKey, kOwnerRw);
  link::LinkKey key;
  std::string message;
  ASSERT_EQ(link::load_key_file(p, key, message), link::KeyFileError::kOk) << message;
  EXPECT_EQ(key.bytes()[1], 0x11);
  EXPECT_EQ(key.bytes()[31], 0xFF);
}

TEST(KeyFile, RefusesAKeyOthersCanRead) {
  TempDir dir;
  for (const fs::perms extra : {fs::perms::group_read, fs::perms::others_read, fs::perms::group_write}) {
    const fs::path p = dir.write("link.key", kHexKey, kOwnerRw | extra);
    link::LinkKey key;
    std::string message;
    EXPECT_EQ(link::load_key_file(p, key, message), link::KeyFileError::kTooPermissive);
    EXPECT_NE(message.find("chmod 600"), std::string::npos) << message;
    EXPECT_NE(message.find(p.string()), std::string::npos) << message;
  }
}

TEST(KeyFile, RefusesMissingMalformedAndNonRegularFiles) {
  TempDir dir;
  link::LinkKey key;
  std::string message;
  EXPECT_EQ(link::load_key_file(dir.path() / "absent.key", key, message), link::KeyFileError::kCannotOpen);
  EXPECT_EQ(link::load_key_file(dir.write("short.key", "0011", kOwnerRw), key, message), link::KeyFileError::kBadFormat);
  EXPECT_EQ(link::load_key_file(dir.write("long.key", std::string(300, 'a'), kOwnerRw), key, message),
            link::KeyFileError::kBadFormat);
  fs::create_directory(dir.path() / "d.key");
  fs::permissions(dir.path() / "d.key", fs::perms::owner_all);
  EXPECT_EQ(link::load_key_file(dir.path() / "d.key", key, message), link::KeyFileError::kNotRegularFile);
}

// issue 13: a key of 64 zeros parses, but it is no secret (a placeholder
// left in place, or a file filled from /dev/zero): both programs refuse it.
TEST(KeyFile, RefusesAnAllZeroKey) {
  TempDir dir;
  const fs::path p = dir.write("zero.key", std::string(64, '0') + "\n", kOwnerRw);
  link::LinkKey key;
  std::string message;
  EXPECT_EQ(link::load_key_file(p, key, message), link::KeyFileError::kAllZero);
  EXPECT_NE(message.find(p.string()), std::string::npos) << message;
  EXPECT_NE(message.find("all zero"), std::string::npos) << message;
  EXPECT_NE(message.find("/dev/urandom"), std::string::npos) << message;
  // One non-zero bit makes it a key like any other.
  EXPECT_EQ(link::load_key_file(dir.write("one.key", std::string(63, '0') + "1", kOwnerRw), key, message),
            link::KeyFileError::kOk)
      << message;
}

TEST(LinkConfig, TheShippedFileLoads) {
  std::string error;
  const std::optional<link::LinkConfig> c =
      link::load_link_config(fs::path(NBVSCOUT_SOURCE_DIR) / "config/link.yaml", error);
  ASSERT_TRUE(c.has_value()) << error;
  EXPECT_EQ(c->server_port, 47800);
  EXPECT_EQ(c->ring_models, 1024U);
  EXPECT_EQ(c->key_file, fs::path("/etc/nbvscout/link.key"));
  EXPECT_DOUBLE_EQ(link::to_seconds(c->client.rx_timeout), 3.0);
  EXPECT_DOUBLE_EQ(c->client.limits.max_speed_m_s, 0.5);
  EXPECT_EQ(c->client.limits.max_averaging, 250);
  EXPECT_DOUBLE_EQ(link::to_seconds(c->server.rx_timeout), 3.0);
  link::ResendRingStorage<4, 8192> s;
  link::ResendRing ring(s);
  link::LinkClient client(link::LinkKey{}, ring, 1);
  EXPECT_EQ(client.configure(c->client), link::ClientConfigError::kOk);
}

TEST(LinkConfig, ErrorsNameTheKey) {
  TempDir dir;
  std::ifstream in(fs::path(NBVSCOUT_SOURCE_DIR) / "config/link.yaml");
  const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = shipped;
    t.replace(t.find(from), from.size(), to);
    return dir.write("link.yaml", t, kOwnerRw);
  };
  std::string error;
  EXPECT_FALSE(link::load_link_config(replaced("  rx_timeout_s: 3.0", ""), error));
  EXPECT_NE(error.find("link.rx_timeout_s: missing"), std::string::npos) << error;
  EXPECT_FALSE(link::load_link_config(replaced("rx_timeout_s: 3.0", "rx_timeout_s: fast"), error));
  EXPECT_NE(error.find("link.rx_timeout_s"), std::string::npos) << error;
  EXPECT_FALSE(link::load_link_config(replaced("status_period_s: 0.5", "status_period_s: 4.0"), error));
  EXPECT_NE(error.find("status_period_s"), std::string::npos) << error;
  EXPECT_FALSE(link::load_link_config(replaced("max_speed_m_s: 0.5", "max_speed_m_s: -1"), error));
  EXPECT_NE(error.find("max_speed_m_s"), std::string::npos) << error;
  EXPECT_FALSE(link::load_link_config(replaced("resend_ring_models: 1024", "resend_ring_models: 100000"), error));
  EXPECT_NE(error.find("resend_ring_models"), std::string::npos) << error;
  const std::optional<link::LinkConfig> rel =
      link::load_link_config(replaced("key_file: /etc/nbvscout/link.key", "key_file: keys/robot.key"), error);
  ASSERT_TRUE(rel.has_value()) << error;
  EXPECT_EQ(rel->key_file, dir.path() / "keys/robot.key");
  EXPECT_FALSE(link::load_link_config(dir.path() / "none.yaml", error));
  EXPECT_NE(error.find("none.yaml"), std::string::npos) << error;
}

}  // namespace
}  // namespace nbvscout
