#include "decoration.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lightnav/common/geometry.h"

namespace lightnav::render::detail {
namespace {

// Channels are R, G, B in that order throughout (OpenCV's drawing does not care about the order).
using Colour = cv::Scalar;

int randomInt(Random& rng, int lo, int hi) {  // [lo, hi]
  return lo + int(rng.uniform() * (hi - lo + 1));
}

Colour hsv(double hueDeg, double s, double v) {
  const double c = v * s, hp = std::fmod(hueDeg, 360.0) / 60.0;
  const double x = c * (1 - std::abs(std::fmod(hp, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (hp < 1) r = c, g = x;
  else if (hp < 2) r = x, g = c;
  else if (hp < 3) g = c, b = x;
  else if (hp < 4) g = x, b = c;
  else if (hp < 5) r = x, b = c;
  else r = c, b = x;
  const double m = v - c;
  return Colour(255 * (r + m), 255 * (g + m), 255 * (b + m));
}

Colour vivid(Random& rng) { return hsv(rng.uniform(0, 360), rng.uniform(0.55, 1.0), rng.uniform(0.45, 1.0)); }
Colour pastel(Random& rng) { return hsv(rng.uniform(0, 360), rng.uniform(0.10, 0.30), rng.uniform(0.78, 0.92)); }
Colour grey(double v) { return Colour(v, v, v); }
Colour shifted(const Colour& c, double delta) {
  return Colour(std::clamp(c[0] + delta, 0.0, 255.0), std::clamp(c[1] + delta, 0.0, 255.0),
                std::clamp(c[2] + delta, 0.0, 255.0));
}
Colour scaled(const Colour& c, double f) { return Colour(c[0] * f, c[1] * f, c[2] * f); }
double luminance(const Colour& c) { return 0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2]; }
// Black or white, whichever stands out on `background`.
Colour contrasting(const Colour& background) { return luminance(background) > 128 ? grey(20) : grey(240); }

std::string randomWord(Random& rng, int minLen, int maxLen) {
  std::string w;
  const int n = randomInt(rng, minLen, maxLen);
  for (int i = 0; i < n; ++i) w += char('A' + randomInt(rng, 0, 25));
  return w;
}

cv::Rect clipped(const cv::Rect& r, const cv::Mat& img) { return r & cv::Rect(0, 0, img.cols, img.rows); }

// Designs skip regions too small to hold them (a tiny wall or a clipped rectangle).
bool tooSmall(const cv::Mat& roi) { return roi.cols < 6 || roi.rows < 6; }

void fillRect(cv::Mat& img, const cv::Rect& r, const Colour& c) {
  const cv::Rect k = clipped(r, img);
  if (k.area() > 0) img(k).setTo(c);
}

void frame(cv::Mat& roi, int thickness, const Colour& c) {
  cv::rectangle(roi, cv::Rect(0, 0, roi.cols, roi.rows), c, thickness, cv::LINE_8);
}

// ---- designs: each fills a whole region of interest -------------------------------------------

void checker(cv::Mat& roi, Random& rng) {
  if (tooSmall(roi)) return;
  const int cell = randomInt(rng, 6, 18);
  const Colour a = vivid(rng), b = contrasting(a);
  for (int y = 0; y < roi.rows; y += cell)
    for (int x = 0; x < roi.cols; x += cell)
      fillRect(roi, cv::Rect(x, y, cell, cell), ((x / cell + y / cell) % 2) ? a : b);
}

void confetti(cv::Mat& roi, Random& rng) {
  if (tooSmall(roi)) return;
  roi.setTo(pastel(rng));
  const int n = std::max(8, roi.cols * roi.rows / 200);
  const int maxSize = std::max(4, std::min(roi.cols, roi.rows) / 5);
  for (int i = 0; i < n; ++i) {
    const cv::Point c(randomInt(rng, 0, roi.cols - 1), randomInt(rng, 0, roi.rows - 1));
    const int s = randomInt(rng, 3, maxSize);
    const Colour col = vivid(rng);
    switch (randomInt(rng, 0, 2)) {
      case 0: cv::circle(roi, c, s / 2, col, cv::FILLED, cv::LINE_AA); break;
      case 1: cv::rectangle(roi, cv::Rect(c.x - s / 2, c.y - s / 2, s, randomInt(rng, 3, maxSize)), col, cv::FILLED); break;
      default: {
        std::vector<cv::Point> tri = {c, c + cv::Point(randomInt(rng, -s, s), randomInt(rng, -s, s)),
                                      c + cv::Point(randomInt(rng, -s, s), randomInt(rng, -s, s))};
        cv::fillConvexPoly(roi, tri, col, cv::LINE_AA);
      }
    }
  }
}

void stripes(cv::Mat& roi, Random& rng) {
  if (tooSmall(roi)) return;
  const Colour a = vivid(rng), b = vivid(rng);
  roi.setTo(a);
  const int period = randomInt(rng, 10, 28), width = std::max(3, period / 2);
  const int dir = rng.uniform() < 0.5 ? 1 : -1;
  for (int k = -roi.rows; k < roi.cols + roi.rows; k += period)
    cv::line(roi, cv::Point(k, 0), cv::Point(k + dir * roi.rows, roi.rows), b, width, cv::LINE_AA);
  // Cross bars so the stripes have corners, not only edges.
  const int bars = randomInt(rng, 2, 5);
  for (int i = 1; i <= bars; ++i) {
    const int y = roi.rows * i / (bars + 1);
    fillRect(roi, cv::Rect(0, y - 2, roi.cols, 4), contrasting(a));
  }
}

void concentric(cv::Mat& roi, Random& rng) {
  if (tooSmall(roi)) return;
  roi.setTo(pastel(rng));
  const Colour a = vivid(rng), b = contrasting(a);
  const int step = randomInt(rng, 5, 12);
  const bool circles = rng.uniform() < 0.5;
  for (int k = 0, i = 0; 2 * k < std::min(roi.cols, roi.rows); k += step, ++i) {
    if (circles) {
      cv::circle(roi, cv::Point(roi.cols / 2, roi.rows / 2), std::max(1, std::min(roi.cols, roi.rows) / 2 - k),
                 i % 2 ? a : b, cv::FILLED, cv::LINE_AA);
    } else {
      fillRect(roi, cv::Rect(k, k, roi.cols - 2 * k, roi.rows - 2 * k), i % 2 ? a : b);
    }
  }
  // Square markers on the rings: curves alone give a corner detector little to hold on to.
  const int markers = randomInt(rng, 6, 14), size = std::max(3, step);
  for (int i = 0; i < markers; ++i)
    fillRect(roi, cv::Rect(randomInt(rng, 0, roi.cols - size), randomInt(rng, 0, roi.rows - size), size, size),
             i % 2 ? a : b);
}

void blockCode(cv::Mat& roi, Random& rng) {  // a QR-like pattern: strong corners everywhere
  if (tooSmall(roi)) return;
  roi.setTo(grey(245));
  const int n = randomInt(rng, 9, 17);
  const int cell = std::max(2, std::min(roi.cols, roi.rows) / (n + 2));
  const int x0 = (roi.cols - n * cell) / 2, y0 = (roi.rows - n * cell) / 2;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (rng.uniform() < 0.5) fillRect(roi, cv::Rect(x0 + i * cell, y0 + j * cell, cell, cell), grey(15));
  for (const cv::Point& f : {cv::Point(0, 0), cv::Point(n - 3, 0), cv::Point(0, n - 3)}) {
    fillRect(roi, cv::Rect(x0 + f.x * cell, y0 + f.y * cell, 3 * cell, 3 * cell), grey(15));
    fillRect(roi, cv::Rect(x0 + f.x * cell + cell / 2, y0 + f.y * cell + cell / 2, 2 * cell, 2 * cell), grey(245));
    fillRect(roi, cv::Rect(x0 + f.x * cell + cell, y0 + f.y * cell + cell, cell, cell), grey(15));
  }
}

void mosaic(cv::Mat& roi, Random& rng) {  // pixel-art squares in a few colours
  if (tooSmall(roi)) return;
  std::vector<Colour> palette;
  for (int i = 0; i < 4; ++i) palette.push_back(vivid(rng));
  palette.push_back(grey(240));
  const int cell = randomInt(rng, 5, 14);
  for (int y = 0; y < roi.rows; y += cell)
    for (int x = 0; x < roi.cols; x += cell)
      fillRect(roi, cv::Rect(x, y, cell, cell), palette[randomInt(rng, 0, int(palette.size()) - 1)]);
}

void textLines(cv::Mat& roi, Random& rng, const Colour& ink, double scale) {
  if (tooSmall(roi)) return;
  const int lineHeight = std::max(6, int(22 * scale * 1.5));
  for (int y = lineHeight; y < roi.rows - 2; y += lineHeight) {
    std::string line;
    while (int(line.size()) * 12 * scale < roi.cols * 0.9) line += randomWord(rng, 2, 7) + " ";
    cv::putText(roi, line, cv::Point(2, y), cv::FONT_HERSHEY_SIMPLEX, scale, ink, 1, cv::LINE_AA);
  }
}

void poster(cv::Mat& roi, Random& rng) {
  if (tooSmall(roi)) return;
  const Colour paper = rng.uniform() < 0.5 ? grey(240) : pastel(rng);
  roi.setTo(paper);
  const Colour ink = grey(25), accent = vivid(rng);
  const int h = roi.rows, w = roi.cols;
  // Title band, picture, body text, and a code or barcode at the bottom.
  const int titleH = std::max(10, h / 7);
  fillRect(roi, cv::Rect(0, 0, w, titleH), accent);
  cv::putText(roi, randomWord(rng, 4, 8), cv::Point(w / 12, titleH * 3 / 4), cv::FONT_HERSHEY_DUPLEX,
              std::max(0.3, titleH / 30.0), contrasting(accent), std::max(1, titleH / 14), cv::LINE_AA);
  cv::Mat picture = roi(clipped(cv::Rect(w / 10, titleH + h / 20, w * 8 / 10, h * 2 / 5), roi));
  if (rng.uniform() < 0.5) confetti(picture, rng);
  else mosaic(picture, rng);
  cv::Mat body = roi(clipped(cv::Rect(w / 10, titleH + h / 20 + h * 2 / 5, w * 8 / 10, h / 4), roi));
  textLines(body, rng, ink, 0.3);
  cv::Mat code = roi(clipped(cv::Rect(w / 10, h * 4 / 5, std::min(w / 3, h / 6 + 2), h / 6), roi));
  blockCode(code, rng);
  frame(roi, std::max(2, w / 40), grey(30));
}

void tvScreen(cv::Mat& roi, Random& rng) {
  if (tooSmall(roi)) return;
  roi.setTo(grey(18));  // bezel
  const int b = std::max(3, roi.cols / 25);
  cv::Mat screen = roi(cv::Rect(b, b, roi.cols - 2 * b, roi.rows - 2 * b));
  const int w = screen.cols, h = screen.rows;
  switch (randomInt(rng, 0, 2)) {
    case 0: {  // a city at dusk: sky gradient, sun, buildings with lit windows
      const Colour top = hsv(rng.uniform(200, 260), 0.6, 0.5), bottom = hsv(rng.uniform(10, 50), 0.7, 0.95);
      for (int y = 0; y < h; ++y) {
        const double f = double(y) / h;
        screen.row(y).setTo(top * (1 - f) + bottom * f);
      }
      cv::circle(screen, cv::Point(randomInt(rng, 0, w), h / 2), h / 8, hsv(50, 0.5, 1.0), cv::FILLED, cv::LINE_AA);
      for (int x = 0; x < w;) {
        const int bw = randomInt(rng, w / 14, w / 6), bh = randomInt(rng, h / 4, h * 4 / 5);
        const Colour wall = grey(rng.uniform(25, 70));
        fillRect(screen, cv::Rect(x, h - bh, bw, bh), wall);
        const int win = std::max(2, bw / 7);
        for (int wy = h - bh + win; wy < h - win; wy += 2 * win)
          for (int wx = x + win; wx < x + bw - win; wx += 2 * win)
            if (rng.uniform() < 0.6) fillRect(screen, cv::Rect(wx, wy, win, win), hsv(rng.uniform(40, 60), 0.6, 1.0));
        x += bw + randomInt(rng, 0, w / 30);
      }
      break;
    }
    case 1: {  // colour bars with a caption, like a test card
      const int bars = randomInt(rng, 6, 9);
      for (int i = 0; i < bars; ++i) fillRect(screen, cv::Rect(i * w / bars, 0, w / bars + 1, h * 2 / 3), vivid(rng));
      fillRect(screen, cv::Rect(0, h * 2 / 3, w, h - h * 2 / 3), grey(30));
      cv::Mat bottom = screen(cv::Rect(0, h * 2 / 3, w, h - h * 2 / 3));
      textLines(bottom, rng, grey(230), 0.4);
      break;
    }
    default: {  // a slide: title, bullet points, a chart
      screen.setTo(hsv(rng.uniform(0, 360), 0.5, 0.35));
      cv::putText(screen, randomWord(rng, 5, 9), cv::Point(w / 15, h / 6), cv::FONT_HERSHEY_DUPLEX,
                  std::max(0.3, h / 160.0), grey(245), 1, cv::LINE_AA);
      cv::Mat text = screen(cv::Rect(w / 15, h / 5, w / 2, h * 3 / 4));
      textLines(text, rng, grey(235), 0.35);
      const int bars = randomInt(rng, 4, 7);
      for (int i = 0; i < bars; ++i) {
        const int bh = randomInt(rng, h / 10, h * 2 / 3);
        fillRect(screen, cv::Rect(w * 6 / 10 + i * (w * 3 / 10) / bars, h * 9 / 10 - bh, std::max(2, w / (4 * bars)), bh),
                 vivid(rng));
      }
    }
  }
  // A small logo and a status light on the bezel.
  cv::circle(roi, cv::Point(roi.cols - 2 * b, roi.rows - b / 2), std::max(1, b / 4), hsv(120, 0.9, 0.9), cv::FILLED);
}

void mural(cv::Mat& roi, Random& rng) {
  if (tooSmall(roi)) return;
  const Colour a = vivid(rng), b = vivid(rng);
  for (int y = 0; y < roi.rows; ++y) {
    const double f = double(y) / std::max(1, roi.rows - 1);
    roi.row(y).setTo(a * (1 - f) + b * f);
  }
  const int n = std::max(20, roi.cols * roi.rows / 900);
  const int maxSize = std::max(6, std::min(roi.cols, roi.rows) / 4);
  for (int i = 0; i < n; ++i) {
    const cv::Point c(randomInt(rng, 0, roi.cols - 1), randomInt(rng, 0, roi.rows - 1));
    const Colour col = vivid(rng);
    const int k = randomInt(rng, 0, 9);
    if (k < 5) {
      std::vector<cv::Point> poly;
      const int corners = randomInt(rng, 3, 6), s = randomInt(rng, 4, maxSize);
      const double start = rng.uniform(0, 2 * kPi);
      for (int j = 0; j < corners; ++j) {
        const double ang = start + 2 * kPi * j / corners + rng.uniform(-0.3, 0.3);
        const double rad = s * rng.uniform(0.5, 1.0);
        poly.push_back(c + cv::Point(int(rad * std::cos(ang)), int(rad * std::sin(ang))));
      }
      cv::fillConvexPoly(roi, poly, col, cv::LINE_AA);
    } else if (k < 7) {
      cv::circle(roi, c, randomInt(rng, 2, maxSize / 2), col, cv::FILLED, cv::LINE_AA);
    } else if (k < 9) {
      cv::rectangle(roi, cv::Rect(c.x, c.y, randomInt(rng, 3, maxSize), randomInt(rng, 3, maxSize)), col, cv::FILLED);
    } else {
      cv::line(roi, c, c + cv::Point(randomInt(rng, -maxSize, maxSize), randomInt(rng, -maxSize, maxSize)), col,
               randomInt(rng, 1, 4), cv::LINE_AA);
    }
  }
  frame(roi, std::max(2, roi.cols / 120), grey(40));
}

void noticeBoard(cv::Mat& roi, Random& rng) {  // cork with pinned cards of text
  if (tooSmall(roi)) return;
  roi.setTo(hsv(rng.uniform(25, 35), 0.5, 0.6));
  const int cards = std::max(3, roi.cols * roi.rows / 2500);
  for (int i = 0; i < cards; ++i) {
    const int w = randomInt(rng, roi.cols / 6 + 6, roi.cols / 3 + 8), h = randomInt(rng, roi.rows / 8 + 6, roi.rows / 4 + 8);
    const cv::Rect r = clipped(cv::Rect(randomInt(rng, 0, roi.cols - 4), randomInt(rng, 0, roi.rows - 4), w, h), roi);
    if (r.width < 6 || r.height < 6) continue;
    cv::Mat card = roi(r);
    card.setTo(rng.uniform() < 0.5 ? grey(245) : pastel(rng));
    textLines(card, rng, grey(25), 0.3);
    cv::circle(roi, cv::Point(r.x + r.width / 2, r.y + 2), 2, vivid(rng), cv::FILLED);
  }
}

// Designs for the panels a low camera sees close up, weighted towards isolated shapes with corners
// (a corner detector such as FAST finds L- and T-junctions, hardly the X-junctions of a checker).
void panelDesign(cv::Mat& roi, Random& rng) {
  if (tooSmall(roi)) return;
  const double k = rng.uniform();
  if (k < 0.22) confetti(roi, rng);
  else if (k < 0.40) mosaic(roi, rng);
  else if (k < 0.55) blockCode(roi, rng);
  else if (k < 0.72) noticeBoard(roi, rng);
  else if (k < 0.82) stripes(roi, rng);
  else if (k < 0.92) concentric(roi, rng);
  else checker(roi, rng);
  frame(roi, 2, grey(35));
}

cv::Mat newImage(int width, int height, const Colour& c) { return cv::Mat(height, width, CV_8UC3, c); }

RgbImage toRgbImage(const cv::Mat& m) {
  RgbImage out;
  out.width = m.cols;
  out.height = m.rows;
  out.data.assign(m.data, m.data + std::size_t(m.cols) * m.rows * 3);
  return out;
}

// Adds small per-texel brightness noise, so no surface is perfectly flat in colour.
void addGrain(cv::Mat& img, Random& rng, double amplitude) {
  for (int y = 0; y < img.rows; ++y) {
    auto* p = img.ptr<cv::Vec3b>(y);
    for (int x = 0; x < img.cols; ++x) {
      const int d = int(rng.uniform(-amplitude, amplitude));
      for (int ch = 0; ch < 3; ++ch) p[x][ch] = cv::saturate_cast<uchar>(p[x][ch] + d);
    }
  }
}

// Converts metres on a surface to texels.
struct Scale {
  double u, v;  // texels per metre along columns and rows
  int x(double m) const { return int(std::lround(m * u)); }
  int y(double m) const { return int(std::lround(m * v)); }
  cv::Rect rect(double x0, double y0, double w, double h) const { return cv::Rect(x(x0), y(y0), x(w), y(h)); }
};

}  // namespace

RgbImage paintWall(Random& rng, double lengthM, double heightM, int width, int height) {
  const Scale s{width / lengthM, height / heightM};
  const auto rowOfHeight = [&](double h) { return heightM - h; };  // metres from the top
  const Colour paint = pastel(rng);
  cv::Mat img = newImage(width, height, paint);

  // Wallpaper of staggered blocks: mortar lines meeting in T-junctions everywhere.
  const double blockW = rng.uniform(0.18, 0.30), blockH = rng.uniform(0.07, 0.11);
  const Colour mortar = scaled(paint, 0.6);
  int row = 0;
  for (double top = 0; top < heightM; top += blockH, ++row) {
    const double offset = (row % 2) * blockW / 2;
    for (double left = -offset; left < lengthM; left += blockW) {
      const cv::Rect r = s.rect(left, top, blockW, blockH);
      fillRect(img, r, shifted(paint, rng.uniform(-24, 24)));
      const cv::Rect k = clipped(r, img);
      if (k.area() > 0) cv::rectangle(img, k, mortar, 1, cv::LINE_8);
    }
  }

  // Dado band of patterned panels between 0.12 m and 0.80 m, end to end: what a low camera near
  // the wall sees. A chair rail above it.
  for (double x = rng.uniform(0.0, 0.05); x < lengthM - 0.1;) {
    const double w = std::min(rng.uniform(0.30, 0.60), lengthM - x);
    const double bottom = rng.uniform(0.12, 0.16), top = rng.uniform(0.70, 0.80);
    cv::Rect r = clipped(s.rect(x, rowOfHeight(top), w, top - bottom), img);
    cv::Mat roi = img(r);
    panelDesign(roi, rng);
    x += w + rng.uniform(0.02, 0.08);
  }
  const Colour rail = hsv(rng.uniform(20, 35), 0.5, rng.uniform(0.35, 0.5));
  fillRect(img, s.rect(0, rowOfHeight(0.86), lengthM, 0.04), rail);
  fillRect(img, s.rect(0, rowOfHeight(0.86), lengthM, 0.008), shifted(rail, 70));

  // Murals, posters and TV screens above, without overlaps, along the wall.
  for (double x = rng.uniform(0.1, 0.5); x < lengthM - 0.5;) {
    const double kind = rng.uniform();
    double w, bottom, h;
    if (kind < 0.25) {
      w = rng.uniform(1.4, 2.6), h = rng.uniform(0.8, 1.3), bottom = rng.uniform(0.85, 1.0);
    } else if (kind < 0.65) {
      w = rng.uniform(0.40, 0.75), h = w * rng.uniform(1.2, 1.5), bottom = rng.uniform(0.90, 1.25);
    } else {
      w = rng.uniform(0.9, 1.4), h = w * 0.58, bottom = rng.uniform(0.95, 1.3);
    }
    if (x + w > lengthM - 0.05) break;
    h = std::min(h, heightM - 0.1 - bottom);
    if (h > 0.2) {
      cv::Rect r = clipped(s.rect(x, rowOfHeight(bottom + h), w, h), img);
      cv::Mat roi = img(r);
      if (kind < 0.25) mural(roi, rng);
      else if (kind < 0.65) poster(roi, rng);
      else tvScreen(roi, rng);
    }
    x += w + rng.uniform(0.15, 0.6);
  }

  // Skirting board: 0.10 m of dark wood with a light bevel along its top edge.
  const Colour wood = hsv(rng.uniform(20, 35), 0.55, rng.uniform(0.30, 0.45));
  const cv::Rect skirting = clipped(s.rect(0, rowOfHeight(0.10), lengthM, 0.10), img);
  img(skirting).setTo(wood);
  for (int y = skirting.y + 2; y < skirting.y + skirting.height; y += randomInt(rng, 2, 5))
    cv::line(img, cv::Point(0, y), cv::Point(width - 1, y), shifted(wood, rng.uniform(-12, 12)), 1);
  fillRect(img, cv::Rect(0, skirting.y, width, std::max(1, s.y(0.012))), shifted(wood, 60));
  for (double x = rng.uniform(0.5, 2.0); x < lengthM; x += rng.uniform(1.5, 3.0))  // joints
    fillRect(img, cv::Rect(s.x(x), skirting.y, 1, skirting.height), scaled(wood, 0.5));

  addGrain(img, rng, 4);
  return toRgbImage(img);
}

RgbImage paintFloor(Random& rng, double sizeXM, double sizeYM, int width, int height) {
  const Scale s{width / sizeXM, height / sizeYM};
  const Colour tileA = hsv(rng.uniform(25, 45), rng.uniform(0.15, 0.35), rng.uniform(0.75, 0.88));
  const Colour tileB = hsv(rng.uniform(180, 240), rng.uniform(0.05, 0.2), rng.uniform(0.45, 0.6));
  const Colour grout = grey(60);
  cv::Mat img = newImage(width, height, grout);
  const double tile = 0.5;  // m
  const int sub = 4;        // mosaic cells per tile side
  for (int j = 0; j * tile < sizeYM; ++j) {
    for (int i = 0; i * tile < sizeXM; ++i) {
      const Colour base = shifted(((i + j) % 2) ? tileA : tileB, rng.uniform(-10, 10));
      for (int b = 0; b < sub; ++b)
        for (int a = 0; a < sub; ++a)
          fillRect(img, s.rect(i * tile + a * tile / sub, j * tile + b * tile / sub, tile / sub, tile / sub),
                   shifted(base, rng.uniform(-16, 16)));
      for (int k = 0; k < 14; ++k) {  // speckles
        const cv::Point c(s.x(i * tile + rng.uniform(0.02, tile - 0.02)), s.y(j * tile + rng.uniform(0.02, tile - 0.02)));
        cv::circle(img, c, randomInt(rng, 1, 2), shifted(base, rng.uniform() < 0.5 ? -55 : 45), cv::FILLED);
      }
      const cv::Rect r = clipped(s.rect(i * tile, j * tile, tile, tile), img);
      if (r.area() > 0) cv::rectangle(img, r, grout, 2, cv::LINE_8);
    }
  }
  // A few rugs with bold borders and a patterned field.
  const int rugs = randomInt(rng, 2, 4);
  for (int k = 0; k < rugs; ++k) {
    const double w = rng.uniform(1.2, 2.4), h = rng.uniform(0.9, 1.8);
    const double x = rng.uniform(0.3, std::max(0.31, sizeXM - w - 0.3));
    const double y = rng.uniform(0.3, std::max(0.31, sizeYM - h - 0.3));
    const cv::Rect r = clipped(s.rect(x, y, w, h), img);
    if (r.width < 8 || r.height < 8) continue;
    cv::Mat roi = img(r);
    const Colour border = vivid(rng);
    roi.setTo(border);
    const int bw = std::max(4, s.x(0.12));
    cv::Mat field = roi(cv::Rect(bw, bw, roi.cols - 2 * bw, roi.rows - 2 * bw));
    if (rng.uniform() < 0.5) mosaic(field, rng);
    else stripes(field, rng);
    cv::rectangle(roi, cv::Rect(bw / 2, bw / 2, roi.cols - bw, roi.rows - bw), contrasting(border), 2);
  }
  addGrain(img, rng, 5);
  return toRgbImage(img);
}

RgbImage paintCeiling(Random& rng, double sizeXM, double sizeYM, int width, int height) {
  const Scale s{width / sizeXM, height / sizeYM};
  const Colour panel = grey(rng.uniform(200, 225)), bar = grey(110);
  cv::Mat img = newImage(width, height, bar);
  const double p = 0.6;
  for (int j = 0; j * p < sizeYM; ++j) {
    for (int i = 0; i * p < sizeXM; ++i) {
      const cv::Rect r = clipped(s.rect(i * p, j * p, p, p), img);
      if (r.area() <= 0) continue;
      const bool light = (i % 3 == 1) && (j % 2 == 1);
      img(r).setTo(light ? grey(252) : shifted(panel, rng.uniform(-8, 8)));
      if (light) {  // louvres of a light fixture
        for (int x = r.x + 3; x < r.x + r.width - 3; x += 4) fillRect(img, cv::Rect(x, r.y + 2, 1, r.height - 4), grey(190));
      } else {
        for (int k = 0; k < 10; ++k)
          cv::circle(img, cv::Point(r.x + randomInt(rng, 1, r.width - 2), r.y + randomInt(rng, 1, r.height - 2)), 1,
                     shifted(panel, -60), cv::FILLED);
      }
      cv::rectangle(img, r, bar, 1);
    }
  }
  return toRgbImage(img);
}

RgbImage paintWood(Random& rng, int size, double texelsPerMetre) {
  static const Colour kWoods[] = {Colour(190, 142, 92), Colour(112, 72, 42), Colour(214, 184, 140),
                                  Colour(150, 100, 62)};
  const Colour base = kWoods[randomInt(rng, 0, 3)];
  cv::Mat img = newImage(size, size, base);
  // Grain along the rows: fine stripes, gently waving; integer frequencies keep it tileable.
  const int k1 = randomInt(rng, 30, 50), k2 = randomInt(rng, 1, 2);
  const double wave = rng.uniform(0.05, 0.15), phase = rng.uniform(0, 2 * kPi);
  std::vector<double> streak(static_cast<std::size_t>(size));  // per-row streaks of darker and lighter wood
  for (auto& v : streak) v = rng.uniform(-0.06, 0.06);
  for (int y = 0; y < size; ++y) {
    auto* px = img.ptr<cv::Vec3b>(y);
    for (int x = 0; x < size; ++x) {
      const double g = std::sin(2 * kPi * (k1 * double(y) / size + wave * std::sin(2 * kPi * k2 * double(x) / size + phase)));
      const double f = 1.0 + 0.08 * g + streak[std::size_t(y)] + rng.uniform(-0.03, 0.03);
      for (int ch = 0; ch < 3; ++ch) px[x][ch] = cv::saturate_cast<uchar>(base[ch] * f);
    }
  }
  const int knots = randomInt(rng, 2, 5);
  for (int i = 0; i < knots; ++i) {
    const cv::Point c(randomInt(rng, 0, size - 1), randomInt(rng, 0, size - 1));
    const int r = std::max(2, int(texelsPerMetre * rng.uniform(0.008, 0.02)));
    cv::ellipse(img, c, cv::Size(r * 2, r), 0, 0, 360, scaled(base, 0.55), cv::FILLED, cv::LINE_AA);
    cv::ellipse(img, c, cv::Size(r, r / 2 + 1), 0, 0, 360, scaled(base, 0.35), cv::FILLED, cv::LINE_AA);
  }
  // Plank joints every ~0.12-0.2 m across the grain.
  const int plank = std::max(4, int(texelsPerMetre * rng.uniform(0.12, 0.2)));
  for (int y = plank; y < size; y += plank) fillRect(img, cv::Rect(0, y, size, 1), scaled(base, 0.5));
  return toRgbImage(img);
}

RgbImage paintMetal(Random& rng, int size) {
  static const double kTones[] = {45, 150, 200};
  const double tone = kTones[randomInt(rng, 0, 2)];
  cv::Mat img = newImage(size, size, grey(tone));
  for (int x = 0; x < size; ++x) {  // brushed: streaks along the leg
    const double d = rng.uniform(-8, 8);
    for (int y = 0; y < size; ++y) {
      auto& p = img.at<cv::Vec3b>(y, x);
      for (int ch = 0; ch < 3; ++ch) p[ch] = cv::saturate_cast<uchar>(tone + d + rng.uniform(-3, 3));
    }
  }
  return toRgbImage(img);
}

RgbImage paintCardboard(Random& rng, int size, double texelsPerMetre) {
  const Colour brown = hsv(rng.uniform(25, 35), rng.uniform(0.4, 0.55), rng.uniform(0.6, 0.75));
  cv::Mat img = newImage(size, size, brown);
  addGrain(img, rng, 6);
  const int tape = std::max(4, int(texelsPerMetre * 0.05));
  fillRect(img, cv::Rect(0, size / 2 - tape / 2, size, tape), shifted(brown, 35));
  const int labels = randomInt(rng, 2, 3);
  for (int i = 0; i < labels; ++i) {
    const int w = randomInt(rng, size / 5, size / 3), h = randomInt(rng, size / 8, size / 5);
    const cv::Rect r = clipped(cv::Rect(randomInt(rng, 0, size - w), randomInt(rng, 0, size - h), w, h), img);
    cv::Mat roi = img(r);
    roi.setTo(grey(238));
    cv::Mat text = roi(cv::Rect(2, 0, roi.cols - 4, roi.rows * 2 / 3));
    textLines(text, rng, grey(20), 0.3);
    for (int x = 3; x < roi.cols - 3; x += randomInt(rng, 2, 4))  // barcode
      fillRect(roi, cv::Rect(x, roi.rows * 2 / 3, randomInt(rng, 1, 2), roi.rows / 3 - 2), grey(15));
  }
  cv::putText(img, randomWord(rng, 5, 8), cv::Point(size / 10, size / 4), cv::FONT_HERSHEY_DUPLEX,
              std::max(0.3, size / 400.0), Colour(170, 30, 30), 1, cv::LINE_AA);
  return toRgbImage(img);
}

RgbImage paintDrum(Random& rng, int width, int height) {
  cv::Mat img = newImage(width, height, vivid(rng));
  for (int y = 0; y < height;) {  // horizontal bands
    const int h = randomInt(rng, height / 12, height / 5);
    fillRect(img, cv::Rect(0, y, width, h), vivid(rng));
    y += h + randomInt(rng, 2, height / 10);
  }
  for (int i = 0; i < 4; ++i) {  // labels with text around the drum
    const int w = width / 6, h = height / 5;
    cv::Mat roi = img(clipped(cv::Rect(i * width / 4 + randomInt(rng, 0, width / 16), randomInt(rng, 0, height - h), w, h), img));
    roi.setTo(grey(240));
    textLines(roi, rng, grey(20), 0.35);
  }
  return toRgbImage(img);
}

}  // namespace lightnav::render::detail
