#include "sim/world/image_file.hpp"

#include <png.h>

#include <cctype>

#include "sim/world/map_file.hpp"
#include "sim/world/occupancy_grid.hpp"

namespace nbvscout::world {

namespace {

std::optional<Image> read_png(const std::string& data, const std::filesystem::path& path, std::string& error) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&png, data.data(), data.size()) == 0) {
    error = path.string() + ": " + png.message;
    return std::nullopt;
  }
  const bool color = (png.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = color ? (alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB) : (alpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY);
  if (png.width < 1 || png.height < 1 || png.width > kMaxGridSide || png.height > kMaxGridSide) {
    error = path.string() + ": PNG of " + std::to_string(png.width) + " x " + std::to_string(png.height) +
            " pixels (width and height 1..65535 expected)";
    png_image_free(&png);
    return std::nullopt;
  }
  if (std::size_t{png.width} * std::size_t{png.height} > kMaxGridCells) {
    error = path.string() + ": PNG of " + std::to_string(png.width) + " x " + std::to_string(png.height) +
            " pixels, over the limit of " + std::to_string(kMaxGridCells) + " pixels";
    png_image_free(&png);
    return std::nullopt;
  }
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
  if (!w || !h || !maxval || *w <= 0 || *h <= 0 || *maxval <= 0 || *maxval > 65535 || *w > kMaxGridSide ||
      *h > kMaxGridSide) {
    const auto shown = [](const std::optional<long>& v) { return v ? std::to_string(*v) : std::string("?"); };
    error = path.string() + ": bad PGM header: " + shown(w) + " x " + shown(h) + ", maxval " + shown(maxval) +
            " (width, height and maxval 1..65535 expected)";
    return std::nullopt;
  }
  const std::size_t count = static_cast<std::size_t>(*w) * static_cast<std::size_t>(*h);
  // The header is checked against the file before anything is allocated: a
  // binary raster needs 1 or 2 bytes a pixel, a text one a digit and a
  // separator a pixel (the last one's separator may be missing).
  if (binary) header.skip(1);  // the single white-space byte after maxval
  const std::size_t have = data.size() > header.pos() ? data.size() - header.pos() : 0;
  const std::size_t bytes = *maxval > 255 ? 2 : 1;
  const std::size_t need = binary ? count * bytes : 2 * count - 1;
  if (have < need) {
    error = path.string() + ": PGM raster truncated: the header says " + std::to_string(*w) + " x " +
            std::to_string(*h) + " pixels, " + (binary ? "" : "at least ") + std::to_string(need) +
            " bytes, and the file holds " + std::to_string(have);
    return std::nullopt;
  }
  if (count > kMaxGridCells) {
    error = path.string() + ": PGM of " + std::to_string(*w) + " x " + std::to_string(*h) +
            " pixels, over the limit of " + std::to_string(kMaxGridCells) + " pixels";
    return std::nullopt;
  }
  Image image;
  image.width = static_cast<int>(*w);
  image.height = static_cast<int>(*h);
  image.channels = 1;
  image.pixels.resize(count);
  const auto scale = [&](long v) { return static_cast<std::uint8_t>((v * 255 + *maxval / 2) / *maxval); };
  if (binary) {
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
  const std::optional<std::string> file = read_map_file(path, "image", error);
  if (!file) return std::nullopt;
  const std::string& data = *file;
  if (data.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(data.data()), 0, 8) == 0) {
    return read_png(data, path, error);
  }
  if (data.size() >= 3 && data[0] == 'P' && (data[1] == '5' || data[1] == '2')) return read_pgm(data, path, error);
  error = path.string() + ": neither PNG nor PGM (P5/P2)";
  return std::nullopt;
}

}  // namespace nbvscout::world
