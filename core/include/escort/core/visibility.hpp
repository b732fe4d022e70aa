#pragma once
/// @file visibility.hpp
/// @brief Line of sight and sensed footprints on the terrain layer (paper III.B-D: every agent
/// perceives everything within its range "as long as it is not occluded by an obstacle").
///
/// Both use Bresenham's digital line. An obstacle cell occludes what lies behind it but is itself
/// seen (a robot sees the wall, not what the wall hides). Cells outside the map are not seen.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "escort/core/grid.hpp"
#include "escort/core/terrain.hpp"

namespace escort {

/// @brief Walks Bresenham's line from @p a to @p b, calling visit(x, y) on every cell after @p a,
/// until visit returns false (then returns false) or @p b is reached (returns true).
template <typename Visit>
bool walkLine(Cell a, Cell b, Visit&& visit) {
  const int dx = std::abs(b.x - a.x), sx = a.x < b.x ? 1 : -1;
  const int dy = -std::abs(b.y - a.y), sy = a.y < b.y ? 1 : -1;
  int err = dx + dy, x = a.x, y = a.y;
  while (x != b.x || y != b.y) {
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x += sx;
    if (e2 <= dx) err += dx, y += sy;
    if (!visit(x, y)) return false;
  }
  return true;
}

/// @brief True when no obstacle cell lies strictly between @p from and @p to on the Bresenham
/// line from @p from to @p to. Both cells must be inside the map.
bool lineOfSight(const Grid<std::uint8_t>& cells, Cell from, Cell to);

/// @brief Computes the cells a robot at @p center sees within Euclidean radius @p radius (cells).
///
/// Casts one Bresenham ray from the centre to every cell of the square of half-size ceil(radius)
/// around it; a ray stops after the first obstacle it meets. On an obstacle-free map the result
/// is exactly the disc. The rays do not depend on where the robot is, so they are built once per
/// radius as a prefix tree of cell offsets, laid out in depth-first order: sensing is one linear
/// scan that skips the subtree behind each obstacle, and visits a cell shared by many rays once.
/// Reuses its internal buffers: keep one FootprintSensor per robot.
class FootprintSensor {
 public:
  /// @brief Sensor for maps of @p width x @p height cells.
  FootprintSensor(int width, int height) : width_(width), height_(height) {}
  /// @brief Cells seen from @p center within @p radius, as row-major indices, each once.
  const std::vector<std::uint32_t>& sense(const Grid<std::uint8_t>& cells, Cell center, double radius);
  /// @brief Calls @p f(i) for each cell seen from @p center within @p radius, in the order sense()
  /// lists them; a cell that several rays reach may come more than once (a caller with its own
  /// "already known" mask needs no other de-duplication).
  template <typename F>
  void visit(const Grid<std::uint8_t>& cells, Cell center, double radius, F&& f) {
    if (!cells.inside(center)) return;
    if (radius != ray_radius_) buildRays(radius);
    f(cells.index(center));
    const int w = cells.width(), h = cells.height();
    const bool interior = center.x - ray_radius_ >= 0 && center.y - ray_radius_ >= 0 && center.x + ray_radius_ < w &&
                          center.y + ray_radius_ < h;
    const std::uint8_t* data = cells.data();
    const std::size_t base = cells.index(center);
    const RayNode* rays = rays_.data();
    const std::size_t n_rays = rays_.size();
    if (ray_width_ != w) {  // index offsets of the nodes for this map width
      ray_offset_.resize(n_rays);
      for (std::size_t k = 0; k < n_rays; ++k) ray_offset_[k] = static_cast<std::int32_t>(rays[k].dy) * w + rays[k].dx;
      ray_width_ = w;
    }
    const std::int32_t* offset = ray_offset_.data();
    if (interior) {  // the common case: no bounds to test
      for (std::size_t k = 0; k < n_rays;) {
        const std::size_t i = base + static_cast<std::ptrdiff_t>(offset[k]);
        f(i);
        k = isObstacle(data[i]) ? rays[k].skip : k + 1;  // an obstacle is seen, what is behind it is not
      }
      return;
    }
    for (std::size_t k = 0; k < n_rays;) {
      const RayNode& n = rays[k];
      const int x = center.x + n.dx, y = center.y + n.dy;
      if (x < 0 || y < 0 || x >= w || y >= h) {  // off the map: the ray ends
        k = n.skip;
        continue;
      }
      const std::size_t i = base + static_cast<std::ptrdiff_t>(offset[k]);
      f(i);
      k = isObstacle(data[i]) ? n.skip : k + 1;
    }
  }

 private:
  struct RayNode {
    std::int16_t dx, dy;  // offset from the centre
    std::uint32_t skip;   // index just past this node's subtree
  };
  void buildRays(double radius);

  int width_, height_;
  Grid<std::uint32_t> stamp_;  // cell was added during pass number stamp_ (allocated by sense(): visit() needs none)
  std::uint32_t pass_ = 0;
  std::vector<std::uint32_t> seen_;
  double ray_radius_ = -1;
  std::vector<RayNode> rays_;
  std::vector<std::int32_t> ray_offset_;  // dy * width + dx of each node, for ray_width_
  int ray_width_ = -1;
};

}  // namespace escort
