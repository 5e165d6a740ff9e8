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
//     read-modify-write each;
//   - two edges at a time in the two lanes of an SSE2 register
//     (simdPack.h; x86-64 always has SSE2, other CPUs take one edge at a
//     time): the kernel body is one template, instantiated for one edge
//     (double) and for two (simd::D2), with loads and stores per lane and
//     the forces and energies summed lane 0 first, so the two give bitwise
//     the same numbers (membraneLanesTest.cpp), and the same as before the
//     lanes (the trajectory of bench/spheroidBench's shell did not change
//     in any bit). Instruction counts per edge: bench/README.md. Where the
//     CPU has AVX-512 (kernelChoice.h), eight edges at a time first, the
//     same body for an eight-lane type (membraneEdgeAvx512.cpp).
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
#include "kernelChoice.h"
#include "membraneGeometry.h"
#include "membraneViscosity.h"
#include "simdPack.h"
#include "wlcPowSpring.h"

// The eight-edge pass is built on x86-64 (membraneEdgeAvx512.cpp).
#if defined(__x86_64__) && defined(__GNUC__)
#define DPDCORE_HAVE_AVX512_EDGES 1
#endif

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
// Everything the edge pass reads, set up once per call.
struct EdgePassData {
  const MembraneEdge* edges;
  double kBTOverP, m, powEnergyFactor, kb, gT, gC, gc0, gs0;
  const double* c0;  // per hinge cos/sin theta0 (PerHinge), else null
  const double* s0;
  const double* x;
  const double* v;
  const double* n;     // triangle normals
  const double* invN;  // 1 / |normal|
  double* f;
};

// l^-m (wlcPowSpring.h's invPowM) in lanes.
template <int M, class T>
inline T invPowMLanes(T invL, T l, double m) {
  if constexpr (M == 0) {
    return simd::Pack<T>::map(l, [m](double a) { return std::pow(a, -m); });
  } else {
    T r = invL;
    for (int k = 1; k < M; ++k) r = r * invL;
    return r;
  }
}

