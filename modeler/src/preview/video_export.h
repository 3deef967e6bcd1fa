// A video of a run through OpenCV's writer (cv::VideoWriter). The container and codec come
// from the file's extension: .avi is Motion JPEG, written by OpenCV itself and so always
// available; .mp4 and .m4v are MPEG-4 Part 2, through FFmpeg where OpenCV has it. Frames go
// to a temporary file beside the target, renamed over it when the video is finished, so an
// interrupted export never leaves a half-written video under the name asked for.
#pragma once

#include <QImage>
#include <QString>

#include <memory>

namespace cv {
class VideoWriter;
}

namespace somod::modeler {

/// One video being written.
class VideoExport {
 public:
  VideoExport();
  ~VideoExport();  ///< an unfinished video is removed
  VideoExport(const VideoExport&) = delete;
  VideoExport& operator=(const VideoExport&) = delete;

  /// What the extension of path asks for ("Motion JPEG", "MPEG-4"), or empty when it is no
  /// video format this writes.
  static QString codecFor(const QString& path);

  /// Starts a video at path: fps frames per second (0.1 to 240), frames of width x height
  /// pixels (even, at least 16). False with why: an unknown extension, no codec for it here,
  /// a folder that cannot be written.
  bool open(const QString& path, double fps, int width, int height, QString* why);
  bool isOpen() const;
  /// Appends a frame (scaled to the video's size when it differs); false with why.
  bool write(const QImage& frame, QString* why);
  /// Finishes the video and moves it to its name; false with why (nothing left behind).
  bool finish(QString* why);
  /// Frames written so far.
  int frames() const { return frames_; }

 private:
  void discard();

  std::unique_ptr<cv::VideoWriter> writer_;
  QString path_, temporary_;
  int width_ = 0, height_ = 0, frames_ = 0;
};

}  // namespace somod::modeler
