// Internal: PNG files through libpng. (OpenCV's imgcodecs would do, but Debian builds it
// with GDAL and a hundred libraries that cost every somod process 0.15 s to load.)
#pragma once

#include <opencv2/core.hpp>

#include <string>

#include "somod/formats/diagnostics.h"

namespace somod::runtime::detail {

/// Writes an 8-bit BGR (CV_8UC3) or grey (CV_8UC1) image; returns an error message or "".
std::string writePng(const std::string& path, const cv::Mat& image);
/// The same for the picture writers: an "unwritable" diagnostic naming the file, or none.
formats::Diagnostics writePicture(const std::string& path, const cv::Mat& image);

}  // namespace somod::runtime::detail
