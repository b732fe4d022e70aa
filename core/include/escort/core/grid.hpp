#pragma once
/// @file grid.hpp
/// @brief A dense row-major 2-D grid and integer cell coordinates.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace escort {

/// @brief Integer cell coordinates (cells); x is the column, y the row.
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// @brief The 8 neighbour offsets, straight ones first (E, S, W, N, then diagonals).
inline constexpr int kNeighbourDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
inline constexpr int kNeighbourDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

/// @brief Dense row-major grid of T (cells), width columns by height rows.
template <typename T>
class Grid {
 public:
  Grid() = default;
  /// @brief A width x height grid filled with @p fill.
  Grid(int width, int height, T fill = T{})
      : width_(width), height_(height), data_(static_cast<std::size_t>(width) * height, fill) {}

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return data_.size(); }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool inside(Cell c) const { return inside(c.x, c.y); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  std::size_t index(Cell c) const { return index(c.x, c.y); }
  Cell cellOf(std::size_t i) const { return {static_cast<int>(i % width_), static_cast<int>(i / width_)}; }

  T& operator()(int x, int y) { return data_[index(x, y)]; }
  const T& operator()(int x, int y) const { return data_[index(x, y)]; }
  T& operator[](Cell c) { return data_[index(c)]; }
  const T& operator[](Cell c) const { return data_[index(c)]; }
  T& at(std::size_t i) { return data_[i]; }
  const T& at(std::size_t i) const { return data_[i]; }

  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  std::vector<T>& values() { return data_; }
  const std::vector<T>& values() const { return data_; }
  void fill(T v) { std::fill(data_.begin(), data_.end(), v); }

  friend bool operator==(const Grid&, const Grid&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> data_;
};

}  // namespace escort
