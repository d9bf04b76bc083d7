// Writes the shipped demo floor plan, office.pgm + office.yaml (ROS
// map_server format), into the folder given as the only argument.
//
// The office is 20 m x 14 m inside 0.2 m outer walls: an east-west corridor
// 2 m wide, three rooms north of it and two south, each with a 1 m door onto
// the corridor; the south-west room has a 45 deg chamfered corner and a
// 30 deg diagonal partition, the north-east room a 1 m x 0.6 m table. 0.5 m
// of unknown surrounds the building. 0.05 m per pixel, origin (0, 0) at the
// lower-left corner of the image.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

constexpr double kResolution = 0.05;  // metres per pixel
constexpr double kMargin = 0.5;       // unknown border, metres
constexpr double kWidth = 20.0 + 0.4 + 2 * kMargin;
constexpr double kHeight = 14.0 + 0.4 + 2 * kMargin;
constexpr unsigned char kFree = 254;
constexpr unsigned char kWall = 0;
constexpr unsigned char kUnknown = 205;

class Canvas {
 public:
  Canvas()
      : w_(static_cast<int>(std::lround(kWidth / kResolution))), h_(static_cast<int>(std::lround(kHeight / kResolution))),
        px_(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_), kUnknown) {}

  // Paints every pixel whose centre satisfies inside(x, y) (metres, building
  // frame: the inner lower-left corner of the outer wall is (0, 0)).
  template <typename F>
  void paint(unsigned char value, F inside) {
    for (int row = 0; row < h_; ++row) {
      for (int col = 0; col < w_; ++col) {
        const double x = (col + 0.5) * kResolution - kMargin - 0.2;
        const double y = (h_ - row - 0.5) * kResolution - kMargin - 0.2;
        if (inside(x, y)) px_[static_cast<std::size_t>(row) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(col)] = value;
      }
    }
  }
  void box(unsigned char value, double x0, double y0, double x1, double y1) {
    paint(value, [=](double x, double y) { return x >= x0 && x < x1 && y >= y0 && y < y1; });
  }
  // A wall of thickness t along the segment (x0, y0) - (x1, y1).
  void wall(double x0, double y0, double x1, double y1, double t) {
    paint(kWall, [=](double x, double y) {
      const double ex = x1 - x0;
      const double ey = y1 - y0;
      const double len2 = ex * ex + ey * ey;
      const double s = ((x - x0) * ex + (y - y0) * ey) / len2;
      if (s < 0.0 || s > 1.0) return false;
      return std::abs((x - x0) * ey - (y - y0) * ex) / std::sqrt(len2) <= 0.5 * t;
    });
  }
  bool write(const std::string& path) const {
    std::ofstream out(path, std::ios::binary);
    out << "P5\n# nbvscout demo office, sim/world/maps/make_office_map.cpp\n" << w_ << " " << h_ << "\n255\n";
    out.write(reinterpret_cast<const char*>(px_.data()), static_cast<std::streamsize>(px_.size()));
    return static_cast<bool>(out);
  }

 private:
  int w_;
  int h_;
  std::vector<unsigned char> px_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_FOLDER\n", argv[0]);
    return 2;
  }
  const std::string folder = argv[1];
  Canvas c;
  c.box(kWall, -0.2, -0.2, 20.2, 14.2);  // outer walls
  c.box(kFree, 0.0, 0.0, 20.0, 14.0);
  // Corridor walls (y = 6 and y = 8, 0.1 m thick) with one door per room.
  c.box(kWall, 0.0, 5.95, 20.0, 6.05);
  c.box(kWall, 0.0, 7.95, 20.0, 8.05);
  c.box(kFree, 3.5, 5.9, 4.5, 6.1);    // south-west room door
  c.box(kFree, 14.0, 5.9, 15.0, 6.1);  // south-east room door
  c.box(kFree, 2.5, 7.9, 3.5, 8.1);    // north rooms' doors
  c.box(kFree, 9.5, 7.9, 10.5, 8.1);
  c.box(kFree, 16.0, 7.9, 17.0, 8.1);
  // Partitions between rooms.
  c.box(kWall, 8.95, 0.0, 9.05, 6.0);
  c.box(kWall, 6.45, 8.0, 6.55, 14.0);
  c.box(kWall, 13.45, 8.0, 13.55, 14.0);
  // South-west room: chamfered corner and a 30 deg partition.
  c.paint(kWall, [](double x, double y) { return x + y < 1.5; });
  c.wall(4.0, 1.0, 4.0 + 3.0 * std::cos(M_PI / 6.0), 1.0 + 3.0 * std::sin(M_PI / 6.0), 0.1);
  // North-east room: a table.
  c.box(kWall, 16.0, 10.5, 17.0, 11.1);
  if (!c.write(folder + "/office.pgm")) return 1;
  std::ofstream yaml(folder + "/office.yaml");
  yaml << "image: office.pgm\nresolution: 0.05\norigin: [-0.7, -0.7, 0.0]\nnegate: 0\n"
          "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return yaml ? 0 : 1;
}
