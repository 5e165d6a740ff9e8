// SPDX-License-Identifier: GPL-3.0-or-later
// The nearest-point search between the closed triangulated shells of
// different bodies, shared by the forces that act across the gap between
// two shells (ShellContact: repulsion; ShellAdhesion: adhesion).
//
// Description
//     For a vertex x of body a and each other body b, p is the nearest
//     point to x on b's surface: the minimum over b's triangles of the
//     point-triangle closest point (Ericson 2005, Real-Time Collision
//     Detection, sec. 5.1.5), p = sum_k w_k y_k on the triangle T with
//     corners y_k. d = |x - p|, and the signed distance s = +d if
//     (x - p) . n_T >= 0, else -d (n_T the outward face normal of T; s < 0:
//     x inside b). g = ds/dx is the unit vector +-(x - p)/d, or n_T where p
//     lies inside the face or d = 0. A force F = -U'(s) g on x with the
//     reaction -w_k F on the y_k is then minus the gradient of U(s): its
//     sum and its torque are zero (F is parallel to x - p).
//
//     Only pairs with d < searchRange are reported: a vertex inside b is
//     seen as long as it is within that range of b's surface. The sign uses
//     the face normal of T, exact on a smooth shell; where p lies on an
//     edge or a corner whose faces turn by more than 90 degrees it can
//     misjudge the side. Ties between triangles go to the lower triangle
//     index (over all bodies), whatever the cell order. Vertices never see
//     their own body; a body without triangles is seen by no one.
//
//     Cost O(N): the triangles are binned by centroid (counting sort into
//     flat arrays, as cellList.cpp) on a grid over their bounding box with
//     cell size h >= searchRange + the largest centroid-to-vertex distance,
//     grown until there are at most max(8 triangles, 64) cells; a vertex
//     visits its 27 neighbouring cells. Buffers are members, resized and
//     never shrunk: no allocation once the sizes are stable. Not for use by
//     two threads at once.
//
// Usage
//     ShellProximity::checkInputs(surfaces, F, "MyForce");
//     prox.bin(surfaces, range, "MyForce");
//     for each body a, vertex i:  for (const ShellPair& e : prox.nearest(a, q)) ...
//
// SourceFiles
//     shellProximity.cpp
#ifndef DPDCORE_SHELLPROXIMITY_H
#define DPDCORE_SHELLPROXIMITY_H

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
  // the same size per surface, InstabilityError if a position is not
  // finite. who names the caller in the messages.
  static void checkInputs(const std::vector<ContactSurface>& surfaces,
                          const std::vector<Points*>& F, const char* who);

  // Bins the triangles of all surfaces for pairs closer than searchRange.
  // Throws InputError if a triangle index is out of range, InstabilityError
  // if the shells span more than a double can hold.
  void bin(const std::vector<ContactSurface>& surfaces, double searchRange, const char* who);

  int numTriangles() const { return numTriangles_; }

  // The nearest triangle of each body other than a with d < searchRange,
  // for the point q (a vertex of body a), in the order in which the
  // bodies were first met. Valid until the next call.
  const std::vector<ShellPair>& nearest(int a, const double* q);

 private:
  // One triangle in cell order: its corners, centroid, reach and owner.
  struct BinnedTriangle {
    double a[3], b[3], c[3];
    double centre[3];
    double reach2;    // (searchRange + centroid-to-vertex distance)^2
    int body, index;  // index: over all bodies, for a deterministic tie-break
    int v[3];         // vertex indices in the body
  };
  // The nearest triangle of one other body found so far.
  struct Candidate {
    int body, index, slot;  // slot: position in sorted_
    bool face;              // p inside T (not on an edge or a corner)
    double d2;
    double qp[3], w[3];     // q - p, the weights of p on T
  };

  double range2_ = 0.0;
  int numTriangles_ = 0;
  std::array<int, 3> n_{{1, 1, 1}};
  Vec3 lo_ = Vec3::Zero(), invH_ = Vec3::Zero();
  std::vector<int> cellOf_, cellStart_;
  std::vector<BinnedTriangle> unsorted_, sorted_;
  std::vector<Candidate> candidates_;
  std::vector<ShellPair> pairs_;
};

}  // namespace dpd

#endif  // DPDCORE_SHELLPROXIMITY_H
