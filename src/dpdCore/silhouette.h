// Silhouette of a closed triangulated surface seen by an orthographic camera:
// the outer boundary of the union of the projected triangles, as a closed
// counter-clockwise 2-D polygon - what the paper's high-speed camera sees
// (sec. 2.2, 3) and what outlineStrain.h measures.
//
// Camera: in-plane unit axes u and v (orthogonal); the viewing direction is
// d = u x v, and a point x maps to (x . u, x . v). Default, and the channel
// convention of this project: looking along +Y with u = Z (channel axis,
// image horizontal) and v = X (image vertical); then u x v = Z x X = Y.
// Counter-clockwise means with respect to (u, v).
//
// Method (exact, not a raster). Why: marching squares on a binary mask puts
// the outline at 0/45/90 degrees, and its perimeter error does not shrink
// with the pixel size (doc/notes.md); a sub-pixel version needs the exact
// coverage of each pixel by overlapping triangles, itself a polygon-union
// problem. The exact union is error-free and faster:
//  1. Project the vertices. A triangle is front- or back-facing by the sign
//     of its projected area (0 = edge-on).
//  2. Contour edges: mesh edges whose two triangles do not both face the same
//     way (+/+ or -/-). Elsewhere the two projected triangles lie on both
//     sides of the projected edge, so it is interior; hence the boundary of
//     the union U lies on the contour edges, and they lie in U.
//  3. Planar arrangement of the projected contour edges: split at crossings,
//     at T-junctions and collinear overlaps (tolerance eps = mergeTolerance x
//     bounding-box diagonal), merge nodes closer than eps (union-find).
//     Because the edges lie in U and contain its boundary, the unbounded
//     face of this arrangement is exactly the outside of U.
//  4. Walk that face from the leftmost node, always taking the sharpest
//     right turn, which traces the outer boundary counter-clockwise; spikes
//     (out-and-back along a dangling edge) are removed.
// The result is the polyhedron's silhouette to round-off (a convex mesh gives
// the convex hull of its projected vertices); its difference from the smooth
// shape is the mesh's own discretisation error. Non-convex outlines (a
// peanut; contour loops hidden inside the outline, like the dimple of a
// biconcave disc seen edge-on) are exact; holes (a torus face-on) are
// ignored - only the outer boundary is returned. Where the outline pinches
// to a point the polygon visits that node twice. Cost O(Ne + m log m + k)
// for Ne mesh edges, m contour edges (~sqrt of Nv) and k candidate pairs
// of a sweep along u (O(m^2) at worst); rebuilding the topology costs more
// than the silhouette - pass it in. Timing: bench/setUpBench.
#ifndef DPDCORE_SILHOUETTE_H
#define DPDCORE_SILHOUETTE_H

#include <Eigen/Geometry>

#include "outlineStrain.h"
#include "triMesh.h"

namespace dpd {

struct Camera {
  Vec3 u = Vec3::UnitZ();  // image horizontal
  Vec3 v = Vec3::UnitX();  // image vertical

  Vec3 direction() const { return u.cross(v); }
  // u = Z, v = X: looking along +Y (the default).
  static Camera alongY() { return Camera{}; }
  // Looking along `direction`, with u the part of uHint normal to it and
  // v = direction x u (so u x v = direction). InputError if either is zero
  // or they are parallel.
  static Camera fromDirection(const Vec3& direction, const Vec3& uHint);
};

struct SilhouetteOptions {
  // Nodes closer than this fraction of the projected bounding-box diagonal
  // are one node; points this close to an edge split it.
  double mergeTolerance = 1e-10;
};

// (x . u, x . v) of every vertex. InputError if the camera axes are not
// orthonormal (to 1e-9).
std::vector<Eigen::Vector2d> projectPoints(const Points& x, const Camera& camera);

// The silhouette polygon (counter-clockwise, no repeated closing vertex).
// topology must be buildTopology(mesh) (only its dihedrals are read; pass it
// to avoid rebuilding it at every call). InputError for an empty or
// degenerate mesh, NaN coordinates, or a bad camera.
Polygon2 silhouette(const TriMesh& mesh, const MeshTopology& topology, const Camera& camera,
                    const SilhouetteOptions& opt = {});
// Builds the topology (the costly part: see above), then as above.
Polygon2 silhouette(const TriMesh& mesh, const Camera& camera, const SilhouetteOptions& opt = {});

}  // namespace dpd

#endif