// Edges k .. k + W - 1 (W = Pack<T>::W lanes, one edge each): their forces
// added to f and their energies to eSpring and eBend, lane 0 first, then
// lane 1: the scalar order, so every sum is bitwise the one-by-one sum.
// (Forced inline: as a call, its constants and pointers were reloaded per pair.)
template <class T, int M, bool PerHinge>
DPDCORE_ALWAYS_INLINE void membraneEdgeBlock(const EdgePassData& c, const MembraneNoise& noise, int k,
                              double& eSpring, double& eBend) {
  using P = simd::Pack<T>;
  using V = simd::V3<T>;
  constexpr int W = P::W;
  // (Indices read from the records where used: copied into small arrays
  // first, they were shuffled through vector registers and the stack.)
  const MembraneEdge* E = c.edges + k;
  const T lmax = P::gather([&](int l) { return E[l].lmax; });
  const T invLmax = P::gather([&](int l) { return E[l].invLmax; });
  const T kp = P::gather([&](int l) { return E[l].kp; });
  const T one = P::splat(1.0), quarter = P::splat(0.25);

  const V xi = simd::gather3<T>(c.x, [&](int l) { return E[l].i; });
  const V xj = simd::gather3<T>(c.x, [&](int l) { return E[l].j; });
  const V d = xj - xi;
  const T esq = simd::dot(d, d);
  const T l = simd::sqrt(esq);
  if (!P::allLess(l, lmax)) {
    for (int q = 0; q < W; ++q) {
      const MembraneEdge& ed = c.edges[k + q];
      const double lq = P::lane(l, q);
      if (!(lq < ed.lmax))
        throwSpringPastLmax(k + q, WlcPowSpring{ed.i, ed.j, ed.lmax, ed.invLmax, ed.kp}, lq);
    }
  }
  // Spring (wlcPowSpring.h): one division gives 1/l and 1/(1 - x).
  const T xr = l * invLmax;
  const T omx = one - xr;
  const T q = one / (l * omx);
  const T invL = omx * q;
  const T invOmx = l * q;
  const T fPow = kp * invPowMLanes<M>(invL, l, c.m);
  const T kBTOverP = P::splat(c.kBTOverP);
  const T dUdl = kBTOverP * (quarter * invOmx * invOmx - quarter + xr) - fPow;
  const T eWlc = P::splat(0.25 * c.kBTOverP) * lmax * xr * xr *
                 (P::splat(3.0) - P::splat(2.0) * xr) * invOmx;
  // U_POW, subtracted for m = 1 (-kp ln l), added otherwise
  const T ePow = (M == 1) ? kp * P::map(l, [](double a) { return std::log(a); })
                          : fPow * l * P::splat(c.powEnergyFactor);
  V fi = (dUdl * invL) * d;  // on i; minus on j

  // Viscosity (membraneViscosity.h): e_ij = (x_i - x_j) / l.
  const V e = (-invL) * d;
  const V vij = simd::gather3<T>(c.v, [&](int l) { return E[l].i; }) -
                simd::gather3<T>(c.v, [&](int l) { return E[l].j; });
  std::uint64_t b0[W], b1[W], b2[W];
  for (int q = 0; q < W; ++q) noise.bitsOrdered(E[q].i, E[q].j, b0[q], b1[q], b2[q]);  // i < j
  fi = fi - P::splat(c.gT) * vij - (P::splat(c.gC) * simd::dot(vij, e)) * e +
       noise.forceFromBits<T>(b0, b1, b2, e);

  // Bending (bendingForce.h) with v1 = i, v2 = j, edge vector d.
  const T c0 = PerHinge ? P::gather([&](int q) { return c.c0[k + q]; }) : P::splat(c.gc0);
  const T s0 = PerHinge ? P::gather([&](int q) { return c.s0[k + q]; }) : P::splat(c.gs0);
  const V x0 = simd::gather3<T>(c.x, [&](int l) { return E[l].w0; });
  const V x3 = simd::gather3<T>(c.x, [&](int l) { return E[l].w3; });
  const V n1 = simd::gather3<T>(c.n, [&](int l) { return E[l].t1; });
  const V n2 = simd::gather3<T>(c.n, [&](int l) { return E[l].t2; });
  const T i1 = P::gather([&](int l) { return c.invN[E[l].t1]; });
  const T i2 = P::gather([&](int l) { return c.invN[E[l].t2]; });
  const T invEsq = invL * invL;
  const T i12 = i1 * i2;
  const T cosT = simd::dot(n1, n2) * i12;
  const T sinT = simd::dot(simd::cross(n1, n2), d) * i12 * invL;
  const T sinD = sinT * c0 - cosT * s0;
  const T cosD = cosT * c0 + sinT * s0;
  const T eHinge = one - cosD;
  const T coef = P::splat(c.kb) * sinD * l;
  const V f0 = (coef * i1 * i1) * n1;
  const V f3 = (coef * i2 * i2) * n2;
  const T t0 = simd::dot(x0 - xi, d) * invEsq;
  const T t3 = simd::dot(x3 - xi, d) * invEsq;
  const V f2 = t0 * f0 + t3 * f3;
  const V fI = fi + (f2 - f0 - f3), fJ = fi + f2;
  for (int q = 0; q < W; ++q) {
    eSpring += P::lane(eWlc, q);
    if constexpr (M == 1) {
      eSpring -= P::lane(ePow, q);
    } else {
      eSpring += P::lane(ePow, q);
    }
    eBend += P::lane(eHinge, q);
    simd::addLane(c.f, E[q].w0, f0, q);
    simd::addLane(c.f, E[q].w3, f3, q);
    simd::addLane(c.f, E[q].i, fI, q);
    simd::subLane(c.f, E[q].j, fJ, q);
  }
}

// Edges [0, returned) eight at a time (membraneEdgeAvx512.cpp; call only
// where avx512Kernels(), kernelChoice.h).
template <int M, bool PerHinge>
int membraneEdgeBlocksAvx512(const EdgePassData& c, const MembraneNoise& noise, int numEdges,
                             double& eSpring, double& eBend);

