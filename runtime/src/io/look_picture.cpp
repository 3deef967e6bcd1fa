// Pictures of what the eyes see, after the paper's Figures 4 and 6: both retinas (1D strips
// stretched for viewing), the candidate regions, and the region in focus after the saccade.
#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "png.h"
#include "somod/runtime/output.h"

namespace somod::runtime {

namespace {

cv::Mat grey(const RetinaImage& img, int scaleX, int scaleY) {
  cv::Mat m(img.height, img.width, CV_32F, const_cast<float*>(img.intensity.data()));
  cv::Mat big, bytes, colour;
  cv::resize(m, big, cv::Size(img.width * scaleX, img.height * scaleY), 0, 0, cv::INTER_NEAREST);
  big.convertTo(bytes, CV_8U, 255.0);
  cv::cvtColor(bytes, colour, cv::COLOR_GRAY2BGR);
  return colour;
}

void label(cv::Mat& canvas, const std::string& text, cv::Point at, double scale = 0.45) {
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(40, 40, 40), 1,
              cv::LINE_AA);
}

void paste(cv::Mat& canvas, const cv::Mat& img, int x, int y) {
  img.copyTo(canvas(cv::Rect(x, y, img.cols, img.rows)));
  cv::rectangle(canvas, cv::Rect(x - 1, y - 1, img.cols + 2, img.rows + 2),
                cv::Scalar(120, 120, 120), 1);
}

}  // namespace

formats::Diagnostics writeLookPicture(const Look& look, const std::vector<std::string>& caption,
                                      const std::string& path,
                                      const std::vector<char>& passedOver) {
  const bool strips = look.left.height == 1;
  const int sx = strips ? std::max(1, 640 / std::max(look.left.width, 1))
                        : std::max(1, 256 / std::max(look.left.width, 1));
  const int sy = strips ? 36 : sx;
  const cv::Mat left = grey(look.left, sx, sy), right = grey(look.right, sx, sy);
  cv::Mat fovea;
  const Observation* obs = look.observation ? &*look.observation : nullptr;
  // Without a saccade (an extractor that reads the strips) the strips above are all there is.
  if (obs != nullptr && obs->fovea.saccade && obs->fovea.patch.width > 0) {
    const int fs = std::max(4, 200 / std::max(obs->fovea.patch.height, 1));
    fovea = grey(obs->fovea.patch, fs, fs);
    // Outline of the region's pixels in the foveal view.
    for (int y = 0; y < obs->fovea.patch.height; ++y)
      for (int x = 0; x < obs->fovea.patch.width; ++x)
        if (obs->fovea.mask[static_cast<std::size_t>(y * obs->fovea.patch.width + x)])
          cv::rectangle(fovea, cv::Rect(x * fs, y * fs, fs, fs), cv::Scalar(0, 150, 255), 1);
  }
  const int margin = 16, textHeight = 18;
  const int width = std::max(strips ? left.cols : 2 * left.cols + margin, fovea.cols) + 2 * margin;
  // Strips: a row of text for the regions' depths between the two retinas.
  const int retinas = strips ? left.rows * 2 + 4 * textHeight : left.rows + textHeight;
  const int height = margin + retinas + (fovea.empty() ? 0 : fovea.rows + 2 * textHeight) +
                     static_cast<int>(caption.size()) * textHeight + 2 * margin;
  int textWidth = 0;  // the caption must fit
  for (const std::string& line : caption) {
    int baseline = 0;
    textWidth = std::max(textWidth,
                         cv::getTextSize(line, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline).width);
  }
  cv::Mat canvas(height, std::max({width, 520, textWidth + 2 * margin}), CV_8UC3,
                 cv::Scalar(250, 250, 250));
  int y = margin + textHeight;
  label(canvas, strips ? "left retina" : "left retina (before the saccade)",
        cv::Point(margin, y - 5));
  paste(canvas, left, margin, y);
  int rightX = margin, rightY = y + left.rows + 2 * textHeight + 4;
  if (!strips) {
    rightX = margin + left.cols + margin;
    rightY = y;
  }
  label(canvas, "right retina", cv::Point(rightX, rightY - 5));
  paste(canvas, right, rightX, rightY);
  // Candidate regions on the left retina; the attended one in orange. A strip's depth
  // labels go on the first of two lines where they clear the labels already there (regions
  // side by side, a box's two faces, would write one depth over the other).
  std::array<std::vector<std::pair<int, int>>, 2> placed;  // each line's labels, [x0, x1)
  const auto clear = [&](int line, int x0, int x1) {
    for (const auto& [a, b] : placed[static_cast<std::size_t>(line)])
      if (x0 < b + 4 && a < x1 + 4) return false;
    return true;
  };
  for (std::size_t i = 0; i < look.regions.size(); ++i) {
    const Region& r = look.regions[i];
    // The attended region orange, the others blue, specks attention passed over grey.
    const bool speck = i < passedOver.size() && passedOver[i] != 0;
    const cv::Scalar colour = static_cast<int>(i) == look.focus ? cv::Scalar(0, 140, 255)
                              : speck                           ? cv::Scalar(150, 150, 150)
                                                                : cv::Scalar(200, 120, 0);
    cv::rectangle(
        canvas, cv::Rect(margin + r.x0 * sx, y + r.y0 * sy, (r.x1 - r.x0) * sx, (r.y1 - r.y0) * sy),
        colour, speck ? 1 : 2);
    char depth[32];
    std::snprintf(depth, sizeof depth, "%.2f m", r.depth);
    const int x = margin + r.x0 * sx;
    int line = 0;
    if (strips) {
      int baseline = 0;
      const int w = cv::getTextSize(depth, cv::FONT_HERSHEY_SIMPLEX, 0.38, 1, &baseline).width;
      line = !clear(0, x, x + w) && clear(1, x, x + w) ? 1 : 0;
      placed[static_cast<std::size_t>(line)].emplace_back(x, x + w);
    }
    label(canvas, depth, cv::Point(x, y + (strips ? left.rows + 12 * line : r.y1 * sy) + 13), 0.38);
  }
  y = std::max(rightY + right.rows, y + left.rows) + 2 * textHeight;
  if (!fovea.empty()) {
    label(canvas,
          strips ? "region in focus after the saccade: a vertical scan of strips"
                 : "region in focus after the saccade",
          cv::Point(margin, y - 5));
    paste(canvas, fovea, margin, y);
    y += fovea.rows + textHeight;
  }
  for (const std::string& line : caption) {
    y += textHeight;
    label(canvas, line, cv::Point(margin, y), 0.5);
  }
  return detail::writePicture(path, canvas);
}

}  // namespace somod::runtime
