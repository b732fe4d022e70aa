#include "escort/app/video.hpp"

#include <filesystem>
#include <opencv2/videoio.hpp>

#include "escort/core/error.hpp"

namespace escort::app {

VideoFile::VideoFile(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height), writer_(std::make_unique<cv::VideoWriter>()) {
  const auto ext = std::filesystem::path(path).extension().string();
  if (ext == ".avi")
    codec_ = "MJPG";
  else if (ext == ".mp4")
    codec_ = "mp4v";
  else
    throw UsageError("--video " + path + ": unsupported extension '" + ext + "' (use .avi or .mp4)");
  const int fourcc = cv::VideoWriter::fourcc(codec_[0], codec_[1], codec_[2], codec_[3]);
  bool ok = false;
  try {
    ok = writer_->open(path, fourcc, fps, cv::Size(width, height), true);
  } catch (const cv::Exception& e) {
    ok = false;
  }
  if (!ok)
    throw UsageError(
        "--video " + path + ": this OpenCV cannot write " + codec_ + " in " + ext +
        (ext == ".mp4" ? " (no MPEG-4 encoder; .avi, Motion JPEG, always works)" : " (cannot open the file)"));
}

VideoFile::~VideoFile() { close(); }

void VideoFile::write(const Grid<std::uint32_t>& rgb) {
  if (rgb.width() != width_ || rgb.height() != height_)
    throw MapError(path_ + ": a frame of " + std::to_string(rgb.width()) + " x " + std::to_string(rgb.height()) +
                   " in a video of " + std::to_string(width_) + " x " + std::to_string(height_));
  cv::Mat img(height_, width_, CV_8UC3);
  for (int y = 0; y < height_; ++y) {
    auto* row = img.ptr<cv::Vec3b>(y);
    for (int x = 0; x < width_; ++x) {
      const auto c = rgb(x, y);
      row[x] = cv::Vec3b(c & 0xFF, (c >> 8) & 0xFF, (c >> 16) & 0xFF);  // BGR
    }
  }
  writer_->write(img);
  ++frames_;
}

void VideoFile::close() {
  if (writer_ && writer_->isOpened()) writer_->release();
}

}  // namespace escort::app
