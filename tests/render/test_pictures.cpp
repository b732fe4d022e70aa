#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "escort/core/render.hpp"

using namespace escort;

namespace {

std::string tmp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("escort_pictures_" + std::to_string(getpid()) + "_" + name))
      .string();
}

// escort-sim's exit code with @p args; its output goes to @p log.
int sim(const std::string& args, const std::string& log) {
  const std::string cmd = std::string(ESCORT_BIN) + "/escort-sim -q " + args + " >" + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::uint32_t rgbAt(const cv::Mat& img, int x, int y) {
  const auto p = img.at<cv::Vec3b>(y, x);  // BGR
  return (static_cast<std::uint32_t>(p[2]) << 16) | (p[1] << 8) | p[0];
}

}  // namespace

TEST(Pictures, panelsShowEachRobotWhereTheReportSaysItEnded) {
  const auto png = tmp("panels.png"), report = tmp("report.json"), log = tmp("log.txt");
  ASSERT_EQ(sim("--seed 3 --scouts 4 --panels " + png + " --report " + report, log), 0);
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const PanelLayout l{250, 1000};
  EXPECT_EQ(img.cols, l.width());
  EXPECT_EQ(img.rows, l.height());
  const auto j = readJson(report);
  ASSERT_TRUE(j.contains("final_poses"));
  ASSERT_EQ(j["final_poses"].size(), 5u);
  const double cx = j["final_poses"]["0"]["x"], cy = j["final_poses"]["0"]["y"];
  for (const auto& [id, pose] : j["final_poses"].items()) {
    const double x = pose["x"], y = pose["y"];
    const Cell c = cellAt(x, y);
    const bool convoy = id == "0";
    if (!convoy && std::hypot(x - cx, y - cy) < 4) continue;  // under the convoy's disc
    for (int panel = 0; panel < 2; ++panel) {
      const Cell o = l.origin(panel);
      EXPECT_EQ(rgbAt(img, o.x + c.x, o.y + c.y), convoy ? kConvoyColour : kScoutColour)
          << "robot " << id << " on panel " << panel;
    }
  }
  for (const auto& f : {png, report, log}) std::filesystem::remove(f);
}

TEST(Pictures, videoHasAFrameEveryKTicksAndThePanelsSize) {
  const auto avi = tmp("mission.avi"), report = tmp("video.json"), log = tmp("video.txt");
  const std::string small = "--seed 2 --scouts 2 --set map.width=120 --set map.height=300 ";
  const int rc = sim(small + "--video " + avi + " --video-every 10 --report " + report, log);
  ASSERT_TRUE(rc == 0 || rc == 1) << rc;  // the mission's outcome is not the point
  const long ticks = readJson(report)["ticks"];
  const long expected = (ticks - 1 + 9) / 10 + 1;  // ticks 0, 10, ... of those with a callback, and the last
  cv::VideoCapture cap(avi);
  ASSERT_TRUE(cap.isOpened());
  const PanelLayout l{120, 300};
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), l.width());
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), l.height());
  long frames = 0;
  for (cv::Mat f; cap.read(f);) {
    ASSERT_EQ(f.cols, l.width());
    ++frames;
  }
  EXPECT_EQ(frames, expected) << ticks << " ticks";
  for (const auto& f : {avi, report, log}) std::filesystem::remove(f);
}

TEST(Pictures, anUnsupportedVideoExtensionIsBadInput) {
  const auto log = tmp("mkv.txt");
  EXPECT_EQ(sim("--video " + tmp("mission.mkv"), log), 2);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find(".avi or .mp4"), std::string::npos) << text;
  std::filesystem::remove(log);
}

TEST(Pictures, mp4IsWrittenOrRefusedWithAClearMessage) {
  const auto mp4 = tmp("mission.mp4"), log = tmp("mp4.txt");
  const int rc = sim("--seed 2 --scouts 2 --set map.width=120 --set map.height=300 --video " + mp4, log);
  if (rc == 2) {  // no MPEG-4 encoder in this OpenCV
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find(".avi"), std::string::npos) << text;
  } else {
    ASSERT_TRUE(rc == 0 || rc == 1) << rc;
    cv::VideoCapture cap(mp4);
    ASSERT_TRUE(cap.isOpened());
    cv::Mat f;
    EXPECT_TRUE(cap.read(f));
    EXPECT_EQ(f.cols, (PanelLayout{120, 300}.width()));
  }
  for (const auto& f : {mp4, log}) std::filesystem::remove(f);
}
