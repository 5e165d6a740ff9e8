// Bending energy of the shell over edge-sharing triangle pairs (paper eq. 12;
// Fedosov, Caswell & Karniadakis 2010, Biophys. J. 98:2215):
//     V_bending = sum_edges kb [1 - cos(theta - theta0)]      (no factor 1/2)
// theta = signed angle between the outward normals of the two triangles
// sharing the edge: theta > 0 where the surface bulges outward (convex edge),
// so a sphere has theta > 0 on every edge and theta0 > 0 is its spontaneous
// angle; theta < 0 on a concave (inward-folded) edge, e.g. the dimple of a
// biconcave red cell. theta = atan2(sin, cos) in (-pi, pi] with
//     cos theta = n1 . n2,  sin theta = (n1 x n2) . e/|e|,
// N1 = (x1 - x0) x (x2 - x0), N2 = (x2 - x3) x (x1 - x3), e = x2 - x1 for the
// dihedral (v0, v1, v2, v3) of triMesh.h (Fedosov's fig. 4 numbering).
//
// Gradient (no 1/sin theta, so nothing diverges on flat edges):
//     dtheta/dx0 = -|e| N1/|N1|^2,  dtheta/dx3 = -|e| N2/|N2|^2,
//     dtheta/dx1 = (s0 - 1) dtheta/dx0 + (s3 - 1) dtheta/dx3,
//     dtheta/dx2 = -s0 dtheta/dx0 - s3 dtheta/dx3,
// with s_k = (x_k - x1).e / |e|^2 (the wing's position along the edge). A
// wing moving along -N rotates its face about the edge by |e| / |N| per unit
// length (|N|/|e| is its height); the edge vertices share that rotation by
// the linear (barycentric) interpolation of the normal displacement, which
// is why the three gradients of a face sum to zero (Bridson et al. 2003 give
// the same formulas). Force f_k = -kb sin(theta - theta0) dtheta/dx_k, and
// cos(theta - theta0), sin(theta - theta0) come from cos/sin theta without
// trigonometric calls. N1, N2 and 1/|N| come from the geometry pass of
// membraneGeometry.h (shared with the area and volume terms).
//
// Helpers: kb = 2 kc / sqrt(3) (Fedosov 2010) and Fedosov's theta0(Nv) =
// acos[(sqrt3 (Nv-2) - 5 pi) / (sqrt3 (Nv-2) - 3 pi)]. Note: on a sphere
// meshed with near-equilateral triangles the actual angle between
// neighbouring normals is only about sqrt(2/3) = 0.82 times Fedosov's theta0
// (large Nv: theta^2 -> 8 pi / (3 sqrt3 Nv), Fedosov's theta0^2 -> 4 pi /
// (sqrt3 Nv)), so a sphere with Fedosov's theta0 is not bending-stress-free;
// meanDihedralAngle() gives the mesh's own value (membraneBendingTest.cpp
// measures both).
//
// Continuum limit (what kb means macroscopically; bendingRigidityFromKb).
// Equilateral lattice of edge a inscribed in a smooth surface with mean
// curvature H and Gaussian curvature K, theta0 = 0. Across an edge with unit
// direction e and in-plane normal p, the two wings sit at +-(sqrt3 a/2) p
// and the edge ends at +-(a/2) e, so the angle between the two flat
// triangles is the second difference of the surface height,
//     theta = (h_wing1 + h_wing2 - h_end1 - h_end2) / (sqrt3 a / 2)
//           = (a / (2 sqrt3)) (3 k_p - k_e),
// k_p, k_e the normal curvatures along p and e (NOT k_p a/sqrt3, the normal
// of the smooth surface at the two centroids: the flat triangles are chords).
// With k(psi) = H + D cos 2 psi over the three edge directions 60 degrees
// apart, sum_3 theta^2 = a^2 (3 H^2 - 2 K); the energy per vertex
// (kb / 2) sum theta^2 over the vertex area sqrt3 a^2 / 2 is
//     sqrt3 kb H^2 - (2 / sqrt3) kb K  =  2 kappa H^2 + kappa_G K
// (Helfrich with c0 = 0), so
//     kappa = sqrt3 kb / 2,   kappa_G = -2 kb / sqrt3 = -(4/3) kappa,
// as Seung & Nelson (1988, Phys. Rev. A 38:1005) found. Fedosov's
// kb = 2 kc / sqrt3 is exactly its inverse: kappa = kc. A closed sphere
// then has the energy 4 pi (2 kappa + kappa_G) = 4 pi kb / sqrt3 = (8/3) pi kc,
// not Helfrich's 8 pi kc (kappa_G = 0); the Gaussian term is a constant on a
// closed surface (Gauss-Bonnet) and exerts no force, which is why matching
// a sphere's energy (kb = 2 sqrt3 kc) would triple the rigidity.
// membraneBendingRigidityTest.cpp measures kappa with this kernel on
// cylinders of both lattice orientations (sqrt3 kb / 2 to 1e-3 at R = 22
// edges) and the sphere energy (4 pi kb / sqrt3 to the test's 5 % on the
// shell meshes).
#ifndef DPDCORE_BENDINGFORCE_H
#define DPDCORE_BENDINGFORCE_H

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "membraneGeometry.h"
#include "triMesh.h"

