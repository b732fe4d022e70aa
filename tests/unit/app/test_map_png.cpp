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
