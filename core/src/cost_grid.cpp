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

Cost CostGrid::cellTerm(bool off_street, std::uint8_t danger, bool diagonal) const {
  const double a =
      weights_.distance + (off_street ? weights_.traversability : 0.0) + weights_.distance_transform * (danger / 255.0);
  // a >= 0, so adding 0.5 and truncating is llround (half away from zero), without the libm call.
  const double l = diagonal ? 1.4142135623730951 : 1.0;
  return std::min<Cost>(static_cast<Cost>(1000.0 * (l * a) + 0.5), INT32_MAX / 4);
}

void CostGrid::cacheCell(std::size_t i) {
  const bool off = flags_.at(i) & kOffStreet;
  cell_straight_[i] = term_table_[0][off][danger_.at(i)];
  cell_diag_[i] = term_table_[1][off][danger_.at(i)];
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
  for (int diag = 0; diag < 2; ++diag)
    for (int off = 0; off < 2; ++off)
      for (int danger = 0; danger < 256; ++danger)
        term_table_[diag][off][danger] =
            static_cast<std::int32_t>(cellTerm(off != 0, static_cast<std::uint8_t>(danger), diag != 0));
  for (std::size_t i = 0; i < flags_.size(); ++i) cacheCell(i);
}

}  // namespace escort
