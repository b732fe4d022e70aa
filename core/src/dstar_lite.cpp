#include "escort/core/dstar_lite.hpp"

#include <algorithm>

namespace escort {

DStarLite::DStarLite(const CostGrid& grid, Cell start, Cell goal)
    : grid_(grid), start_(start), goal_(goal), last_(start) {
  start_i_ = static_cast<std::uint32_t>(grid_.index(start_));
  goal_i_ = static_cast<std::uint32_t>(grid_.index(goal_));
  g_.assign(grid_.size(), kInfiniteCost);
  rhs_.assign(grid_.size(), kInfiniteCost);
  pos_.assign(grid_.size(), kNotQueued);
  const int w = grid_.width(), h = grid_.height();
  border_.assign(grid_.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) border_[grid_.index({x, y})] = 1;
  for (int k = 0; k < 8; ++k) offset_[k] = static_cast<std::int64_t>(kNeighbourDy[k]) * w + kNeighbourDx[k];
  // floor(u * m / 2^37) = floor(u / w) when u * (m w - 2^37) < 2^37: true for u < 2^24, w < 2^13.
  if (grid_.size() < (1u << 24) && w < (1 << 13)) magic_ = ((std::uint64_t{1} << 37) + w - 1) / w;
  mark_.assign(grid_.size(), 0);
  reset();
}

void DStarLite::reset() {  // Initialize() of Fig. 4
  std::fill(g_.begin(), g_.end(), kInfiniteCost);
  std::fill(rhs_.begin(), rhs_.end(), kInfiniteCost);
  std::fill(pos_.begin(), pos_.end(), kNotQueued);
  heap_.clear();
  km_ = 0;
  last_ = start_;
  rhs_[goal_i_] = 0;
  push(goal_i_, calculateKey(goal_i_));
}

DStarLite::Key DStarLite::calculateKey(std::uint32_t s) const {
  const Cost m = std::min(g_[s], rhs_[s]);
  if (m >= kInfiniteCost) return {kInfiniteCost, kInfiniteCost};
  return {m + grid_.heuristic(start_, cellOf(s)) + km_, m};
}

void DStarLite::siftUp(std::size_t i) {
  const Entry e = heap_[i];
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!(e.key < heap_[parent].key)) break;
    place(i, heap_[parent]);
    i = parent;
  }
  place(i, e);
}

void DStarLite::siftDown(std::size_t i) {
  const Entry e = heap_[i];
  const std::size_t n = heap_.size();
  for (;;) {
    std::size_t child = 2 * i + 1;
    if (child >= n) break;
    if (child + 1 < n && heap_[child + 1].key < heap_[child].key) ++child;
    if (!(heap_[child].key < e.key)) break;
    place(i, heap_[child]);
    i = child;
  }
  place(i, e);
}

void DStarLite::push(std::uint32_t u, Key k) {
  const std::uint32_t p = pos_[u];
  if (p == kNotQueued) {
    heap_.push_back({k, u});
    pos_[u] = static_cast<std::uint32_t>(heap_.size() - 1);
    siftUp(heap_.size() - 1);
    return;
  }
  const Key old = heap_[p].key;
  heap_[p].key = k;
  if (k < old)
    siftUp(p);
  else if (old < k)
    siftDown(p);
}

void DStarLite::remove(std::uint32_t u) {
  const std::uint32_t p = pos_[u];
  if (p == kNotQueued) return;
  pos_[u] = kNotQueued;
  const Entry last = heap_.back();
  heap_.pop_back();
  if (p == heap_.size()) return;  // it was the last slot
  place(p, last);
  if (p > 0 && last.key < heap_[(p - 1) / 2].key)
    siftUp(p);
  else
    siftDown(p);
}

void DStarLite::updateVertex(std::uint32_t u) {
  if (g_[u] != rhs_[u])
    push(u, calculateKey(u));  // insert or update in place
  else
    remove(u);
}

Cost DStarLite::bestSuccessor(std::uint32_t u) const {
  Cost best = kInfiniteCost;
  forNeighbours(u, [&](int k, std::uint32_t v) {
    if (g_[v] >= kInfiniteCost) return;
    const Cost c = grid_.edgeTo(u, v, k >= 4);
    if (c < kInfiniteCost) best = std::min(best, c + g_[v]);
  });
  return best;
}

void DStarLite::computeShortestPath() {
  while (!heap_.empty() && (heap_.front().key < calculateKey(start_i_) || rhs_[start_i_] > g_[start_i_])) {
    const Entry top = heap_.front();
    const std::uint32_t u = top.cell;
    const Key k_old = top.key, k_new = calculateKey(u);
    ++expanded_;
    if (k_old < k_new) {
      push(u, k_new);
    } else if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];
      remove(u);
      forNeighbours(u, [&](int k, std::uint32_t s) {  // predecessors s of u: rhs(s) = min(rhs(s), c(s, u) + g(u))
        if (s == goal_i_) return;
        const Cost c = grid_.edgeTo(s, u, k >= 4);
        if (c < kInfiniteCost && c + g_[u] < rhs_[s]) {
          rhs_[s] = c + g_[u];
          updateVertex(s);
        }
      });
    } else {
      const Cost g_old = g_[u];
      g_[u] = kInfiniteCost;
      auto repair = [&](std::uint32_t s, Cost c_su) {
        if (s != goal_i_ && (s == u || (c_su < kInfiniteCost && rhs_[s] == c_su + g_old))) rhs_[s] = bestSuccessor(s);
        updateVertex(s);
      };
      forNeighbours(u, [&](int k, std::uint32_t s) { repair(s, grid_.edgeTo(s, u, k >= 4)); });
      repair(u, 0);
    }
  }
}

