#include "escort/core/intruder_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace escort {

Grid<float> intruderDistance(int width, int height, const std::vector<Cell>& intruders) {
  Grid<float> out(width, height, std::numeric_limits<float>::infinity());
  cv::Mat src(height, width, CV_8UC1, cv::Scalar(255));
  bool any = false;
  for (const auto& c : intruders)
    if (out.inside(c)) src.at<std::uint8_t>(c.y, c.x) = 0, any = true;
  if (!any) return out;
  cv::Mat dst(height, width, CV_32FC1, out.data());  // writes straight into the grid
  cv::distanceTransform(src, dst, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return out;
}

Grid<std::uint8_t> intruderLayer(int width, int height, const std::vector<Cell>& intruders) {
  const auto d = intruderDistance(width, height, intruders);
  Grid<std::uint8_t> out(width, height);
  for (std::size_t i = 0; i < d.size(); ++i)
    out.at(i) = static_cast<std::uint8_t>(std::min(255.0f, std::round(d.at(i))));
  return out;
}

namespace {
// 255 - round(sqrt(d2)) of each squared distance below kPaperDangerReach2, and 0 at it, computed once.
const std::vector<std::uint8_t>& paperLevels() {
  static const auto table = [] {
    std::vector<std::uint8_t> t(kPaperDangerReach2 + 1, 0);
    for (int d2 = 0; d2 < kPaperDangerReach2; ++d2)
      t[d2] = static_cast<std::uint8_t>(255 - std::lround(std::sqrt(static_cast<double>(d2))));
    return t;
  }();
  return table;
}
}  // namespace

Grid<std::uint8_t> paperDangerLayer(int width, int height, const std::vector<Cell>& intruders) {
  return paperDangerWindow(width, height, intruders, 0, 0, width - 1, height - 1);
}

Grid<std::uint8_t> paperDangerWindow(int width, int height, const std::vector<Cell>& intruders, int x0, int y0, int x1,
                                     int y1) {
  Grid<std::uint8_t> out(x1 - x0 + 1, y1 - y0 + 1, 0);
  std::vector<Cell> src;
  for (const auto& c : intruders)
    if (c.x >= 0 && c.y >= 0 && c.x < width && c.y < height) src.push_back(c);
  if (src.empty()) return out;
  if (src.size() > 12) {
    // Many intruders: OpenCV's exact transform over a window that holds the cells and every intruder.
    int bx0 = x0, by0 = y0, bx1 = x1, by1 = y1;
    for (const auto& c : src)
      bx0 = std::min(bx0, c.x), by0 = std::min(by0, c.y), bx1 = std::max(bx1, c.x), by1 = std::max(by1, c.y);
    cv::Mat bin(by1 - by0 + 1, bx1 - bx0 + 1, CV_8UC1, cv::Scalar(255)), dist;
    for (const auto& c : src) bin.at<std::uint8_t>(c.y - by0, c.x - bx0) = 0;
    cv::distanceTransform(bin, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        out(x - x0, y - y0) =
            static_cast<std::uint8_t>(255 - std::min(255.0f, std::round(dist.at<float>(y - by0, x - bx0))));
    return out;
  }
  // A few: the nearest one's squared distance, row by row, through the level table. Intruder by
  // intruder over a row, (x - c)^2 read from a table of squares: loops the compiler vectorises.
  const auto& levels = paperLevels();
  std::vector<int> sq(2 * static_cast<std::size_t>(width) + 1);  // sq[i] = (i - width)^2
  for (int i = 0; i <= 2 * width; ++i) sq[static_cast<std::size_t>(i)] = (i - width) * (i - width);
  const int n = x1 - x0 + 1;
  std::vector<int> best(static_cast<std::size_t>(n));
  for (int y = y0; y <= y1; ++y) {
    std::fill(best.begin(), best.end(), kPaperDangerReach2);
    bool near = false;
    for (const auto& c : src) {
      const int dy2 = (y - c.y) * (y - c.y);
      if (dy2 >= kPaperDangerReach2) continue;
      near = true;
      const int* s2 = &sq[static_cast<std::size_t>(x0 - c.x + width)];
      int* b = best.data();
      for (int j = 0; j < n; ++j) b[j] = std::min(b[j], s2[j] + dy2);
    }
    if (!near) continue;
    std::uint8_t* row = &out(0, y - y0);
    for (int j = 0; j < n; ++j) row[j] = levels[static_cast<std::size_t>(best[static_cast<std::size_t>(j)])];
  }
  return out;
}

}  // namespace escort
