#include "escort/core/map_generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "escort/core/error.hpp"
#include "escort/core/rng.hpp"

namespace escort {
namespace {

struct Perlin {
  std::array<int, 512> p{};
  explicit Perlin(std::uint64_t seed) {
    SplitMix rng{seed * 0x2545F4914F6CDD1DULL + 7};
    std::array<int, 256> perm{};
    for (int i = 0; i < 256; ++i) perm[i] = i;
    for (int i = 255; i > 0; --i) std::swap(perm[i], perm[rng.next() % (i + 1)]);
    for (int i = 0; i < 512; ++i) p[i] = perm[i & 255];
  }
  static double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
  static double grad(int h, double x, double y) {
    switch (h & 7) {
      case 0:
        return x + y;
      case 1:
        return -x + y;
      case 2:
        return x - y;
      case 3:
        return -x - y;
      case 4:
        return x;
      case 5:
        return -x;
      case 6:
        return y;
      default:
        return -y;
    }
  }
  // floor() of a coordinate, which is never negative here: a truncation, the same value without
  // a libm call (four octaves for each of the map's cells).
  static double floorNonNegative(double v) {
    return v >= 0 ? static_cast<double>(static_cast<long long>(v)) : std::floor(v);
  }
  double noise(double x, double y) const {  // about [-1, 1]
    const double fx = floorNonNegative(x), fy = floorNonNegative(y);
    const int xi = static_cast<int>(fx) & 255, yi = static_cast<int>(fy) & 255;
    const double xf = x - fx, yf = y - fy;
    const double u = fade(xf), v = fade(yf);
    const int aa = p[p[xi] + yi], ab = p[p[xi] + yi + 1], ba = p[p[xi + 1] + yi], bb = p[p[xi + 1] + yi + 1];
    const double x1 = std::lerp(grad(aa, xf, yf), grad(ba, xf - 1, yf), u);
    const double x2 = std::lerp(grad(ab, xf, yf - 1), grad(bb, xf - 1, yf - 1), u);
    return std::lerp(x1, x2, v);
  }
  double fractal(double x, double y) const {
    double sum = 0, amp = 1, norm = 0, f = 1;
    for (int o = 0; o < 4; ++o, amp *= 0.5, f *= 2) {
      sum += amp * noise(x * f, y * f);
      norm += amp;
    }
    return std::clamp(0.5 + 0.5 * sum / norm * 1.4, 0.0, 1.0);
  }
};

struct Rect {
  int x0, y0, x1, y1;  // inclusive
};

// The map being built, in a frame where the long axis is y ("along") and the short axis x
// ("across"): start at along = 0, goal at along = L - 1; transposed at the end when the map is
// wider than tall.
struct Frame {
  int across, along;  // cells
  Grid<std::uint8_t> street, obstacle;
  Frame(int a, int l) : across(a), along(l), street(a, l, 0), obstacle(a, l, 0) {}
  // Sets the cells of @p r (clipped to the frame) in @p g.
  void paint(Grid<std::uint8_t>& g, Rect r) const {
    r.x0 = std::max(r.x0, 0), r.y0 = std::max(r.y0, 0);
    r.x1 = std::min(r.x1, across - 1), r.y1 = std::min(r.y1, along - 1);
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) g(x, y) = 1;
  }
};

void checkSize(const char* what, int v) {
  if (v < 16 || v > 8000)
    throw ConfigError(std::string("map.") + what + " = " + std::to_string(v) + " is out of range [16, 8000] cells");
}

// Cross streets: full-width bands across the long axis, about street_spacing apart. Returns their
// middles (along).
std::vector<int> paintCrossStreets(Frame& f, double spacing, int side_w, SplitMix& rng) {
  std::vector<int> cross;
  for (double at = spacing * (0.4 + 0.4 * rng.uniform()); at < f.along - side_w;
       at += spacing * (0.6 + 0.8 * rng.uniform()))
    cross.push_back(static_cast<int>(at));
  for (int c : cross) f.paint(f.street, {0, c - side_w, f.across - 1, c + side_w});
  return cross;
}

// The main street: from the middle of the start edge to the middle of the goal edge, a run along
// the long axis that jogs sideways at each cross street. It touches every cross street, so the
// whole network is connected, and with it the route from start to goal.
void paintMainStreet(Frame& f, const std::vector<int>& cross, int main_w, SplitMix& rng) {
  const int A = f.across, L = f.along;
  int x = A / 2, y = 0;
  std::vector<int> stops = cross;
  stops.push_back(L - 1);
  for (int stop : stops) {
    f.paint(f.street, {x - main_w, y, x + main_w, stop});
    y = stop;
    const int nx = (stop == L - 1) ? A / 2 : rng.range(main_w + 2, A - main_w - 3);
    f.paint(f.street, {std::min(x, nx) - main_w, y - main_w, std::max(x, nx) + main_w, y + main_w});
    x = nx;
  }
  f.paint(f.street, {A / 2 - main_w, L - 1 - main_w, A / 2 + main_w, L - 1});
}

// Side streets: along-axis links between two consecutive cross streets.
void paintSideStreets(Frame& f, const std::vector<int>& cross, int side_w, SplitMix& rng) {
  for (std::size_t i = 0; i + 1 < cross.size(); ++i) {
    if (rng.uniform() < 0.55) {
      const int x = rng.range(side_w + 1, f.across - side_w - 2);
      f.paint(f.street, {x - side_w, cross[i], x + side_w, cross[i + 1]});
    }
  }
}

// Where nothing may be built: within `margin` of a street, and the start and goal edges.
Grid<std::uint8_t> keepOutArea(const Frame& f, int margin) {
  const int A = f.across, L = f.along;
  Grid<std::uint8_t> keep_out(A, L, 0);
  // cv::Mat wraps the bytes without a copy and takes no pointer to const; src is only read.
  const cv::Mat src(L, A, CV_8UC1, const_cast<std::uint8_t*>(f.street.data()));
  cv::Mat dst(L, A, CV_8UC1, keep_out.data());
  cv::dilate(src, dst, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * margin + 1, 2 * margin + 1)));
  f.paint(keep_out, {0, 0, A - 1, margin});
  f.paint(keep_out, {0, L - 1 - margin, A - 1, L - 1});
  return keep_out;
}