void DStarLite::moveStart(Cell start) {
  if (start == start_) return;
  start_ = start;
  start_i_ = static_cast<std::uint32_t>(grid_.index(start_));
  km_ += grid_.heuristic(last_, start_);
  last_ = start_;
}

void DStarLite::cellsChanged(const std::vector<std::uint32_t>& cells) {
  // A changed cell x changes the edges into x (its blocked/terrain/danger terms) and the edges out
  // of x (the gradient term): the out-edges of x and of its 8 neighbours. Recompute their rhs.
  // An edge into x only matters to a neighbour's rhs through c(n, x) + g(x): while g(x) is
  // infinite (x not reached by the search) the neighbours need no repair.
  touched_.clear();
  auto touch = [&](std::uint32_t u) {
    if (!mark_[u]) mark_[u] = 1, touched_.push_back(u);
  };
  for (auto x : cells) {
    touch(x);
    if (g_[x] >= kInfiniteCost) continue;
    forNeighbours(x, [&](int, std::uint32_t n) { touch(n); });
  }
  for (auto u : touched_) {
    mark_[u] = 0;
    if (u != goal_i_) rhs_[u] = bestSuccessor(u);
    updateVertex(u);
  }
}

void DStarLite::cellsChanged(const std::vector<CellChange>& changes) {
  // With the gradient term a changed height also changes the edges out of a cell: the general
  // repair above handles that.
  if (grid_.hasGradient()) {
    std::vector<std::uint32_t> cells;
    cells.reserve(changes.size());
    for (const auto& ch : changes) cells.push_back(ch.cell);
    cellsChanged(cells);
    return;
  }
  // Without it c(u, x) depends on x alone, so a change of x changes only the edges into x, and
  // only the rhs of x's neighbours (never rhs(x)). Fig. 4 of Koenig & Likhachev, for each edge
  // (n, x) with c_old -> c: if c_old > c, rhs(n) = min(rhs(n), c + g(x)); else if rhs(n) was
  // c_old + g(x), recompute it. While g(x) is infinite no neighbour's rhs depends on x.
  for (const auto& ch : changes) {
    const std::uint32_t x = ch.cell;
    const Cost gx = g_[x];
    if (gx >= kInfiniteCost) continue;
    // Every edge into x costs the same from each straight (and each diagonal) neighbour.
    const Cost new_cost[2] = {grid_.edgeTo(x, x, false), grid_.edgeTo(x, x, true)};
    const Cost old_cost[2] = {grid_.edgeBefore(ch, false), grid_.edgeBefore(ch, true)};
    forNeighbours(x, [&](int k, std::uint32_t n) {
      if (n == goal_i_) return;
      const Cost c_new = new_cost[k >= 4], c_old = old_cost[k >= 4];
      if (c_new < c_old) {
        if (c_new + gx < rhs_[n]) {
          rhs_[n] = c_new + gx;
          updateVertex(n);
        }
      } else if (c_new > c_old && c_old < kInfiniteCost && rhs_[n] == c_old + gx) {
        rhs_[n] = bestSuccessor(n);
        updateVertex(n);
      }
    });
  }
}

void DStarLite::weightsChanged() { reset(); }

PlanResult DStarLite::plan(std::size_t max_steps) {
  expanded_ = 0;
  if (!grid_.blocked(start_i_) && !grid_.blocked(goal_i_)) computeShortestPath();
  auto r = currentPlan(max_steps);
  r.expanded = expanded_;
  return r;
}

PlanResult DStarLite::currentPlan(std::size_t max_steps) const {
  PlanResult r;
  if (grid_.blocked(start_i_)) return r.status = PlanStatus::START_BLOCKED, r;
  if (grid_.blocked(goal_i_)) return r.status = PlanStatus::GOAL_BLOCKED, r;
  if (rhs_[start_i_] >= kInfiniteCost) return r;  // NO_PATH
  // Walk down the cost-to-goal: from s go to argmin c(s, s') + g(s').
  Cell s = start_;
  r.path.push_back(s);
  Cost total = 0;
  std::size_t steps = 0;
  for (; !(s == goal_) && steps < grid_.size() && steps < max_steps; ++steps) {
    Cost best = kInfiniteCost, best_c = 0;
    Cell next = s;
    const auto si = grid_.index(s);
    for (int k = 0; k < 8; ++k) {
      const Cell n{s.x + kNeighbourDx[k], s.y + kNeighbourDy[k]};
      if (!grid_.inside(n)) continue;
      const auto ni = grid_.index(n);
      if (g_[ni] >= kInfiniteCost) continue;
      const Cost c = grid_.edgeTo(si, ni, k >= 4);
      if (c < kInfiniteCost && c + g_[ni] < best) best = c + g_[ni], best_c = c, next = n;
    }
    if (best >= kInfiniteCost) return PlanResult{PlanStatus::NO_PATH, kInfiniteCost, {}, 0};
    total += best_c;
    s = next;
    r.path.push_back(s);
  }
  r.status = PlanStatus::OK;
  if (steps == max_steps && !(s == goal_)) {  // a prefix: the whole path costs rhs(start)
    r.cost = rhs_[start_i_];
    return r;
  }
  if (!(s == goal_)) return PlanResult{PlanStatus::NO_PATH, kInfiniteCost, {}, 0};
  r.cost = total;
  return r;
}

double DStarLite::bytesPerCell() const {
  const double per_cell = sizeof(Cost) * 2 + sizeof(std::uint32_t) + 2 * sizeof(std::uint8_t);
  return per_cell + static_cast<double>(heap_.capacity() * sizeof(Entry)) / grid_.size();
}

}  // namespace escort
