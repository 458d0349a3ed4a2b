#pragma once
/// \file frame_sink.hpp  Frames to files: a numbered PNG sequence and a video through
///                       cv::VideoWriter (MP4/mp4v first, AVI/MJPG as the fallback).

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tdflutter/core/error.hpp"
#include "tdflutter/io/atomic_file.hpp"

namespace tdflutter::render {

/// Writes frame_0000.png, … into `directory` and, when a codec is available, `stem`.mp4 (or
/// .avi). On stock Debian 12 OpenCV 4.6 (FFmpeg backend) both mp4v and MJPG work.
class frame_sink {
 public:
  frame_sink(std::filesystem::path directory, std::string stem, double fps, bool png_frames = true)
      : directory_(std::move(directory)), stem_(std::move(stem)), fps_(fps), png_(png_frames) {
    std::filesystem::create_directories(directory_);
  }

  /// The next frame: its PNG and the video's next frame.
  void write(const cv::Mat& frame) {
    if (png_) write_png(frame, count_);
    write_video(frame);
  }
  /// Frame `index` as frame_NNNN.png only: from any thread (render_frames renders and writes
  /// frames on several); the video gets its frames from write_video, in order.
  void write_png(const cv::Mat& frame, int index) const {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", index);
    const auto target = directory_ / name, tmp = io::temporary_for(target);
    if (!cv::imwrite(tmp.string(), frame)) throw invalid_input("frame_sink: could not write " + target.string());
    io::publish(tmp, target);
  }
  /// The video's next frame (one thread, in order).
  void write_video(const cv::Mat& frame) {
    if (count_ == 0) open_video(frame.size());
    if (video_.isOpened()) video_.write(frame);
    ++count_;
  }
  [[nodiscard]] bool writes_png() const { return png_; }

  /// The video file written ("" if no codec could be opened).
  [[nodiscard]] std::filesystem::path video() const { return video_path_; }
  [[nodiscard]] std::string codec() const { return codec_; }
  [[nodiscard]] int frames() const { return count_; }
  /// Finishes the video: written under a temporary name, it gets its final name only here.
  void close() {
    if (!video_.isOpened()) return;
    video_.release();
    io::publish(io::temporary_for(video_path_), video_path_);
  }
  ~frame_sink() {
    if (video_.isOpened()) {  // not closed: an exception on the way; leave no half video
      video_.release();
      std::error_code ec;
      std::filesystem::remove(io::temporary_for(video_path_), ec);
    }
  }
  frame_sink(const frame_sink&) = delete;
  frame_sink& operator=(const frame_sink&) = delete;

 private:
  void open_video(cv::Size size) {
    struct choice {
      const char* extension;
      const char* fourcc;
    };
    for (const choice c : {choice{".mp4", "mp4v"}, choice{".avi", "MJPG"}}) {
      const auto path = directory_ / (stem_ + c.extension);
      if (video_.open(io::temporary_for(path).string(), cv::VideoWriter::fourcc(c.fourcc[0], c.fourcc[1], c.fourcc[2], c.fourcc[3]), fps_, size)) {
        video_path_ = path;
        codec_ = c.fourcc;
        return;
      }
    }
  }

  std::filesystem::path directory_;
  std::string stem_;
  double fps_;
  bool png_;
  int count_ = 0;
  cv::VideoWriter video_;
  std::filesystem::path video_path_;
  std::string codec_;
};

}  // namespace tdflutter::render
