// The per-edge membrane terms of the WLC-POW shell in one pass over the
// edges: spring (eqs. 9-11, wlcPowSpring.h), bending hinge (eq. 12,
// bendingForce.h), membrane viscosity and its random force (eqs. 3-5,
// membraneViscosity.h). Same formulas as those kernels (see their headers);
// this file only changes how they are evaluated:
//   - one edge record (vertices i < j, the hinge's two wings and two
//     triangles, the spring's constants), read in edge order;
//   - the edge vector d = x_j - x_i, its length l and 1/l are computed once
//     (one sqrt and one division per edge for the three terms: the
//     bending kernel's 1/|e|^2 is (1/l)^2);
//   - the forces of the three terms on i and j are summed before one
//     read-modify-write each.
// The hinges are stored oriented so that their edge runs from v1 = i to
// v2 = j (a dihedral (v0, v1, v2, v3) and its relabelling (v3, v2, v1, v0)
// have the same triangles and the same angle theta), so e = d exactly.
// Results agree with the separate kernels to round-off (the summation
// order differs); membraneEdgeForcesTest.cpp checks that.
//
// Used by MembraneForceSet::computeWithViscosity (membraneForces.h) for the
// WLC-POW law with uniform noise; the other laws take the separate kernels.
#ifndef DPDCORE_MEMBRANEEDGEFORCES_H
#define DPDCORE_MEMBRANEEDGEFORCES_H

#include <cstdint>
#include <vector>

#include "bendingForce.h"
#include "counterRng.h"
#include "membraneGeometry.h"
#include "membraneViscosity.h"
#include "wlcPowSpring.h"