// Buildings: rectangles outside the keep-out area, until building_density of the map is covered,
// so that streets stay open for a robot of radius `clearance`.
void placeBuildings(Frame& f, Grid<std::uint8_t>& keep_out, int margin, double density, SplitMix& rng) {
  const int A = f.across, L = f.along;
  const double target = density * A * L;
  double covered = 0;
  const int attempts = static_cast<int>(30 * target / 300) + 200;
  for (int attempt = 0; attempt < attempts && covered < target; ++attempt) {
    const int w = rng.range(6, std::max(7, std::min(40, A / 3)));
    const int h = rng.range(6, std::max(7, std::min(40, L / 3)));
    const int x0 = rng.range(0, std::max(0, A - w)), y0 = rng.range(0, std::max(0, L - h));
    bool free = true;
    for (int y = y0; y < y0 + h && free; ++y)
      for (int x = x0; x < x0 + w && free; ++x)
        if (!keep_out.inside(x, y) || keep_out(x, y) || f.obstacle(x, y)) free = false;
    if (!free) continue;
    f.paint(f.obstacle, {x0, y0, x0 + w - 1, y0 + h - 1});
    // Keep a gap of `margin` around every building so that the off-street ground stays connected.
    f.paint(keep_out, {x0 - margin, y0 - margin, x0 + w - 1 + margin, y0 + h - 1 + margin});
    covered += w * h;
  }
}

