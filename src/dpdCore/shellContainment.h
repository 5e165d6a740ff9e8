// Keeping the core particles inside the shell (paper sec. 2.3.4, eq. 6).
//
// Description
//     Eq. 6 tells inside from outside by the sign of s = n_j . (x_i - x_j),
//     n_j the outward normal at membrane vertex j and x_i a core particle
//     (s < 0 inside). Two mechanisms use it:
//
//     1. The penalty force (paper's F^P of eq. 1), for every core-vertex
//        pair closer than the core cut-off and with s > -delta:
//
//            F_i = -k_pen (s + delta) n_j,     F_j = -F_i,
//
//        a one-sided spring that pushes core particles back before they
//        reach the membrane (delta = penalty range). The paper gives no
//        form; this is the simplest one that vanishes continuously at
//        s = -delta and acts along the membrane normal. It is not derived
//        from an energy (n_j depends on the neighbours of j, whose reaction
//        is not applied), so it is left out of the energy checks; the pair
//        reaction keeps momentum exact.
//
//     2. Bounce-back (the safeguard of Fedosov 2010, sec. "boundary
//        conditions"): after each drift, a core particle with s > 0 with
//        respect to its nearest vertex is mirrored back through the local
//        tangent plane and its normal velocity relative to the vertex is
//        reversed; the vertex takes the opposite momentum change.
//
//     A third, exact test (the generalised winding number, Jacobson et al.
//     2013: sum of signed solid angles / 4 pi, 1 inside and 0 outside a
//     closed surface) checks at write times that no particle has leaked.
//
// SourceFiles
//     shellContainment.cpp
#ifndef DPDCORE_SHELLCONTAINMENT_H
#define DPDCORE_SHELLCONTAINMENT_H

#include "types.h"

namespace dpd {

// Outward unit normals at the vertices: the sum of the (area-weighted)
// normals of the triangles around each vertex, normalised. triNormal holds
// the cross products (x1 - x0) x (x2 - x0) of each triangle.
void vertexNormals(const std::vector<Triangle>& tri, const Points& triNormal, Points& n);

// Generalised winding number of point p with respect to the closed surface
// (x, tri): ~1 inside, ~0 outside.
double windingNumber(const Points& x, const std::vector<Triangle>& tri, const Vec3& p);

// Number of the points q (3 x N) that lie outside the closed surface
// (winding number < 1/2): the signed count of the surface's crossings by a
// ray along +z, the triangles binned on an (x, y) grid; the rare ray that
// grazes an edge or a vertex, and a point on the surface, take
// windingNumber. O(N sqrt(triangles)) against windingNumber's
// O(N triangles).
int countOutside(const Points& x, const std::vector<Triangle>& tri, const Points& q);

}  // namespace dpd

#endif