namespace dpd {

// One edge with its spring and its hinge (48 bytes).
struct MembraneEdge {
  int i, j;        // edge vertices, i < j (= hinge v1, v2)
  int w0, w3;      // hinge wings: triangles (w0, i, j) and (w3, j, i)
  int t1, t2;      // their indices in the mesh (normals of the geometry pass)
  double lmax, invLmax, kp;  // spring constants (WlcPowSpring)
};

// Edge records from springs and hinges on the same edges in the same order
// (as makeWlcPowSprings and makeBendingHinges build them from one
// MeshTopology). Returns false (and leaves out empty) if they do not match.
bool makeMembraneEdges(const WlcPowSprings& springs, const std::vector<BendingHinge>& hinges,
                       std::vector<MembraneEdge>& out);

struct MembraneEdgeEnergies {
  double spring = 0.0;   // V_in-plane, eq. 9
  double bending = 0.0;  // V_bending, eq. 12
};

namespace detail {
template <int M, bool PerHinge>
MembraneEdgeEnergies membraneEdgeKernel(const std::vector<MembraneEdge>& edges,
                                        const WlcPowSprings& s, const BendingParams& bp,
                                        const TriangleGeometry& geo,
                                        const MembraneViscosityParams& visc, double dt,
                                        std::uint64_t seed, std::uint64_t step, const Points& x,
                                        const Points& v, Points& f) {
  using namespace kmath;
  const double kBTOverP = s.kBTOverP, m = s.m;
  const double powEnergyFactor = (M == 1) ? 0.0 : 1.0 / (m - 1.0);
  const double kb = bp.kb;
  const double gc0 = std::cos(bp.theta0), gs0 = std::sin(bp.theta0);
  const double* pc0 = bp.cos0.data();
  const double* ps0 = bp.sin0.data();
  const MembraneNoise noise(visc, dt, seed, step);
  const double gT = visc.gammaT, gC = visc.gammaC;
  const double* __restrict xp = x.data();
  const double* __restrict vp = v.data();
  const double* __restrict np = geo.normal.data();
  const double* __restrict ip = geo.invNormLength.data();
  double* __restrict fp = f.data();
  double eSpring = 0.0, eBend = 0.0;
  const int ne = static_cast<int>(edges.size());
  for (int k = 0; k < ne; ++k) {
    const MembraneEdge& ed = edges[k];
    const V3 xi = load(xp, ed.i), xj = load(xp, ed.j);
    const V3 d = xj - xi;
    const double esq = dot(d, d);
    const double l = std::sqrt(esq);
    if (!(l < ed.lmax)) {
      const WlcPowSpring sp{ed.i, ed.j, ed.lmax, ed.invLmax, ed.kp};
      throwSpringPastLmax(k, sp, l);  // also catches NaN
    }
    // Spring (wlcPowSpring.h): one division gives 1/l and 1/(1 - x).
    const double xr = l * ed.invLmax;
    const double omx = 1.0 - xr;
    const double q = 1.0 / (l * omx);
    const double invL = omx * q;
    const double invOmx = l * q;
    const double fPow = ed.kp * invPowM<M>(invL, l, m);
    const double dUdl = kBTOverP * (0.25 * invOmx * invOmx - 0.25 + xr) - fPow;
    eSpring += 0.25 * kBTOverP * ed.lmax * xr * xr * (3.0 - 2.0 * xr) * invOmx;
    if constexpr (M == 1) {
      eSpring -= ed.kp * std::log(l);
    } else {
      eSpring += fPow * l * powEnergyFactor;
    }
    V3 fi = (dUdl * invL) * d;  // on i; minus on j

    // Viscosity (membraneViscosity.h): e_ij = (x_i - x_j) / l.
    const V3 e = (-invL) * d;
    const V3 vij = load(vp, ed.i) - load(vp, ed.j);
    fi = fi - gT * vij - (gC * dot(vij, e)) * e + noise.force(ed.i, ed.j, e);

    // Bending (bendingForce.h) with v1 = i, v2 = j, edge vector d.
    const double c0 = PerHinge ? pc0[k] : gc0, s0 = PerHinge ? ps0[k] : gs0;
    const V3 x0 = load(xp, ed.w0), x3 = load(xp, ed.w3);
    const V3 n1 = load(np, ed.t1), n2 = load(np, ed.t2);
    const double i1 = ip[ed.t1], i2 = ip[ed.t2];
    const double invEsq = invL * invL;
    const double i12 = i1 * i2;
    const double cosT = dot(n1, n2) * i12;
    const double sinT = dot(cross(n1, n2), d) * i12 * invL;
    const double sinD = sinT * c0 - cosT * s0;
    const double cosD = cosT * c0 + sinT * s0;
    eBend += 1.0 - cosD;
    const double coef = kb * sinD * l;
    const V3 f0 = (coef * i1 * i1) * n1;
    const V3 f3 = (coef * i2 * i2) * n2;
    const double t0 = dot(x0 - xi, d) * invEsq;
    const double t3 = dot(x3 - xi, d) * invEsq;
    const V3 f2 = t0 * f0 + t3 * f3;
    add(fp, ed.w0, f0);
    add(fp, ed.w3, f3);
    add(fp, ed.i, fi + (f2 - f0 - f3));
    sub(fp, ed.j, fi + f2);
  }
  return {eSpring, kb * eBend};
}

template <bool PerHinge>
MembraneEdgeEnergies membraneEdgeDispatch(const std::vector<MembraneEdge>& edges,
                                          const WlcPowSprings& s, const BendingParams& bp,
                                          const TriangleGeometry& geo,
                                          const MembraneViscosityParams& visc, double dt,
                                          std::uint64_t seed, std::uint64_t step,
                                          const Points& x, const Points& v, Points& f) {
  if (s.m == 1.0) return membraneEdgeKernel<1, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f);
  if (s.m == 2.0) return membraneEdgeKernel<2, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f);
  if (s.m == 3.0) return membraneEdgeKernel<3, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f);
  if (s.m == 4.0) return membraneEdgeKernel<4, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f);
  return membraneEdgeKernel<0, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f);
}
}  // namespace detail

// Adds the three terms of every edge to f (the first Nv columns of x, v, f
// are the shell) and returns the spring and bending energies. geo: the
// geometry pass at x. visc must use uniform noise (gaussianNoise = false)
// and have been validated; dt > 0. bp has no per-hinge angles or one per edge.
inline MembraneEdgeEnergies membraneEdgeForces(const std::vector<MembraneEdge>& edges,
                                               const WlcPowSprings& s, const BendingParams& bp,
                                               const TriangleGeometry& geo,
                                               const MembraneViscosityParams& visc, double dt,
                                               std::uint64_t seed, std::uint64_t step,
                                               const Points& x, const Points& v, Points& f) {
  if (bp.cos0.empty())
    return detail::membraneEdgeDispatch<false>(edges, s, bp, geo, visc, dt, seed, step, x, v, f);
  return detail::membraneEdgeDispatch<true>(edges, s, bp, geo, visc, dt, seed, step, x, v, f);
}

}  // namespace dpd

#endif
