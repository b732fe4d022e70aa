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

}  // namespace escort