namespace dpd {

// Signed angle theta between the two normals of a dihedral (see above).
inline double dihedralAngle(const Points& x, const Dihedral& d) {
  const Vec3 x0 = x.col(d.v0), x1 = x.col(d.v1), x2 = x.col(d.v2), x3 = x.col(d.v3);
  const Vec3 n1 = (x1 - x0).cross(x2 - x0);
  const Vec3 n2 = (x2 - x3).cross(x1 - x3);
  const Vec3 e = x2 - x1;
  return std::atan2(n1.cross(n2).dot(e) / e.norm(), n1.dot(n2));
}

// theta0 is one spontaneous angle for every hinge (Fedosov: theta0(Nv) of a
// sphere), unless cos0/sin0 hold one angle per hinge (same order as the
// hinges): e.g. each hinge's angle on a reference shape, which makes that
// shape bending-stress-free (spontaneousAnglesFromShape), as the per-edge
// rest lengths make it stress-free for the springs.
struct BendingParams {
  double kb = 0.0;      // energy per edge (model units), 0 disables the term
  double theta0 = 0.0;  // spontaneous angle (rad), > 0 for a sphere
  std::vector<double> cos0, sin0;  // per hinge cos/sin theta0_k; empty: theta0
};

// Per-hinge spontaneous angles theta0_k = the angle of dihedral k of topo on
// the shape x (cos0/sin0 of p are overwritten; theta0 is kept for reports).
inline void spontaneousAnglesFromShape(BendingParams& p, const Points& x,
                                       const std::vector<Dihedral>& dihedrals) {
  p.cos0.resize(dihedrals.size());
  p.sin0.resize(dihedrals.size());
  for (std::size_t k = 0; k < dihedrals.size(); ++k) {
    const double t = dihedralAngle(x, dihedrals[k]);
    p.cos0[k] = std::cos(t);
    p.sin0[k] = std::sin(t);
  }
}

// kb from the macroscopic bending rigidity kc (Fedosov 2010).
inline double bendingKbFromKc(double kc) { return 2.0 * kc / std::sqrt(3.0); }

// The continuum bending rigidity kappa = sqrt3 kb / 2 of the lattice (see
// above) and its Gaussian modulus kappa_G = -2 kb / sqrt3.
inline double bendingRigidityFromKb(double kb) { return 0.5 * std::sqrt(3.0) * kb; }
inline double gaussianRigidityFromKb(double kb) { return -2.0 * kb / std::sqrt(3.0); }

// Fedosov's spontaneous angle of a sphere meshed with nv vertices (eq. 12).
inline double fedosovTheta0(int nv) {
  const double s = std::sqrt(3.0) * (nv - 2);
  return std::acos((s - 5.0 * M_PI) / (s - 3.0 * M_PI));
}

// Mean theta over all dihedrals (e.g. the spontaneous angle of the reference
// shape when it should be bending-stress-free on average).
inline double meanDihedralAngle(const Points& x, const std::vector<Dihedral>& dihedrals) {
  double s = 0.0;
  for (const Dihedral& d : dihedrals) s += dihedralAngle(x, d);
  return dihedrals.empty() ? 0.0 : s / static_cast<double>(dihedrals.size());
}

// One dihedral with the indices of its two triangles in the mesh, so the
// kernel reads their normals from the geometry pass (membraneGeometry.h)
// instead of recomputing them: t1 is the stored triangle (v0, v1, v2), t2
// the stored triangle (v3, v2, v1), each up to a cyclic rotation (which
// leaves the stored normal unchanged).
struct BendingHinge {
  int v0, v1, v2, v3;
  int t1, t2;
};

// One hinge per dihedral of topo (same order). Defined in
// membraneForces.cpp. Throws InputError if a dihedral's triangles are not
// in tri as cyclic rotations of (v0, v1, v2) and (v3, v2, v1).
std::vector<BendingHinge> makeBendingHinges(const std::vector<Triangle>& tri,
                                            const MeshTopology& topo);

namespace detail {
// The kernel; PerHinge reads theta0 of each hinge from p.cos0/p.sin0.
template <bool PerHinge>
inline double bendingKernel(const BendingParams& p, const std::vector<BendingHinge>& hinges,
                            const Points& x, const TriangleGeometry& geo, Points& f) {
  using namespace kmath;
  const double kb = p.kb;
  const double gc0 = std::cos(p.theta0), gs0 = std::sin(p.theta0);
  const double* pc0 = p.cos0.data();
  const double* ps0 = p.sin0.data();
  const double* xp = x.data();
  const double* np = geo.normal.data();
  const double* ip = geo.invNormLength.data();
  double* fp = f.data();
  double energy = 0.0;
  const std::size_t nh = hinges.size();
  for (std::size_t k = 0; k < nh; ++k) {
    const BendingHinge& h = hinges[k];
    const double c0 = PerHinge ? pc0[k] : gc0, s0 = PerHinge ? ps0[k] : gs0;
    const V3 x0 = load(xp, h.v0), x1 = load(xp, h.v1), x2 = load(xp, h.v2), x3 = load(xp, h.v3);
    const V3 n1 = load(np, h.t1), n2 = load(np, h.t2);
    const double i1 = ip[h.t1], i2 = ip[h.t2];  // 1/|N1|, 1/|N2|
    const V3 e = x2 - x1;
    const double esq = dot(e, e);
    const double elen = std::sqrt(esq);  // sqrt and division run in parallel
    const double invEsq = 1.0 / esq;
    const double invElen = elen * invEsq;
    const double i12 = i1 * i2;
    const double cosT = dot(n1, n2) * i12;
    const double sinT = dot(cross(n1, n2), e) * i12 * invElen;
    const double sinD = sinT * c0 - cosT * s0;  // sin(theta - theta0)
    const double cosD = cosT * c0 + sinT * s0;  // cos(theta - theta0)
    energy += 1.0 - cosD;
    // f0 = -kb sin(theta - theta0) dtheta/dx0 = kb sin(..) |e| N1 / |N1|^2
    const double coef = kb * sinD * elen;
    const V3 f0 = (coef * i1 * i1) * n1;
    const V3 f3 = (coef * i2 * i2) * n2;
    const double t0 = dot(x0 - x1, e) * invEsq;
    const double t3 = dot(x3 - x1, e) * invEsq;
    const V3 f2 = t0 * f0 + t3 * f3;  // minus the force on v2
    add(fp, h.v0, f0);
    add(fp, h.v3, f3);
    add(fp, h.v1, f2 - f0 - f3);      // the four forces sum to zero
    sub(fp, h.v2, f2);
  }
  return kb * energy;
}
}  // namespace detail

// Adds the bending forces to f and returns V_bending (eq. 12). geo must be
// the geometry pass at the same x (computeTriangleGeometry). Throws
// InputError if p has per-hinge angles for another number of hinges.
inline double bendingForces(const BendingParams& p, const std::vector<BendingHinge>& hinges,
                            const Points& x, const TriangleGeometry& geo, Points& f) {
  if (p.kb == 0.0) return 0.0;
  if (p.cos0.empty()) return detail::bendingKernel<false>(p, hinges, x, geo, f);
  if (p.cos0.size() != hinges.size() || p.sin0.size() != hinges.size())
    throw InputError("bending: " + std::to_string(p.cos0.size()) +
                     " per-hinge spontaneous angles for " + std::to_string(hinges.size()) +
                     " hinges");
  return detail::bendingKernel<true>(p, hinges, x, geo, f);
}

}  // namespace dpd

#endif
