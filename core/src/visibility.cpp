#include "escort/core/visibility.hpp"

#include <cmath>
#include <cstdlib>

#include "escort/core/terrain.hpp"

namespace escort {
namespace {

// Walks the Bresenham line from a to b, calling visit(x, y) on every cell after a, until visit
// returns false or b is reached.
template <typename Visit>
void bresenham(Cell a, Cell b, Visit&& visit) {
  const int dx = std::abs(b.x - a.x), sx = a.x < b.x ? 1 : -1;
  const int dy = -std::abs(b.y - a.y), sy = a.y < b.y ? 1 : -1;
  int err = dx + dy, x = a.x, y = a.y;
  while (x != b.x || y != b.y) {
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x += sx;
    if (e2 <= dx) err += dx, y += sy;
    if (!visit(x, y)) return;
  }
}

}  // namespace

bool lineOfSight(const Grid<std::uint8_t>& cells, Cell from, Cell to) {
  bool clear = true;
  bresenham(from, to, [&](int x, int y) {
    if (x == to.x && y == to.y) return false;
    if (isObstacle(cells(x, y))) clear = false;
    return clear;
  });
  return clear;
}

FootprintSensor::FootprintSensor(int width, int height) : stamp_(width, height, 0) {}

const std::vector<std::uint32_t>& FootprintSensor::sense(const Grid<std::uint8_t>& cells, Cell center,
                                                         double radius) {
  seen_.clear();
  if (++pass_ == 0) {  // wrapped: forget every old stamp
    stamp_.fill(0);
    pass_ = 1;
  }
  if (!cells.inside(center)) return seen_;
  const double r2 = radius * radius;
  auto add = [&](int x, int y) {
    auto& s = stamp_(x, y);
    if (s != pass_) {
      s = pass_;
      seen_.push_back(static_cast<std::uint32_t>(cells.index(x, y)));
    }
  };
  add(center.x, center.y);
  const int R = static_cast<int>(std::ceil(radius));
  auto ray = [&](int tx, int ty) {
    bresenham(center, Cell{tx, ty}, [&](int x, int y) {
      const double ddx = x - center.x, ddy = y - center.y;
      if (ddx * ddx + ddy * ddy > r2 || !cells.inside(x, y)) return false;
      add(x, y);
      return !isObstacle(cells(x, y));
    });
  };
  for (int i = -R; i <= R; ++i) {
    ray(center.x + i, center.y - R);
    ray(center.x + i, center.y + R);
  }
  for (int i = -R + 1; i <= R - 1; ++i) {
    ray(center.x - R, center.y + i);
    ray(center.x + R, center.y + i);
  }
  return seen_;
}

}  // namespace escort
