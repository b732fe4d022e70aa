#include "escort/core/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <opencv2/imgproc.hpp>

#include "escort/core/hash.hpp"

namespace escort {

std::uint8_t encodeStreet(double h) {
  return static_cast<std::uint8_t>(128 + std::lround(std::clamp(h, 0.0, 1.0) * 127.0));
}
std::uint8_t encodeOffStreet(double h) {
  return static_cast<std::uint8_t>(1 + std::lround(std::clamp(h, 0.0, 1.0) * 126.0));
}

TerrainStats terrainStats(const Grid<std::uint8_t>& cells) {
  std::size_t counts[3] = {0, 0, 0};
  for (auto v : cells.values()) ++counts[static_cast<int>(traversabilityOf(v))];
  const double n = std::max<std::size_t>(1, cells.size());
  return {counts[2] / n, counts[0] / n, counts[1] / n};
}

double gradientAt(const Grid<std::uint8_t>& cells, Cell c) {
  const double h0 = heightOf(cells[c]);
  auto h = [&](int x, int y) {
    if (!cells.inside(x, y) || isObstacle(cells(x, y))) return h0;
    return heightOf(cells(x, y));
  };
  const double gx = (h(c.x + 1, c.y) - h(c.x - 1, c.y)) / 2.0;
  const double gy = (h(c.x, c.y + 1) - h(c.x, c.y - 1)) / 2.0;
  return std::hypot(gx, gy);
}

std::optional<std::pair<Cell, Cell>> findEndpoints(const Grid<std::uint8_t>& cells) {
  const bool tall = cells.height() >= cells.width();
  const int len = tall ? cells.width() : cells.height();
  auto pick = [&](int edge) -> std::optional<Cell> {
    std::optional<Cell> best_street, best_any;
    int ds = 1 << 30, da = 1 << 30;
    for (int i = 0; i < len; ++i) {
      const Cell c = tall ? Cell{i, edge} : Cell{edge, i};
      const auto v = cells[c];
      const int d = std::abs(2 * i - (len - 1));
      if (isObstacle(v)) continue;
      if (isStreet(v) && d < ds) ds = d, best_street = c;
      if (d < da) da = d, best_any = c;
    }
    return best_street ? best_street : best_any;
  };
  const int last = (tall ? cells.height() : cells.width()) - 1;
  auto a = pick(0), b = pick(last);
  if (!a || !b) return std::nullopt;
  return std::make_pair(*a, *b);
}

bool hasRoute(const Grid<std::uint8_t>& cells, Cell from, Cell to, int clearance) {
  // Distance of every cell to the nearest obstacle (exact Euclidean), then a BFS over the cells
  // farther than the clearance.
  cv::Mat free_mask(cells.height(), cells.width(), CV_8UC1);
  for (int y = 0; y < cells.height(); ++y)
    for (int x = 0; x < cells.width(); ++x) free_mask.at<std::uint8_t>(y, x) = isObstacle(cells(x, y)) ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  auto ok = [&](Cell c) { return cells.inside(c) && dist.at<float>(c.y, c.x) > clearance; };
  if (!ok(from) || !ok(to)) return false;
  Grid<std::uint8_t> seen(cells.width(), cells.height(), 0);
  std::deque<Cell> queue{from};
  seen[from] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (c == to) return true;
    for (int k = 0; k < 8; ++k) {
      const Cell n{c.x + kNeighbourDx[k], c.y + kNeighbourDy[k]};
      if (ok(n) && !seen[n]) {
        seen[n] = 1;
        queue.push_back(n);
      }
    }
  }
  return false;
}

std::uint64_t digest(const Grid<std::uint8_t>& cells) {
  // The width and height are folded as whole words, the cells byte by byte.
  std::uint64_t h = fnv1aMix(kFnv1aBasis, static_cast<std::uint64_t>(cells.width()));
  h = fnv1aMix(h, static_cast<std::uint64_t>(cells.height()));
  for (auto v : cells.values()) h = fnv1aMix(h, v);
  return h;
}

}  // namespace escort
