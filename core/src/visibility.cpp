#include "escort/core/visibility.hpp"

#include <cmath>
#include <cstdlib>

#include "escort/core/terrain.hpp"

namespace escort {

bool lineOfSight(const Grid<std::uint8_t>& cells, Cell from, Cell to) {
  bool clear = true;
  walkLine(from, to, [&](int x, int y) {
    if (x == to.x && y == to.y) return false;
    if (isObstacle(cells(x, y))) clear = false;
    return clear;
  });
  return clear;
}

void FootprintSensor::buildRays(double radius) {
  // Insert every ray (clipped to the disc) into a trie keyed by offset, then flatten it
  // depth-first with the end of each subtree.
  struct TrieNode {
    int dx, dy;
    std::vector<int> children;
  };
  std::vector<TrieNode> trie{{0, 0, {}}};
  const double r2 = radius * radius;
  const int R = static_cast<int>(std::ceil(radius));
  auto insert = [&](int tx, int ty) {
    int node = 0;
    walkLine(Cell{0, 0}, Cell{tx, ty}, [&](int x, int y) {
      if (static_cast<double>(x) * x + static_cast<double>(y) * y > r2) return false;
      int next = -1;
      for (int c : trie[node].children)
        if (trie[c].dx == x && trie[c].dy == y) next = c;
      if (next < 0) {
        next = static_cast<int>(trie.size());
        trie.push_back({x, y, {}});
        trie[node].children.push_back(next);
      }
      node = next;
      return true;
    });
  };
  for (int i = -R; i <= R; ++i) insert(i, -R), insert(i, R);
  for (int i = -R + 1; i <= R - 1; ++i) insert(-R, i), insert(R, i);
  rays_.clear();
  // Iterative depth-first flattening of the root's subtrees.
  std::vector<std::pair<int, std::size_t>> stack;  // (trie node, index in rays_)
  auto emit = [&](int n) {
    rays_.push_back({static_cast<std::int16_t>(trie[n].dx), static_cast<std::int16_t>(trie[n].dy), 0});
    stack.push_back({n, rays_.size() - 1});
  };
  std::vector<std::size_t> child_pos(trie.size(), 0);
  for (int c : trie[0].children) {
    emit(c);
    while (!stack.empty()) {
      auto& [n, at] = stack.back();
      if (child_pos[n] < trie[n].children.size()) {
        emit(trie[n].children[child_pos[n]++]);
      } else {
        rays_[at].skip = static_cast<std::uint32_t>(rays_.size());
        stack.pop_back();
      }
    }
  }
  ray_radius_ = radius;
  ray_width_ = -1;
}

const std::vector<std::uint32_t>& FootprintSensor::sense(const Grid<std::uint8_t>& cells, Cell center, double radius) {
  seen_.clear();
  if (stamp_.size() == 0) stamp_ = Grid<std::uint32_t>(width_, height_, 0);
  if (++pass_ == 0) {  // wrapped: forget every old stamp
    stamp_.fill(0);
    pass_ = 1;
  }
  visit(cells, center, radius, [&](std::size_t i) {
    auto& s = stamp_.at(i);
    if (s != pass_) {
      s = pass_;
      seen_.push_back(static_cast<std::uint32_t>(i));
    }
  });
  return seen_;
}

}  // namespace escort
