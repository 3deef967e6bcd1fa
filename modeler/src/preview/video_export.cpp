#include "preview/video_export.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QUuid>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace somod::modeler {

namespace {

struct Codec {
  const char* extension;
  const char* name;
  char fourcc[4];
  int backend;
};

const Codec kCodecs[] = {
    {"avi", "Motion JPEG", {'M', 'J', 'P', 'G'}, cv::CAP_OPENCV_MJPEG},
    {"mp4", "MPEG-4", {'m', 'p', '4', 'v'}, cv::CAP_FFMPEG},
    {"m4v", "MPEG-4", {'m', 'p', '4', 'v'}, cv::CAP_FFMPEG},
};

const Codec* codecOf(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  for (const Codec& c : kCodecs)
    if (suffix == QLatin1String(c.extension)) return &c;
  return nullptr;
}

}  // namespace

VideoExport::VideoExport() = default;

VideoExport::~VideoExport() {
  discard();
}

QString VideoExport::codecFor(const QString& path) {
  const Codec* c = codecOf(path);
  return c ? QString::fromLatin1(c->name) : QString();
}

bool VideoExport::isOpen() const {
  return writer_ && writer_->isOpened();
}

bool VideoExport::open(const QString& path, double fps, int width, int height, QString* why) {
  discard();
  const Codec* codec = codecOf(path);
  auto fail = [&](const QString& message) {
    if (why) *why = message;
    discard();
    return false;
  };
  if (codec == nullptr)
    return fail(QObject::tr("%1: a video is .avi (Motion JPEG) or .mp4 (MPEG-4), not '.%2'")
                    .arg(path, QFileInfo(path).suffix()));
  if (!(fps >= 0.1 && fps <= 240.0))
    return fail(QObject::tr("%1: %2 frames per second is not 0.1 to 240").arg(path).arg(fps));
  if (width < 16 || height < 16)
    return fail(QObject::tr("%1: frames of %2x%3 pixels are too small for a video")
                    .arg(path)
                    .arg(width)
                    .arg(height));
  const QFileInfo target(path);
  if (!target.absoluteDir().exists())
    return fail(QObject::tr("%1: the folder %2 does not exist").arg(path, target.absolutePath()));
  path_ = target.absoluteFilePath();
  // Same folder (the rename stays on one file system), same extension (it picks the container).
  temporary_ = target.absoluteDir().filePath(
      QStringLiteral(".%1.tmp-%2.%3")
          .arg(target.completeBaseName(), QUuid::createUuid().toString(QUuid::Id128).left(8),
               target.suffix()));
  // Codecs want even sizes; the frames are scaled to it.
  width_ = width & ~1;
  height_ = height & ~1;
  writer_ = std::make_unique<cv::VideoWriter>();
  try {
    writer_->open(temporary_.toStdString(), codec->backend,
                  cv::VideoWriter::fourcc(codec->fourcc[0], codec->fourcc[1], codec->fourcc[2],
                                          codec->fourcc[3]),
                  fps, cv::Size(width_, height_), true);
  } catch (const std::exception& e) {
    return fail(QObject::tr("%1: OpenCV's writer failed: %2").arg(path, e.what()));
  }
  if (!writer_->isOpened())
    return fail(QObject::tr("%1: OpenCV's video writer cannot write %2 here (no codec, or the "
                            "folder is not writable); .avi (Motion JPEG) always works")
                    .arg(path, QString::fromLatin1(codec->name)));
  return true;
}

bool VideoExport::write(const QImage& frame, QString* why) {
  if (!isOpen()) {
    if (why) *why = QObject::tr("no video is open");
    return false;
  }
  if (frame.isNull()) {
    if (why) *why = QObject::tr("%1: nothing was drawn to put in the video").arg(path_);
    return false;
  }
  QImage bgr = frame.size() == QSize(width_, height_)
                   ? frame
                   : frame.scaled(width_, height_, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  bgr = bgr.convertToFormat(QImage::Format_BGR888);
  const cv::Mat mat(bgr.height(), bgr.width(), CV_8UC3, const_cast<uchar*>(bgr.constBits()),
                    std::size_t(bgr.bytesPerLine()));
  writer_->write(mat);
  ++frames_;
  return true;
}

bool VideoExport::finish(QString* why) {
  if (!isOpen()) {
    if (why) *why = QObject::tr("no video is open");
    return false;
  }
  writer_->release();
  writer_.reset();
  const QFileInfo written(temporary_);
  if (!written.exists() || written.size() == 0) {
    if (why) *why = QObject::tr("%1: the video writer wrote nothing").arg(path_);
    discard();
    return false;
  }
  if (std::rename(QFile::encodeName(temporary_).constData(),
                  QFile::encodeName(path_).constData()) != 0) {
    if (why)
      *why = QObject::tr("%1: cannot move the video into place: %2")
                 .arg(path_, QString::fromLocal8Bit(std::strerror(errno)));
    discard();
    return false;
  }
  temporary_.clear();
  return true;
}

void VideoExport::discard() {
  if (writer_) writer_->release();
  writer_.reset();
  if (!temporary_.isEmpty()) QFile::remove(temporary_);
  temporary_.clear();
  frames_ = 0;
}

}  // namespace somod::modeler
