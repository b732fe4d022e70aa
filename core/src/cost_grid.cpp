#include "escort/core/cost_grid.hpp"

#include <algorithm>
#include <climits>

namespace escort {

CostGrid::CostGrid(int width, int height, CostWeights weights)
    : flags_(width, height, 0),
      danger_(width, height, 0),
      height_(width, height, 0),
      cell_straight_(flags_.size()),
      cell_diag_(flags_.size()) {
  setWeights(weights);
}

void CostGrid::cacheCell(std::size_t i) {
  const std::uint8_t f = flags_.at(i);
  const double a = weights_.distance + ((f & kOffStreet) ? weights_.traversability : 0.0) +
                   weights_.distance_transform * (danger_.at(i) / 255.0);
  // a >= 0, so adding 0.5 and truncating is llround (half away from zero), without the libm call.
  auto round = [](double x) { return std::min<Cost>(static_cast<Cost>(x + 0.5), INT32_MAX / 4); };
  cell_straight_[i] = static_cast<std::int32_t>(round(1000.0 * (1.0 * a)));
  cell_diag_[i] = static_cast<std::int32_t>(round(1000.0 * (1.4142135623730951 * a)));
}

bool CostGrid::set(std::size_t i, const CellCost& c) {
  const std::uint8_t f = (c.blocked ? kBlocked : 0) | (c.off_street ? kOffStreet : 0) | (c.known ? kKnown : 0);
  const bool changed = flags_.at(i) != f || danger_.at(i) != c.danger || height_.at(i) != c.height;
  flags_.at(i) = f;
  danger_.at(i) = c.danger;
  height_.at(i) = c.height;
  if (changed) cacheCell(i);
  return changed;
}

CellCost CostGrid::get(std::size_t i) const {
  const auto f = flags_.at(i);
  return {static_cast<bool>(f & kBlocked), static_cast<bool>(f & kOffStreet), static_cast<bool>(f & kKnown),
          danger_.at(i), height_.at(i)};
}

void CostGrid::setWeights(const CostWeights& w) {
  weights_ = w;
  // The same expressions as edgeTo() with a(v) = w_d: the smallest possible step costs.
  h_straight_ = std::llround(1000.0 * (1.0 * w.distance));
  h_diag_ = std::llround(1000.0 * (1.4142135623730951 * w.distance));
  has_gradient_ = w.gradient != 0;
  for (int d = 0; d < 128; ++d) gradient_table_[d] = std::llround(1000.0 * w.gradient * d);
  for (std::size_t i = 0; i < flags_.size(); ++i) cacheCell(i);
}

}  // namespace escort
