#include "shellContainment.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace dpd {

void vertexNormals(const std::vector<Triangle>& tri, const Points& triNormal, Points& n) {
  n.setZero();
  const int nt = static_cast<int>(tri.size());
  for (int k = 0; k < nt; ++k) {
    const Vec3 nk = triNormal.col(k);
    n.col(tri[k][0]) += nk;
    n.col(tri[k][1]) += nk;
    n.col(tri[k][2]) += nk;
  }
  for (int i = 0; i < n.cols(); ++i) {
    const double len = n.col(i).norm();
    if (len > 0.0) n.col(i) /= len;
  }
}

double windingNumber(const Points& x, const std::vector<Triangle>& tri, const Vec3& p) {
  // Solid angle of each triangle seen from p (Van Oosterom & Strackee 1983).
  double omega = 0.0;
  for (const Triangle& t : tri) {
    const Vec3 a = x.col(t[0]) - p, b = x.col(t[1]) - p, c = x.col(t[2]) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4.0 * M_PI);
}

namespace {

// The triangles of the closed surface binned on a grid over its (x, y)
// bounding box, each in every cell its (x, y) box touches (CSR lists)
struct TriangleColumns {
  double x0, y0, hx, hy;
  int nx, ny;
  std::vector<int> start, ids;

  TriangleColumns(const Points& x, const std::vector<Triangle>& tri, const Vec3& lo,
                  const Vec3& hi) {
    const int n = std::max(1, static_cast<int>(std::sqrt(tri.size() / 4.0)));
    nx = ny = n;
    x0 = lo.x();
    y0 = lo.y();
    hx = std::max(hi.x() - lo.x(), 1e-300) / n;
    hy = std::max(hi.y() - lo.y(), 1e-300) / n;
    start.assign(nx * ny + 1, 0);
    const auto range = [&](const Triangle& t, int& i0, int& i1, int& j0, int& j1) {
      const Vec3 a = x.col(t[0]), b = x.col(t[1]), c = x.col(t[2]);
      i0 = cellX(std::min({a.x(), b.x(), c.x()}));
      i1 = cellX(std::max({a.x(), b.x(), c.x()}));
      j0 = cellY(std::min({a.y(), b.y(), c.y()}));
      j1 = cellY(std::max({a.y(), b.y(), c.y()}));
    };
    int i0, i1, j0, j1;
    for (const Triangle& t : tri) {
      range(t, i0, i1, j0, j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) ++start[j * nx + i + 1];
    }
    for (int k = 0; k < nx * ny; ++k) start[k + 1] += start[k];
    ids.resize(start.back());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int k = 0; k < static_cast<int>(tri.size()); ++k) {
      range(tri[k], i0, i1, j0, j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) ids[fill[j * nx + i]++] = k;
    }
  }
  int cellX(double v) const { return std::clamp(static_cast<int>((v - x0) / hx), 0, nx - 1); }
  int cellY(double v) const { return std::clamp(static_cast<int>((v - y0) / hy), 0, ny - 1); }
};

}  // namespace

int countOutside(const Points& x, const std::vector<Triangle>& tri, const Points& q) {
  // The winding number as the signed count of the surface's crossings by the
  // ray p + s e_z, s > 0: +1 where the outward normal has n_z > 0 (leaving),
  // -1 where n_z < 0. Exact for a closed surface wherever the ray is
  // generic; a ray through (or within round-off of) an edge, a vertex or a
  // triangle seen edge-on, or a point on the surface, takes the solid-angle
  // sum of windingNumber instead. Points outside the bounding box are
  // outside.
  if (q.cols() == 0 || tri.empty()) return static_cast<int>(q.cols());
  const Vec3 lo = x.rowwise().minCoeff(), hi = x.rowwise().maxCoeff();
  const TriangleColumns cols(x, tri, lo, hi);
  const double tolZ = 1e-12 * (hi - lo).norm();
  constexpr double tolB = 1e-12;
  int outside = 0;
  for (int i = 0; i < q.cols(); ++i) {
    const Vec3 p = q.col(i);
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) {
      ++outside;
      continue;
    }
    const int c = cols.cellY(p.y()) * cols.nx + cols.cellX(p.x());
    int winding = 0;
    bool generic = true;
    for (int k = cols.start[c]; k < cols.start[c + 1] && generic; ++k) {
      const Triangle& t = tri[cols.ids[k]];
      const Vec3 a = x.col(t[0]), b = x.col(t[1]), d = x.col(t[2]);
      // Twice the signed areas in (x, y) of the sub-triangles opposite each
      // vertex: barycentric weights times det = n_z of (b - a) x (d - a)
      const double wa = (b.x() - p.x()) * (d.y() - p.y()) - (d.x() - p.x()) * (b.y() - p.y());
      const double wb = (d.x() - p.x()) * (a.y() - p.y()) - (a.x() - p.x()) * (d.y() - p.y());
      const double wd = (a.x() - p.x()) * (b.y() - p.y()) - (b.x() - p.x()) * (a.y() - p.y());
      const double det = wa + wb + wd;
      const double scale = std::abs(wa) + std::abs(wb) + std::abs(wd);
      if (scale == 0.0) {  // an edge-on triangle whose line p's ray meets
        generic = false;
        break;
      }
      const double ba = wa / scale, bb = wb / scale, bd = wd / scale;
      const bool allPos = ba > tolB && bb > tolB && bd > tolB;
      const bool allNeg = ba < -tolB && bb < -tolB && bd < -tolB;
      if (!allPos && !allNeg) {
        // outside the projection, unless on an edge or the triangle is edge-on
        const bool clearlyOut = (ba < -tolB || bb < -tolB || bd < -tolB) &&
                                (ba > tolB || bb > tolB || bd > tolB) &&
                                std::abs(det) > tolB * scale;
        if (!clearlyOut) generic = false;
        continue;
      }
      const double z = (wa * a.z() + wb * b.z() + wd * d.z()) / det;
      if (std::abs(z - p.z()) <= tolZ) {
        generic = false;
      } else if (z > p.z()) {
        winding += det > 0 ? 1 : -1;
      }
    }
    if (generic ? winding < 1 : windingNumber(x, tri, p) < 0.5) ++outside;
  }
  return outside;
}

}  // namespace dpd
