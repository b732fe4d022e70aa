#pragma once
/// @file video.hpp
/// @brief Video files of RGB pictures (core/render.hpp) through OpenCV's VideoWriter: .avi as
/// Motion JPEG (OpenCV's own writer, always there), .mp4 as MPEG-4 part 2 ('mp4v', through FFmpeg).
/// Only escort-sim links it (and with it libopencv_videoio); the robots do not.
#include <cstdint>
#include <memory>
#include <string>

#include "escort/core/grid.hpp"

namespace cv {
class VideoWriter;
}

namespace escort::app {

/// @brief A video file written frame by frame, every frame of one size.
class VideoFile {
 public:
  /// @brief Opens @p path for frames of @p width x @p height pixels at @p fps frames a second.
  /// @throws UsageError (exit 2) for an extension other than .avi or .mp4, or when no encoder of
  /// this OpenCV writes it (the message says which extension works).
  VideoFile(const std::string& path, int width, int height, double fps);
  ~VideoFile();
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;

  /// @brief Appends a frame. @throws MapError when @p rgb is not width x height.
  void write(const Grid<std::uint32_t>& rgb);
  /// @brief Finishes the file (also done by the destructor).
  void close();
  int frames() const { return frames_; }
  /// @brief "MJPG" or "mp4v".
  const std::string& codec() const { return codec_; }

 private:
  std::string path_, codec_;
  int width_, height_, frames_ = 0;
  std::unique_ptr<cv::VideoWriter> writer_;
};

}  // namespace escort::app
