// SPDX-License-Identifier: GPL-3.0-or-later
// The search for the triangles of other bodies near a point, between the
// closed triangulated shells of different bodies: the cell list under
// ShellPairList (shellPairList.h), which gives the forces across the gap
// between two shells (ShellContact: repulsion; ShellAdhesion: adhesion)
// their pairs.
//
// Description
//     within(a, q) lists every triangle T of a body other than a whose
//     closest point p to q (Ericson 2005, Real-Time Collision Detection,
//     sec. 5.1.5; shellClosestPoint.h) is nearer than the search range.
//     Triangles are numbered over all bodies in order (body 0's first);
//     vertices never see their own body; a body without triangles is seen
//     by no one. ShellPair is one (point, other body) pair: the nearest
//     point p of that body, its signed distance s = +-|x - p| (+ outside,
//     by the face normal n_T of T) and g = ds/dx. A force F = -U'(s) g on
//     x with the reaction -w_k F on T's corners y_k is minus the gradient
//     of U(s): its sum and its torque are zero (F is parallel to x - p).
//     The sign is exact on a smooth shell; where p lies on an edge or a
//     corner whose faces turn by more than 90 degrees it can misjudge the
//     side.
//
//     Cost O(N): the triangles are binned by centroid (counting sort into
//     flat arrays, as cellList.cpp) on a grid over their bounding box with
//     cell size h >= searchRange + the largest centroid-to-vertex distance,
//     grown until there are at most max(8 triangles, 64) cells; a point
//     visits its 27 neighbouring cells. The corners are copied at bin():
//     within() sees the shells as they were then. Buffers are members,
//     resized and never shrunk: no allocation once the sizes are stable.
//     Not for use by two threads at once.
//
// Usage
//     ShellProximity::checkInputs(surfaces, F, "MyForce");
//     prox.bin(surfaces, range, "MyForce");
//     prox.within(a, q, found);     // found += triangles near q
//
// SourceFiles
//     shellProximity.cpp
#ifndef DPDCORE_SHELLPROXIMITY_H
#define DPDCORE_SHELLPROXIMITY_H

#include <array>
#include <limits>
#include <vector>

#include "types.h"

namespace dpd {

// One body's shell as the shell forces see it (not owned).
struct ContactSurface {
  const Points* x = nullptr;                   // 3 x n vertex positions
  const std::vector<Triangle>* tri = nullptr;  // its triangles (may be empty or null)
};

// What a shell force reports.
struct ContactResult {
  double energy = 0;  // sum of U
  int pairs = 0;      // (vertex, other body) pairs within range
  // smallest signed distance s over all (vertex, other body) pairs found
  // within the search range, +infinity if none
  double minDistance = std::numeric_limits<double>::infinity();
};

// The nearest point of one other body to one vertex.
struct ShellPair {
  int body;      // the other body b
  int v[3];      // the vertices of b's triangle T that holds p
  double w[3];   // barycentric weights of p on T
  double d, s;   // |x - p| and the signed distance
  Vec3 p;        // the nearest point
  Vec3 xp;       // x - p (formed from x - corner, for round-off)
  Vec3 normal;   // unit outward normal of T (zero if T is degenerate)
  Vec3 g;        // unit ds/dx (zero if !hasDirection)
  bool hasDirection;  // false only for p inside a degenerate T or d = 0 on it
};

class ShellProximity {
 public:
  // Throws InputError unless each surface has positions and F one array of
  // the same size per surface (finite positions: ShellPairList::update
  // checks them). who names the caller in the messages.
  static void checkInputs(const std::vector<ContactSurface>& surfaces,
                          const std::vector<Points*>& F, const char* who);

  // Bins the triangles of all surfaces for pairs closer than searchRange.
  // Throws InputError if a triangle index is out of range, InstabilityError
  // if the shells span more than a double can hold.
  void bin(const std::vector<ContactSurface>& surfaces, double searchRange, const char* who);

  int numTriangles() const { return numTriangles_; }

  // Appends to found the index (over all bodies) of every triangle of a
  // body other than a whose closest point to q is nearer than the search
  // range, in cell order, as the shells were at bin().
  void within(int a, const double* q, std::vector<int>& found) const;

 private:
  // One triangle in cell order: its corners, centroid, reach and owner.
  struct BinnedTriangle {
    double a[3], b[3], c[3];
    double centre[3];
    double reach2;    // (searchRange + centroid-to-vertex distance)^2
    int body, index;  // index: over all bodies, body 0's first
  };

  double range2_ = 0.0;
  int numTriangles_ = 0;
  std::array<int, 3> n_{{1, 1, 1}};
  Vec3 lo_ = Vec3::Zero(), invH_ = Vec3::Zero();
  std::vector<int> cellOf_, cellStart_;
  std::vector<BinnedTriangle> unsorted_, sorted_;
};

}  // namespace dpd

#endif  // DPDCORE_SHELLPROXIMITY_H
