#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "escort/app/map_png.hpp"
#include "escort/core/error.hpp"
#include "escort/core/map_generator.hpp"
#include "escort/core/render.hpp"

using namespace escort;
using namespace escort::app;
namespace fs = std::filesystem;

namespace {
std::string tmp(const std::string& name) { return (fs::temp_directory_path() / ("escort_test_" + name)).string(); }

void expectMapError(const std::string& path, const std::string& fragment) {
  try {
    loadMapPng(path);
    FAIL() << "no error for " << path;
  } catch (const MapError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(MapPng, roundTripsEveryByte) {
  MapGeneratorParams p;
  p.seed = 11;
  const auto m = generateMap(p);
  const auto path = tmp("roundtrip.png");
  saveMapPng(m, path);
  const auto back = loadMapPng(path);
  EXPECT_EQ(back.cells, m.cells);
  EXPECT_EQ(back.start, m.start);
  EXPECT_EQ(back.goal, m.goal);
}

TEST(MapPng, missingFileIsAClearError) { expectMapError(tmp("does_not_exist.png"), "no such map file"); }

TEST(MapPng, colourImageIsRejected) {
  const auto path = tmp("colour.png");
  cv::imwrite(path, cv::Mat(64, 64, CV_8UC3, cv::Scalar(200, 200, 200)));
  expectMapError(path, "8-bit single-channel");
}

TEST(MapPng, sixteenBitImageIsRejected) {
  const auto path = tmp("deep.png");
  cv::imwrite(path, cv::Mat(64, 64, CV_16UC1, cv::Scalar(300)));
  expectMapError(path, "16-bit");
}

TEST(MapPng, tooSmallImageIsRejected) {
  const auto path = tmp("small.png");
  cv::imwrite(path, cv::Mat(8, 64, CV_8UC1, cv::Scalar(200)));
  expectMapError(path, "at least 16 x 16");
}

// tests/fuzz/corpus/map_png/regression_9000_wide.png: it loaded, and then the robots refused every tile.
TEST(MapPng, imageLargerThanTheSchemaIsRejected) {
  const auto path = tmp("wide.png");
  cv::imwrite(path, cv::Mat(16, 8001, CV_8UC1, cv::Scalar(200)));
  expectMapError(path, "at most 8000 x 8000");
}

// regression_40000_square_header.png: OpenCV's cv::Exception escaped (exit 1); a PNG is now sized
// from its header before it is decoded.
TEST(MapPng, hugeHeadersAreRejectedBeforeDecoding) {
  const auto png = tmp("huge.png");
  cv::imwrite(png, cv::Mat(16, 16, CV_8UC1, cv::Scalar(200)));
  {
    std::fstream f(png, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(16);
    f.write("\x00\x00\x9c\x40\x00\x00\x9c\x40", 8);  // IHDR: 40000 x 40000
  }
  expectMapError(png, "at most 8000 x 8000");
  const auto bmp = tmp("huge.bmp");
  cv::imwrite(bmp, cv::Mat(16, 16, CV_8UC1, cv::Scalar(200)));
  {
    std::fstream f(bmp, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(18);
    f.write("\x40\x9c\x00\x00\x40\x9c\x00\x00", 8);  // BITMAPINFOHEADER: 40000 x 40000
  }
  expectMapError(bmp, "not a readable image");
}

TEST(MapPng, notAnImageIsRejected) {
  const auto path = tmp("text.png");
  { std::ofstream(path) << "hello"; }
  expectMapError(path, "not a readable image");
}

TEST(MapPng, edgeWithoutTraversableCellIsRejected) {
  const auto path = tmp("walled.png");
  cv::Mat img(32, 32, CV_8UC1, cv::Scalar(200));
  img.row(0).setTo(0);
  cv::imwrite(path, img);
  expectMapError(path, "short edge");
}

TEST(MapPng, savesAPictureScaled) {
  const auto rgb = renderMap(generateMap({}));
  const auto path = tmp("render.png");
  savePicturePng(rgb, path, 2);
  const auto img = cv::imread(path, cv::IMREAD_UNCHANGED);
  EXPECT_EQ(img.cols, 500);
  EXPECT_EQ(img.type(), CV_8UC3);
}