// The pass: eight edges at a time where the CPU has AVX-512, then pairs
// of edges in two lanes where SSE2 is there, the rest one by one; the same
// forces either way (simdPack.h), bitwise.
template <int M, bool PerHinge>
MembraneEdgeEnergies membraneEdgeKernel(const std::vector<MembraneEdge>& edges,
                                        const WlcPowSprings& s, const BendingParams& bp,
                                        const TriangleGeometry& geo,
                                        const MembraneViscosityParams& visc, double dt,
                                        std::uint64_t seed, std::uint64_t step, const Points& x,
                                        const Points& v, Points& f, bool lanes = true) {
  const EdgePassData c{edges.data(),
                       s.kBTOverP,
                       s.m,
                       (M == 1) ? 0.0 : 1.0 / (s.m - 1.0),
                       bp.kb,
                       visc.gammaT,
                       visc.gammaC,
                       std::cos(bp.theta0),
                       std::sin(bp.theta0),
                       PerHinge ? bp.cos0.data() : nullptr,
                       PerHinge ? bp.sin0.data() : nullptr,
                       x.data(),
                       v.data(),
                       geo.normal.data(),
                       geo.invNormLength.data(),
                       f.data()};
  const MembraneNoise noise(visc, dt, seed, step);
  const int ne = static_cast<int>(edges.size());
  int k = 0;
  double eSpring = 0.0, eBend = 0.0;
#if DPDCORE_HAVE_AVX512_EDGES
  if (lanes && avx512Kernels())
    k = membraneEdgeBlocksAvx512<M, PerHinge>(c, noise, ne, eSpring, eBend);
#endif
#if DPDCORE_HAVE_D2
  if (lanes)
    for (; k + 1 < ne; k += 2)
      membraneEdgeBlock<simd::D2, M, PerHinge>(c, noise, k, eSpring, eBend);
#endif
  (void)lanes;
  for (; k < ne; ++k) membraneEdgeBlock<double, M, PerHinge>(c, noise, k, eSpring, eBend);
  return {eSpring, bp.kb * eBend};
}

template <bool PerHinge>
MembraneEdgeEnergies membraneEdgeDispatch(const std::vector<MembraneEdge>& edges,
                                          const WlcPowSprings& s, const BendingParams& bp,
                                          const TriangleGeometry& geo,
                                          const MembraneViscosityParams& visc, double dt,
                                          std::uint64_t seed, std::uint64_t step,
                                          const Points& x, const Points& v, Points& f,
                                          bool lanes) {
  if (s.m == 1.0) return membraneEdgeKernel<1, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f, lanes);
  if (s.m == 2.0) return membraneEdgeKernel<2, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f, lanes);
  if (s.m == 3.0) return membraneEdgeKernel<3, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f, lanes);
  if (s.m == 4.0) return membraneEdgeKernel<4, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f, lanes);
  return membraneEdgeKernel<0, PerHinge>(edges, s, bp, geo, visc, dt, seed, step, x, v, f, lanes);
}
}  // namespace detail

// Adds the three terms of every edge to f (the first Nv columns of x, v, f
// are the shell) and returns the spring and bending energies. geo: the
// geometry pass at x. visc must use uniform noise (gaussianNoise = false)
// and have been validated; dt > 0. bp has no per-hinge angles or one per edge.
// lanes = false takes one edge at a time (the reference for the two-lane
// pass in tests: the same numbers, bitwise).
inline MembraneEdgeEnergies membraneEdgeForces(const std::vector<MembraneEdge>& edges,
                                               const WlcPowSprings& s, const BendingParams& bp,
                                               const TriangleGeometry& geo,
                                               const MembraneViscosityParams& visc, double dt,
                                               std::uint64_t seed, std::uint64_t step,
                                               const Points& x, const Points& v, Points& f,
                                               bool lanes = true) {
  if (bp.cos0.empty())
    return detail::membraneEdgeDispatch<false>(edges, s, bp, geo, visc, dt, seed, step, x, v, f,
                                               lanes);
  return detail::membraneEdgeDispatch<true>(edges, s, bp, geo, visc, dt, seed, step, x, v, f,
                                            lanes);
}

}  // namespace dpd

#endif
