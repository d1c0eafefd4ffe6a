#include "lightnav/planning/voronoi/voronoi_diagram.h"

#include <cmath>
#include <limits>

namespace lightnav::planning {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

VoronoiDiagram::VoronoiDiagram(const ObstacleGrid& grid) : grid_(grid) {
  computeDistanceTransform();
  extractSkeleton();
}

std::size_t VoronoiDiagram::skeletonCellCount() const {
  std::size_t n = 0;
  for (char s : skeleton_) n += s ? 1 : 0;
  return n;
}

// Exact squared Euclidean distance transform with the nearest occupied cell (Felzenszwalb &
// Huttenlocher 2012): a 1D pass down each column, then the lower envelope of parabolas along each
// row, keeping the arg-min so every cell knows which object is nearest.
void VoronoiDiagram::computeDistanceTransform() {
  const int nx = grid_.width(), ny = grid_.height();
  const std::size_t n = std::size_t(nx) * std::size_t(ny);
  std::vector<double> column_sq(n, kInf);  // squared distance to the nearest occupied cell in the column
  std::vector<int> column_site(n, -1);     // that cell's row
  for (int ix = 0; ix < nx; ++ix) {
    int last = -1;
    for (int iy = 0; iy < ny; ++iy) {
      if (grid_.occupied(grid_.index(ix, iy))) last = iy;
      if (last >= 0) column_site[grid_.index(ix, iy)] = last;
    }
    last = -1;
    for (int iy = ny - 1; iy >= 0; --iy) {
      const std::size_t i = grid_.index(ix, iy);
      if (grid_.occupied(i)) last = iy;
      if (last >= 0 && (column_site[i] < 0 || last - iy < iy - column_site[i])) column_site[i] = last;
      if (column_site[i] >= 0) column_sq[i] = double(column_site[i] - iy) * double(column_site[i] - iy);
    }
  }

  distance_.assign(n, 0.0);
  site_.assign(n, 0);
  std::vector<int> v(static_cast<std::size_t>(nx), 0);  // columns whose parabolas form the lower envelope
  std::vector<double> z(static_cast<std::size_t>(nx) + 1, 0.0);  // where each envelope parabola starts
  for (int iy = 0; iy < ny; ++iy) {
    auto f = [&](int q) { return column_sq[grid_.index(q, iy)]; };
    int k = -1;
    for (int q = 0; q < nx; ++q) {
      if (f(q) == kInf) continue;
      double s = -kInf;
      while (k >= 0) {
        const int p = v[std::size_t(k)];
        s = ((f(q) + double(q) * q) - (f(p) + double(p) * p)) / (2.0 * (q - p));
        if (s > z[std::size_t(k)]) break;
        --k;
      }
      ++k;
      v[std::size_t(k)] = q;
      z[std::size_t(k)] = k == 0 ? -kInf : s;
      z[std::size_t(k) + 1] = kInf;
    }
    if (k < 0) {  // no occupied cell at all in the grid (cannot happen with the wall ring)
      for (int ix = 0; ix < nx; ++ix) distance_[grid_.index(ix, iy)] = kInf;
      continue;
    }
    int e = 0;
    for (int ix = 0; ix < nx; ++ix) {
      while (z[std::size_t(e) + 1] < ix) ++e;
      const int q = v[std::size_t(e)];
      const std::size_t i = grid_.index(ix, iy);
      distance_[i] = std::sqrt(double(ix - q) * (ix - q) + f(q)) * grid_.resolution();
      site_[i] = grid_.index(q, column_site[grid_.index(q, iy)]);
    }
  }
}

// A skeleton cell is one of a pair of 4-neighbouring free cells whose nearest objects A and B differ:
// the one nearer the exact bisector of A and B, judged by f = dist(B) - dist(A) on the true geometry
// (both cells on a tie). f changes by at most 2 res between neighbours, so wherever the bisector
// passes between them the marked cell is within one cell of equidistance; lines are about one cell
// wide.
void VoronoiDiagram::extractSkeleton() {
  const int nx = grid_.width(), ny = grid_.height();
  skeleton_.assign(std::size_t(nx) * std::size_t(ny), 0);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const std::size_t a = grid_.index(ix, iy);
      if (grid_.occupied(a)) continue;
      const int neighbours[2][2] = {{ix + 1, iy}, {ix, iy + 1}};
      for (const auto& nb : neighbours) {
        if (!grid_.inside(nb[0], nb[1])) continue;
        const std::size_t b = grid_.index(nb[0], nb[1]);
        const int la = nearestLabel(a), lb = nearestLabel(b);
        if (grid_.occupied(b) || la == lb) continue;
        const Vec2 ca = grid_.cellCenter(ix, iy), cb = grid_.cellCenter(nb[0], nb[1]);
        const double fa = std::abs(grid_.objectDistance(lb, ca) - grid_.objectDistance(la, ca));
        const double fb = std::abs(grid_.objectDistance(la, cb) - grid_.objectDistance(lb, cb));
        if (fa <= fb + 1e-12) skeleton_[a] = 1;
        if (fb <= fa + 1e-12) skeleton_[b] = 1;
      }
    }
}

}  // namespace lightnav::planning
