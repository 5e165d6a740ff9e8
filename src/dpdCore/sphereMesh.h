// Triangulated sphere with any number of vertices (>= 12), for the spheroid
// shell (paper sec. 2.3: 1940 vertices, 3876 triangles, diameter 286 um), and
// the same construction on any surface given as a smooth map of the sphere
// (evansFung.h uses it for the red-blood-cell shape).
//
// Method, for N vertices on the surface X(u), u on the unit sphere:
//  1. spherical Fibonacci points u_i (Gonzalez 2010, Math. Geosci. 42:49);
//  2. repulsionSteps steps of FIRE minimisation (Bitzek et al. 2006, PRL
//     97:170201) of a short-range repulsion between the X_i, moving on the
//     surface; this undoes the Fibonacci lattice's shear (its triangles have
//     equal areas but unequal edge lengths) and the map's stretching;
//  3. connectivity: convex hull of the u_i (the spherical Delaunay
//     triangulation), then Delaunay edge flips measured on the X_i;
//  4. relaxSweeps spring sweeps (each vertex moves by the mean over its edges
//     of (l - l0) e, l0 = ideal edge length) each followed by edge flips.
// Nt = 2 Nv - 4 (Euler), triangles oriented outward. Deterministic: no random
// numbers, the same mesh for the same arguments on every platform.
// Element quality (edge-length spread, angles, aspect ratio, valences 5-7)
// is printed and checked by geometryTest.cpp, the cost by bench/setUpBench.
#ifndef DPDCORE_SPHEREMESH_H
#define DPDCORE_SPHEREMESH_H

#include <Eigen/Core>

#include "triMesh.h"

namespace dpd {

constexpr int kDefaultRelaxSweeps = 5;
constexpr int kDefaultRepulsionSteps = 200;

// Smooth, orientation-preserving map X(u) from the unit sphere onto a closed
// surface, and its 3 x 3 derivative dX/du (only its action on vectors tangent
// to the sphere is used). Mesh generation only: not called in hot loops.
class SphereMap {
 public:
  virtual ~SphereMap() = default;
  virtual Vec3 map(const Vec3& u) const = 0;
  virtual Eigen::Matrix3d jacobian(const Vec3& u) const = 0;
};

// numVertices points on the unit sphere: z_i = 1 - (2i + 1)/N, azimuth
// i * pi (3 - sqrt 5) (golden angle). Throws InputError if numVertices < 4.
Points fibonacciSphere(int numVertices);

// Outward-oriented triangles of the convex hull of the points (incremental,
// Clarkson-Shor conflict lists with one outside face per point as in
// Quickhull; expected O(N log N)). Points strictly inside the hull, or
// within round-off of it, are left unused. Throws InputError if fewer than 4
// points or all coplanar.
std::vector<Triangle> convexHull(const Points& x);

// Closed sphere mesh of the given radius centred at the origin.
// numVertices >= 12, radius > 0, relaxSweeps >= 0, repulsionSteps >= 0
// (both 0: the raw Fibonacci hull); InputError otherwise.
TriMesh makeSphere(int numVertices, double radius, int relaxSweeps = kDefaultRelaxSweeps,
                   int repulsionSteps = kDefaultRepulsionSteps);

// Steps 1-4 above on the surface X(u). InputError for numVertices < 12 or
// negative counts.
TriMesh makeMappedSphere(int numVertices, const SphereMap& surface,
                         int relaxSweeps = kDefaultRelaxSweeps,
                         int repulsionSteps = kDefaultRepulsionSteps);

// The vertices joined to each vertex by an edge, in ascending order.
std::vector<std::vector<int>> vertexNeighbours(const TriMesh& mesh);

}  // namespace dpd

#endif
