// Internal to the sphere meshes (sphereMesh.cpp, sphereTriangulation.cpp),
// not part of dpdCore's interface: the edge flips that both the assembly and
// the triangulation need.
#ifndef DPDCORE_SPHEREMESHDETAIL_H
#define DPDCORE_SPHEREMESHDETAIL_H

#include "triMesh.h"

namespace dpd {
namespace detail {

// Delaunay edge flips of m on its vertex positions m.x (sphereTriangulation.cpp).
void flipToDelaunay(TriMesh& m);

}  // namespace detail
}  // namespace dpd

#endif
