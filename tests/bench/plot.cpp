// The experiments' pictures, drawn with OpenCV (no plotting library): line plots of series
// read from a JSON file, and a row of PNGs side by side with captions (a sequence of frames).
//
//   plot lines SPEC.json OUT.png
//     SPEC: {"title": "...", "x_label": "...", "y_label": "...", "log_x": false,
//            "y_range": [0, 1], "series": [{"name": "...", "x": [...], "y": [...],
//            "dashed": false}]}
//   plot row OUT.png CAPTION=IN.png...
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

const cv::Scalar kColours[] = {{200, 80, 30},  {40, 140, 40}, {30, 60, 200},
                               {150, 60, 150}, {0, 150, 200}, {90, 90, 90}};  // BGR
constexpr int kTileHeight = 400;  // pixels of a picture in a row
constexpr int kWidth = 760, kHeight = 480, kLeft = 70, kRight = 180, kTop = 60, kBottom = 60;

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale = 0.45,
          const cv::Scalar& colour = {0, 0, 0}) {
  cv::putText(image, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

int lines(const std::string& specFile, const std::string& out) {
  std::ifstream in(specFile);
  const nlohmann::json spec = nlohmann::json::parse(in);
  const bool logX = spec.value("log_x", false);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : spec["series"]) {
    for (double x : s["x"]) x0 = std::min(x0, x), x1 = std::max(x1, x);
    for (double y : s["y"]) y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  if (spec.contains("y_range")) y0 = spec["y_range"][0], y1 = spec["y_range"][1];
  const auto fx = [&](double x) { return logX ? std::log2(x) : x; };
  if (fx(x1) <= fx(x0)) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  const int w = kWidth - kLeft - kRight, h = kHeight - kTop - kBottom;
  const auto px = [&](double x, double y) {
    return cv::Point(kLeft + static_cast<int>(w * (fx(x) - fx(x0)) / (fx(x1) - fx(x0))),
                     kTop + static_cast<int>(h * (1.0 - (y - y0) / (y1 - y0))));
  };
  cv::Mat image(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int k = 0; k <= 5; ++k) {  // horizontal grid and y ticks
    const double y = y0 + (y1 - y0) * k / 5.0;
    cv::line(image, px(x0, y), px(x1, y), {225, 225, 225});
    text(image, number(std::round(y * 1000) / 1000), px(x0, y) + cv::Point(-50, 4));
  }
  std::vector<double> ticks;
  for (const auto& s : spec["series"])
    for (double x : s["x"])
      if (std::find(ticks.begin(), ticks.end(), x) == ticks.end()) ticks.push_back(x);
  for (double x : ticks) {
    cv::line(image, px(x, y0), px(x, y1), {235, 235, 235});
    text(image, number(x), px(x, y0) + cv::Point(-10, 18));
  }
  cv::rectangle(image, px(x0, y1), px(x1, y0), {0, 0, 0});
  int k = 0;
  for (const auto& s : spec["series"]) {
    const cv::Scalar c = kColours[k % 6];
    const bool dashed = s.value("dashed", false);
    for (std::size_t i = 0; i < s["x"].size(); ++i) {
      const cv::Point p = px(s["x"][i], s["y"][i]);
      cv::circle(image, p, 3, c, cv::FILLED, cv::LINE_AA);
      if (i > 0) {
        const cv::Point q = px(s["x"][i - 1], s["y"][i - 1]);
        if (!dashed) cv::line(image, q, p, c, 2, cv::LINE_AA);
        for (int d = 0; dashed && d < 10; d += 2)
          cv::line(image, q + (p - q) * d / 10, q + (p - q) * (d + 1) / 10, c, 2, cv::LINE_AA);
      }
    }
    const cv::Point key(kWidth - kRight + 15, kTop + 20 + 22 * k);
    cv::line(image, key, key + cv::Point(20, 0), c, 2, cv::LINE_AA);
    text(image, s["name"].get<std::string>(), key + cv::Point(26, 5));
    ++k;
  }
  text(image, spec.value("title", ""), {kLeft, 24}, 0.6);
  text(image, spec.value("x_label", ""), {kLeft + w / 2 - 60, kHeight - 15});
  text(image, spec.value("y_label", ""), {8, kTop - 14});
  return cv::imwrite(out, image) ? 0 : 1;
}

int row(const std::string& out, const std::vector<std::string>& items) {
  std::vector<cv::Mat> tiles;
  int height = 0;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    const std::string caption = eq == std::string::npos ? "" : item.substr(0, eq);
    cv::Mat tile = cv::imread(eq == std::string::npos ? item : item.substr(eq + 1));
    if (tile.empty()) {
      std::fprintf(stderr, "plot: cannot read %s\n", item.c_str());
      return 1;
    }
    if (tile.rows > kTileHeight)  // a row of full-size frames would be too wide to read
      cv::resize(tile, tile, {}, static_cast<double>(kTileHeight) / tile.rows,
                 static_cast<double>(kTileHeight) / tile.rows, cv::INTER_AREA);
    cv::copyMakeBorder(tile, tile, 0, 28, 2, 2, cv::BORDER_CONSTANT, {255, 255, 255});
    text(tile, caption, {8, tile.rows - 9}, 0.5);
    height = std::max(height, tile.rows);
    tiles.push_back(tile);
  }
  for (cv::Mat& t : tiles)
    cv::copyMakeBorder(t, t, 0, height - t.rows, 0, 0, cv::BORDER_CONSTANT, {255, 255, 255});
  cv::Mat all;
  cv::hconcat(tiles, all);
  return cv::imwrite(out, all) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "lines" && argc == 4) return lines(argv[2], argv[3]);
    if (mode == "row" && argc >= 4)
      return row(argv[2], std::vector<std::string>(argv + 3, argv + argc));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plot: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr,
               "usage: plot lines SPEC.json OUT.png | plot row OUT.png CAPTION=IN.png...\n");
  return 2;
}
