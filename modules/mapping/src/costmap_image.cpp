// costmap.png (costmap_image.h): cells coloured by cost, a legend column and a 1 m scale bar.
#include "lightnav/mapping/costmap_image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

#include "lightnav/common/atomic_file.h"

namespace lightnav::mapping {

namespace {

// BGR colours of the legend's classes; inflated costs run from pale yellow (1) to dark orange (252).
const cv::Vec3b kFreeColour{255, 255, 255}, kUnknownColour{150, 150, 150}, kLethalColour{0, 0, 0},
    kInscribedColour{140, 30, 120};

cv::Vec3b inflatedColour(int cost) {
  const double t = (cost - 1) / 251.0;
  return {std::uint8_t(200 * (1 - t)), std::uint8_t(250 - 170 * t), std::uint8_t(255 - 55 * t)};
}

cv::Vec3b colourOf(std::uint8_t c) {
  switch (c) {
    case cost::kFree: return kFreeColour;
    case cost::kNoInformation: return kUnknownColour;
    case cost::kLethal: return kLethalColour;
    case cost::kInscribed: return kInscribedColour;
    default: return inflatedColour(c);
  }
}

void legendLabel(cv::Mat& img, const std::string& text, int x, int y) {
  cv::putText(img, text, {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
}

void swatch(cv::Mat& img, const cv::Vec3b& colour, const std::string& text, int x, int y) {
  cv::rectangle(img, cv::Rect(x, y - 12, 18, 14), cv::Scalar(colour[0], colour[1], colour[2]), cv::FILLED);
  cv::rectangle(img, cv::Rect(x, y - 12, 18, 14), cv::Scalar(60, 60, 60), 1);
  legendLabel(img, text, x + 26, y);
}

}  // namespace

std::string encodeCostmapPng(const Costmap& c, int pxPerCell) {
  if (pxPerCell < 1) throw std::invalid_argument("encodeCostmapPng: px_per_cell must be at least 1");
  const int mapW = c.width * pxPerCell, mapH = c.height * pxPerCell, legendW = 230, margin = 10;
  cv::Mat img(std::max(mapH, 260) + 2 * margin, mapW + legendW + 3 * margin, CV_8UC3, cv::Scalar(245, 245, 245));
  cv::Mat cells(c.height, c.width, CV_8UC3);
  for (int cy = 0; cy < c.height; ++cy)
    for (int cx = 0; cx < c.width; ++cx) cells.at<cv::Vec3b>(c.height - 1 - cy, cx) = colourOf(c.at(cx, cy));
  if (c.width > 0 && c.height > 0) {
    cv::Mat scaled;
    cv::resize(cells, scaled, {mapW, mapH}, 0, 0, cv::INTER_NEAREST);
    scaled.copyTo(img(cv::Rect(margin, margin, mapW, mapH)));
  }
  cv::rectangle(img, cv::Rect(margin - 1, margin - 1, mapW + 2, mapH + 2), cv::Scalar(60, 60, 60), 1);

  const int x = mapW + 2 * margin;
  int y = margin + 16;
  legendLabel(img, "costmap (costmap_2d values)", x, y);
  swatch(img, kLethalColour, "254 lethal (occupied)", x, y += 26);
  swatch(img, kInscribedColour, "253 inscribed", x, y += 24);
  y += 24;
  for (int i = 0; i < 120; ++i) {  // the inflated cost scale, 252 at the left
    const cv::Vec3b col = inflatedColour(252 - i * 251 / 119);
    cv::line(img, {x + i, y - 12}, {x + i, y + 2}, cv::Scalar(col[0], col[1], col[2]));
  }
  legendLabel(img, "252 .. 1", x + 128, y);
  legendLabel(img, "inflated: 252 exp(-k(d-r))", x, y += 20);
  swatch(img, kFreeColour, "0 free", x, y += 26);
  swatch(img, kUnknownColour, "255 no information", x, y += 24);
  // 1 m scale bar.
  const int barPx = int(std::lround(pxPerCell / c.resolution));
  y += 30;
  cv::line(img, {x, y}, {x + barPx, y}, cv::Scalar(30, 30, 30), 2);
  legendLabel(img, "1 m", x + barPx + 8, y + 5);

  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("encodeCostmapPng: PNG encoding failed");
  return std::string(png.begin(), png.end());
}

void writeCostmapImage(const std::string& path, const Costmap& c, int pxPerCell) {
  writeFileAtomically(path, encodeCostmapPng(c, pxPerCell));
}

}  // namespace lightnav::mapping
