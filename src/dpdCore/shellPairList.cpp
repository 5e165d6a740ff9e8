// SPDX-License-Identifier: GPL-3.0-or-later
// Shell pair list: the Verlet list of triangles near each vertex and the
// nearest point of each other body (see shellPairList.h).
#include "shellPairList.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "shellClosestPoint.h"

namespace dpd {

ShellPairList::ShellPairList(double skin) : skin_(skin) {
  if (!(skin >= 0.0) || !std::isfinite(skin)) {
    std::ostringstream msg;
    msg << "ShellPairList: skin = " << skin << ", expected finite and >= 0";
    throw InputError(msg.str());
  }
}

bool ShellPairList::needsBuild(const std::vector<ContactSurface>& surfaces,
                               double range) const {
  const int numBodies = static_cast<int>(surfaces.size());
  if (!built_ || skin_ == 0.0 || range != range_ ||
      numBodies != static_cast<int>(numVertices_.size()))
    return true;
  // Half the skin, less a margin far above the round-off of the distances
  const double limit = 0.5 * skin_ * (1.0 - 1e-9), limit2 = limit * limit;
  for (int b = 0; b < numBodies; ++b) {
    const ContactSurface& s = surfaces[b];
    const int nt = s.tri ? static_cast<int>(s.tri->size()) : 0;
    if (s.x->cols() != numVertices_[b] || nt != numTriangles_[b]) return true;
    if (((*s.x - xBuild_[b]).colwise().squaredNorm().array() > limit2).any()) return true;
  }
  return false;
}

void ShellPairList::build(const std::vector<ContactSurface>& surfaces, double range,
                          const char* who) {
  const int numBodies = static_cast<int>(surfaces.size());
  proximity_.bin(surfaces, range + skin_, who);
  numVertices_.resize(numBodies);
  numTriangles_.resize(numBodies);
  offset_.resize(numBodies);
  xBuild_.resize(numBodies);
  triBody_.resize(proximity_.numTriangles());
  for (int b = 0, k = 0; b < numBodies; ++b) {
    const ContactSurface& s = surfaces[b];
    numVertices_[b] = static_cast<int>(s.x->cols());
    numTriangles_[b] = s.tri ? static_cast<int>(s.tri->size()) : 0;
    offset_[b] = k;
    std::fill(triBody_.begin() + k, triBody_.begin() + k + numTriangles_[b], b);
    k += numTriangles_[b];
    xBuild_[b] = *s.x;
  }
  rows_.clear();
  candidates_.clear();
  for (int a = 0; a < numBodies; ++a) {
    const Points& x = *surfaces[a].x;
    for (int i = 0; i < x.cols(); ++i) {
      const int begin = static_cast<int>(candidates_.size());
      proximity_.within(a, &x(0, i), candidates_);
      const int end = static_cast<int>(candidates_.size());
      if (end == begin) continue;
      std::sort(candidates_.begin() + begin, candidates_.end());
      rows_.push_back(Row{a, i, begin, end});
    }
  }
  range_ = range;
  built_ = true;
  ++builds_;
}

const std::vector<VertexPair>& ShellPairList::update(const std::vector<ContactSurface>& surfaces,
                                                     double range, const char* who) {
  if (!(range > 0.0) || !std::isfinite(range)) {
    std::ostringstream msg;
    msg << who << ": the search range " << range << " must be finite and > 0";
    throw InputError(msg.str());
  }
  for (std::size_t b = 0; b < surfaces.size(); ++b)
    if (!surfaces[b].x || !surfaces[b].x->allFinite()) {
      std::ostringstream msg;
      msg << who << ": a vertex position of body " << b << " is missing or not finite";
      throw InstabilityError(msg.str());
    }
  if (needsBuild(surfaces, range)) build(surfaces, range, who);

  // The nearest listed triangle of each other body, for each listed vertex
  pairs_.clear();
  const double range2 = range * range;
  for (const Row& row : rows_) {
    const Points& x = *surfaces[row.a].x;
    const double* q = &x(0, row.i);
    int body = -1, best = -1;
    bool bestFace = false;
    double bestD2 = 0.0, bestQp[3], bestW[3];
    auto flush = [&]() {
      if (best < 0) return;
      const Points& y = *surfaces[body].x;
      const Triangle& t = (*surfaces[body].tri)[best - offset_[body]];
      pairs_.push_back(VertexPair{
          row.a, row.i,
          shellGeometry::makeShellPair(body, t.data(), q, &y(0, t[0]), &y(0, t[1]),
                                       &y(0, t[2]), bestFace, bestD2, bestQp, bestW)});
      best = -1;
    };
    for (int c = row.begin; c < row.end; ++c) {
      const int k = candidates_[c], b = triBody_[k];
      if (b != body) {
        flush();
        body = b;
      }
      const Points& y = *surfaces[b].x;
      const Triangle& t = (*surfaces[b].tri)[k - offset_[b]];
      double qp[3], w[3];
      const bool face =
          shellGeometry::closestOnTriangle(q, &y(0, t[0]), &y(0, t[1]), &y(0, t[2]), qp, w);
      const double d2 = shellGeometry::dot3(qp, qp);
      // ascending k: a tie keeps the lower index
      if (d2 >= range2 || (best >= 0 && !(d2 < bestD2))) continue;
      best = k, bestFace = face, bestD2 = d2;
      std::copy(qp, qp + 3, bestQp);
      std::copy(w, w + 3, bestW);
    }
    flush();
  }
  return pairs_;
}

}  // namespace dpd