// Trees: small clusters of 1-3 cell discs, outside the keep-out area.
void plantTrees(Frame& f, const Grid<std::uint8_t>& keep_out, double density, SplitMix& rng) {
  const int clusters = static_cast<int>(density * f.across * f.along);
  for (int c = 0; c < clusters; ++c) {
    const int cx = rng.range(0, f.across - 1), cy = rng.range(0, f.along - 1), n = rng.range(2, 6);
    for (int t = 0; t < n; ++t) {
      const int tx = cx + rng.range(-5, 5), ty = cy + rng.range(-5, 5), r = rng.range(0, 1);
      for (int y = ty - r; y <= ty + r; ++y)
        for (int x = tx - r; x <= tx + r; ++x)
          if (keep_out.inside(x, y) && !keep_out(x, y)) f.obstacle(x, y) = 1;
    }
  }
}

// The paper's encoding with Perlin heights, in the map's own orientation.
Grid<std::uint8_t> encodeHeights(const Frame& f, const MapGeneratorParams& prm, bool tall) {
  const Perlin noise(prm.seed);
  Grid<std::uint8_t> cells(prm.width, prm.height, 0);
  for (int y = 0; y < f.along; ++y)
    for (int x = 0; x < f.across; ++x) {
      std::uint8_t v = kObstacle;  // an obstacle has no height
      if (!f.obstacle(x, y)) {
        const double h = noise.fractal(x / prm.noise_scale, y / prm.noise_scale);
        v = f.street(x, y) ? encodeStreet(h) : encodeOffStreet(h);
      }
      if (tall)
        cells(x, y) = v;
      else
        cells(y, x) = v;
    }
  return cells;
}

}  // namespace

MapGeneratorParams mapGeneratorParams(const Config& c) {
  MapGeneratorParams p;
  p.width = static_cast<int>(c.getInt("map.width"));
  p.height = static_cast<int>(c.getInt("map.height"));
  p.seed = static_cast<std::uint64_t>(c.getInt("mission.seed"));
  p.street_spacing = c.getDouble("map.street_spacing");
  p.building_density = c.getDouble("map.building_density");
  p.tree_density = c.getDouble("map.tree_density");
  p.clearance = static_cast<int>(c.getInt("convoy.size"));
  p.main_street = c.getBool("map.main_street");
  return p;
}

double perlin(double x, double y, std::uint64_t seed) { return Perlin(seed).fractal(x, y); }

TerrainMap generateMap(const MapGeneratorParams& prm) {
  checkSize("width", prm.width);
  checkSize("height", prm.height);
  const bool tall = prm.height >= prm.width;
  Frame f(tall ? prm.width : prm.height, tall ? prm.height : prm.width);
  SplitMix rng{prm.seed ^ 0xE5C0A7ULL};
  const int main_w = std::clamp(f.across / 30, 3, 9);  // street half-widths grow a little with the map
  const int side_w = std::max(2, main_w - 1);
  const std::vector<int> cross = paintCrossStreets(f, prm.street_spacing, side_w, rng);
  if (prm.main_street) paintMainStreet(f, cross, main_w, rng);
  paintSideStreets(f, cross, side_w, rng);
  const int margin = prm.clearance + 2;
  Grid<std::uint8_t> keep_out = keepOutArea(f, margin);
  placeBuildings(f, keep_out, margin, prm.building_density, rng);
  const Grid<std::uint8_t> buildings = f.obstacle;
  plantTrees(f, keep_out, prm.tree_density, rng);
  TerrainMap map;
  map.cells = encodeHeights(f, prm, tall);
  // Cannot fail: both short edges are kept free of buildings and trees.
  auto ends = findEndpoints(map.cells);
  if (!prm.main_street && !hasRoute(map.cells, ends->first, ends->second, prm.clearance)) {
    // Trees may close the gaps that buildings leave; buildings alone cannot (placeBuildings).
    f.obstacle = buildings;
    map.cells = encodeHeights(f, prm, tall);
    ends = findEndpoints(map.cells);
  }
  map.start = ends->first;
  map.goal = ends->second;
  return map;
}

}  // namespace escort
