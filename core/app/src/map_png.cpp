#include "escort/app/map_png.hpp"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "escort/core/error.hpp"

namespace escort::app {

TerrainMap loadMapPng(const std::string& path) {
  if (!std::filesystem::exists(path)) throw MapError(path + ": no such map file");
  const cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (img.empty()) throw MapError(path + ": not a readable image (expected an 8-bit grayscale PNG)");
  if (img.type() != CV_8UC1)
    throw MapError(path + ": expected an 8-bit single-channel image, got " + std::to_string(img.channels()) +
                   " channel(s) of " + std::to_string(8 * img.elemSize1()) + "-bit values");
  if (img.cols < kMinMapSize || img.rows < kMinMapSize)
    throw MapError(path + ": map is " + std::to_string(img.cols) + " x " + std::to_string(img.rows) +
                   " cells; at least " + std::to_string(kMinMapSize) + " x " + std::to_string(kMinMapSize) + " needed");
  TerrainMap map;
  map.cells = Grid<std::uint8_t>(img.cols, img.rows);
  for (int y = 0; y < img.rows; ++y) std::copy_n(img.ptr<std::uint8_t>(y), img.cols, &map.cells(0, y));
  const auto ends = findEndpoints(map.cells);
  if (!ends) throw MapError(path + ": a short edge of the map has no traversable cell for the start or the goal");
  map.start = ends->first;
  map.goal = ends->second;
  return map;
}

namespace {
void writePng(const cv::Mat& img, const std::string& path) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, img);
  } catch (const cv::Exception& e) {
    throw MapError(path + ": cannot write PNG: " + e.what());
  }
  if (!ok) throw MapError(path + ": cannot write PNG");
}
}  // namespace

void saveMapPng(const TerrainMap& map, const std::string& path) {
  writePng(cv::Mat(map.height(), map.width(), CV_8UC1, const_cast<std::uint8_t*>(map.cells.data())), path);
}

void savePicturePng(const Grid<std::uint32_t>& rgb, const std::string& path, int scale) {
  cv::Mat img(rgb.height(), rgb.width(), CV_8UC3);
  for (int y = 0; y < rgb.height(); ++y)
    for (int x = 0; x < rgb.width(); ++x) {
      const auto c = rgb(x, y);
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(c & 0xFF, (c >> 8) & 0xFF, (c >> 16) & 0xFF);  // BGR
    }
  if (scale > 1) cv::resize(img, img, cv::Size(), scale, scale, cv::INTER_NEAREST);
  writePng(img, path);
}

}  // namespace escort::app
