#include "sim/world/image_file.hpp"

#include <png.h>

#include <cctype>
#include <fstream>
#include <iterator>

namespace nbvscout::world {

namespace {

std::optional<Image> read_png(const std::filesystem::path& path, std::string& error) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    error = path.string() + ": " + png.message;
    return std::nullopt;
  }
  const bool color = (png.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = color ? (alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB) : (alpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY);
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.channels = static_cast<int>(PNG_IMAGE_PIXEL_CHANNELS(png.format));
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) == 0) {
    error = path.string() + ": " + png.message;
    png_image_free(&png);
    return std::nullopt;
  }
  return image;
}

class PgmHeader {
 public:
  explicit PgmHeader(const std::string& data) : data_(data) {}

  // Next decimal number, skipping white space and '#' comments.
  std::optional<long> number() {
    while (pos_ < data_.size()) {
      const auto c = static_cast<unsigned char>(data_[pos_]);
      if (c == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
      } else if (std::isspace(c) != 0) {
        ++pos_;
      } else {
        break;
      }
    }
    long value = 0;
    std::size_t digits = 0;
    while (pos_ < data_.size() && std::isdigit(static_cast<unsigned char>(data_[pos_])) != 0 && digits < 9) {
      value = value * 10 + (data_[pos_] - '0');
      ++pos_;
      ++digits;
    }
    if (digits == 0) return std::nullopt;
    return value;
  }
  [[nodiscard]] std::size_t pos() const noexcept { return pos_; }
  void skip(std::size_t n) noexcept { pos_ += n; }

 private:
  const std::string& data_;
  std::size_t pos_ = 2;
};

std::optional<Image> read_pgm(const std::string& data, const std::filesystem::path& path, std::string& error) {
  const bool binary = data[1] == '5';
  PgmHeader header(data);
  const auto w = header.number();
  const auto h = header.number();
  const auto maxval = header.number();
  if (!w || !h || !maxval || *w <= 0 || *h <= 0 || *maxval <= 0 || *maxval > 65535 || *w > 100000 || *h > 100000) {
    error = path.string() + ": bad PGM header (width, height and maxval 1..65535 expected)";
    return std::nullopt;
  }
  Image image;
  image.width = static_cast<int>(*w);
  image.height = static_cast<int>(*h);
  image.channels = 1;
  const std::size_t count = static_cast<std::size_t>(*w) * static_cast<std::size_t>(*h);
  image.pixels.resize(count);
  const auto scale = [&](long v) { return static_cast<std::uint8_t>((v * 255 + *maxval / 2) / *maxval); };
  if (binary) {
    header.skip(1);  // the single white-space byte after maxval
    const std::size_t bytes = *maxval > 255 ? 2 : 1;
    if (data.size() < header.pos() + count * bytes) {
      error = path.string() + ": PGM raster truncated (" + std::to_string(data.size() - header.pos()) + " of " +
              std::to_string(count * bytes) + " bytes)";
      return std::nullopt;
    }
    const auto* raster = reinterpret_cast<const unsigned char*>(data.data() + header.pos());
    for (std::size_t i = 0; i < count; ++i) {
      const long v = bytes == 2 ? (long{raster[2 * i]} << 8) | raster[2 * i + 1] : long{raster[i]};
      if (v > *maxval) {
        error = path.string() + ": PGM value above maxval at pixel " + std::to_string(i);
        return std::nullopt;
      }
      image.pixels[i] = scale(v);
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      const auto v = header.number();
      if (!v || *v > *maxval) {
        error = path.string() + ": PGM text raster bad or short at pixel " + std::to_string(i);
        return std::nullopt;
      }
      image.pixels[i] = scale(*v);
    }
  }
  return image;
}

}  // namespace

std::optional<Image> read_image(const std::filesystem::path& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open image " + path.string();
    return std::nullopt;
  }
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(data.data()), 0, 8) == 0) {
    return read_png(path, error);
  }
  if (data.size() >= 3 && data[0] == 'P' && (data[1] == '5' || data[1] == '2')) return read_pgm(data, path, error);
  error = path.string() + ": neither PNG nor PGM (P5/P2)";
  return std::nullopt;
}

}  // namespace nbvscout::world
