#include "escort/app/map_png.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "escort/core/config.hpp"
#include "escort/core/error.hpp"

namespace escort::app {

namespace {

// The largest edge the robots take (the terrain validator's: the schema's map.width and map.height).
int maxMapSize() {
  double m = 0;
  for (const auto& k : configSchema())
    if (k.key == "map.width" || k.key == "map.height") m = m == 0 ? k.max : std::min(m, k.max);
  return static_cast<int>(m);
}

void checkSize(const std::string& path, std::int64_t cols, std::int64_t rows) {
  if (cols < kMinMapSize || rows < kMinMapSize)
    throw MapError(path + ": map is " + std::to_string(cols) + " x " + std::to_string(rows) + " cells; at least " +
                   std::to_string(kMinMapSize) + " x " + std::to_string(kMinMapSize) + " needed");
  if (cols > maxMapSize() || rows > maxMapSize())
    throw MapError(path + ": map is " + std::to_string(cols) + " x " + std::to_string(rows) + " cells; at most " +
                   std::to_string(maxMapSize()) + " x " + std::to_string(maxMapSize()) + " (map.width, map.height)");
}

// A PNG's size from its IHDR, checked before decoding: a small file must not make a huge image.
void checkPngHeader(const std::string& path) {
  std::array<unsigned char, 24> h{};
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(h.data()), h.size())) return;  // too short: imread says so
  static constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (!std::equal(kSignature.begin(), kSignature.end(), h.begin())) return;
  const auto be32 = [&](int at) {
    return static_cast<std::int64_t>(h[at]) << 24 | h[at + 1] << 16 | h[at + 2] << 8 | h[at + 3];
  };
  checkSize(path, be32(16), be32(20));
}

}  // namespace

TerrainMap loadMapPng(const std::string& path) {
  if (!std::filesystem::exists(path)) throw MapError(path + ": no such map file");
  checkPngHeader(path);
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {  // OpenCV's own size limit, a decoder's failure
    throw MapError(path + ": not a readable image: " + e.what());
  }
  if (img.empty()) throw MapError(path + ": not a readable image (expected an 8-bit grayscale PNG)");
  if (img.type() != CV_8UC1)
    throw MapError(path + ": expected an 8-bit single-channel image, got " + std::to_string(img.channels()) +
                   " channel(s) of " + std::to_string(8 * img.elemSize1()) + "-bit values");
  checkSize(path, img.cols, img.rows);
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
