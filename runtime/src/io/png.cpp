#include "png.h"

#include <png.h>

#include <cstring>

namespace somod::runtime::detail {

std::string writePng(const std::string& path, const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1))
    return "only 8-bit grey or colour images are written";
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.cols);
  png.height = static_cast<png_uint_32>(image.rows);
  png.format = image.channels() == 3 ? PNG_FORMAT_BGR : PNG_FORMAT_GRAY;
  const cv::Mat contiguous = image.isContinuous() ? image : image.clone();
  if (png_image_write_to_file(&png, path.c_str(), 0, contiguous.data,
                              static_cast<png_int_32>(contiguous.step[0]), nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    return message.empty() ? "cannot write the PNG" : message;
  }
  return "";
}

formats::Diagnostics writePicture(const std::string& path, const cv::Mat& image) {
  formats::Diagnostics out;
  const std::string error = writePng(path, image);
  if (!error.empty()) {
    formats::Diagnostic d;
    d.code = "unwritable";
    d.file = path;
    d.message = "cannot write the picture: " + error;
    out.add(std::move(d));
  }
  return out;
}

}  // namespace somod::runtime::detail
