// Membrane viscosity: dissipative + random force on every membrane edge
// (paper eqs. 3-5; Fedosov, Caswell & Karniadakis 2010, Biophys J 98:2215,
// eqs. 17-19; Espanol 1998 "fluid particle model", Phys Rev E 57:2930).
//
// Description
//     For an edge (i, j) with x_ij = x_i - x_j, e = x_ij / |x_ij|,
//     v_ij = v_i - v_j, the force on i (the force on j is its negative):
//
//         F^D_ij = -gammaT v_ij - gammaC (v_ij . e) e                (eq. 3)
//         F^R_ij = sqrt(2 kBT / dt) [ sqrt(2 gammaT) dWbarS
//                  + sqrt(3 gammaC - gammaT) tr(dW)/3 I ] . e         (eq. 5)
//
//     dW is a 3x3 matrix of independent unit-variance random numbers (the
//     Wiener increments divided by sqrt(dt)), dWbarS = (dW + dW^T)/2 -
//     tr(dW)/3 I its symmetric trace-free part. Then
//     <F^R F^R^T> dt = 2 kBT (gammaT I + gammaC e e^T): the
//     fluctuation-dissipation theorem holds for every edge direction.
//     Needs gammaT <= 3 gammaC (the root); gammaC = gammaT/3 (the default
//     of Fedosov 2010) makes the trace term vanish.
//
//     Membrane viscosity (eq. 4): eta_m = sqrt(3) gammaT + sqrt(3) gammaC / 4.
//
//     Departures from the paper: eq. 5 of the paper writes
//     2 sqrt(2 sqrt(3)/13) eta_m, i.e. sqrt(2 gammaT) for gammaC = gammaT/3
//     but with eta_m outside the root (a typo: the amplitude is
//     2 sqrt(2 sqrt(3) eta_m / 13)); we use Fedosov's general form above.
//
//     Random numbers: counterRng.h, stream rngStream::membraneViscosity,
//     keyed by (seed, step, i, j). Only the symmetric part S = (dW + dW^T)/2
//     enters, so by default S is drawn directly: its three diagonal entries
//     (unit variance) and three off-diagonal ones (variance 1/2, as
//     (dW_ab + dW_ba)/2), independent and uniform, from the six 32-bit
//     halves of three hashes of the pair (MembraneNoise below). These are
//     the same first two moments as nine independent unit-variance dW
//     entries, which is all the fluctuation-dissipation balance needs (as
//     Groot & Warren 1997 allow uniform noise for DPD); hashing is the cost
//     of this loop. (Earlier versions drew the nine entries of dW from five
//     hashes: another random stream, the same statistics; bench/README.md.)
//     gaussianNoise = true draws the nine entries of dW as Gaussians.
//
//     No potential energy: addMembraneViscosity returns 0 so that it can be
//     summed with the conservative terms.
//
// Usage
//     MembraneViscosityParams mv = MembraneViscosityParams::fromViscosity(etaM, kBT);
//     addMembraneViscosity(mv, topo.edges, x, vTilde, dt, seed, step, f);
//
//     entry         | description                        | default
//     gammaT        | translational friction [F t / L]   | (required)
//     gammaC        | central friction, >= gammaT / 3    | gammaT / 3
//     kBT           | temperature [energy]               | (required)
//     gaussianNoise | Gaussian instead of uniform dW     | false
#ifndef DPDCORE_MEMBRANEVISCOSITY_H
#define DPDCORE_MEMBRANEVISCOSITY_H

#include "counterRng.h"
#include "membraneGeometry.h"
#include "simdPack.h"
#include "triMesh.h"
#include "types.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace dpd {

struct MembraneViscosityParams {
  double gammaT = 0.0;
  double gammaC = 0.0;
  double kBT = 0.0;
  bool gaussianNoise = false;

  // gammaT from eta_m with the default gammaC = gammaT / 3:
  // eta_m = sqrt(3) gammaT (1 + 1/12) -> gammaT = 12 eta_m / (13 sqrt(3)).
  static MembraneViscosityParams fromViscosity(double etaM, double kBT) {
    const double gT = 12.0 * etaM / (13.0 * std::sqrt(3.0));
    MembraneViscosityParams p{gT, gT / 3.0, kBT, false};
    p.validate();
    return p;
  }

  double viscosity() const { return std::sqrt(3.0) * (gammaT + 0.25 * gammaC); }  // eq. 4

  // Throws InputError unless 0 <= gammaT <= 3 gammaC and kBT >= 0.
  // (Cheap when valid: the message is only built on failure.)
  void validate() const {
    const bool finite = gammaT >= 0.0 && gammaC >= 0.0 && std::isfinite(gammaT) &&
                        std::isfinite(gammaC);
    if (finite && gammaT <= 3.0 * gammaC * (1.0 + 1e-12) && kBT >= 0.0) return;
    std::ostringstream msg;
    if (!finite)
      msg << "membrane viscosity: gammaT = " << gammaT << " and gammaC = " << gammaC
          << " must be finite and >= 0";
    else if (gammaT > 3.0 * gammaC * (1.0 + 1e-12))
      msg << "membrane viscosity: gammaT = " << gammaT << " must not exceed 3 gammaC = "
          << 3.0 * gammaC << " (the random force needs sqrt(3 gammaC - gammaT); "
          << "the default is gammaC = gammaT / 3)";
    else
      msg << "membrane viscosity: kBT = " << kBT << " must be >= 0";
    throw InputError(msg.str());
  }
};

// The default (uniform) random force of eq. 5 on an edge: F^R_ij for the
// unit vector e = e_ij, drawn from three hashes of (seed, step, i, j)
// (symmetric in i, j; see the header). Shared by addMembraneViscosity and
// the fused edge kernel (membraneEdgeForces.h), so both draw the same numbers.
class MembraneNoise {
 public:
  // p validated, dt > 0.
  MembraneNoise(const MembraneViscosityParams& p, double dt, std::uint64_t seed,
                std::uint64_t step)
      : rng_(seed, step, rngStream::membraneViscosity) {
    const double amp = std::sqrt(2.0 * p.kBT / dt);
    aS_ = amp * std::sqrt(2.0 * p.gammaT);
    aT_ = amp * std::sqrt(std::max(0.0, 3.0 * p.gammaC - p.gammaT)) / 3.0;
  }

  kmath::V3 force(int i, int j, kmath::V3 e) const {
    std::uint64_t b0, b1, b2;
    bits(i, j, b0, b1, b2);
    const simd::V3<double> f = forceFromBits<double>(&b0, &b1, &b2, {e.x, e.y, e.z});
    return {f.x, f.y, f.z};
  }

  // The three hashes of edge (i, j) (symmetric in i, j); bitsOrdered: the
  // same for i <= j.
  void bits(int i, int j, std::uint64_t& b0, std::uint64_t& b1, std::uint64_t& b2) const {
    if (i < j) {
      bitsOrdered(i, j, b0, b1, b2);
    } else {
      bitsOrdered(j, i, b0, b1, b2);
    }
  }
  void bitsOrdered(int i, int j, std::uint64_t& b0, std::uint64_t& b1,
                   std::uint64_t& b2) const {
    b0 = rng_.bitsOrdered(i, j);
    b1 = splitMix64(b0 + 2 * CounterRng::golden);
    b2 = splitMix64(b0 + 3 * CounterRng::golden);
  }

  // F^R from the hashes of one edge per lane (b0[l], b1[l], b2[l]: lane l,
  // simdPack.h), the same operations in every lane as force().
  template <class T>
  simd::V3<T> forceFromBits(const std::uint64_t* b0, const std::uint64_t* b1,
                            const std::uint64_t* b2, simd::V3<T> e) const {
    using P = simd::Pack<T>;
    // u = CounterRng::toUniformUnit32 of each 32-bit half: uniform, variance 1
    const T unit = P::splat(1.7320508075688772 * 0x1.0p-31);
    const T sqrtHalf = P::splat(0.70710678118654752);
    T h[6];
    P::int32Halves(b0, h[0], h[1]);
    P::int32Halves(b1, h[2], h[3]);
    P::int32Halves(b2, h[4], h[5]);
    // S = sym(dW): diagonal s00, s11, s22; off-diagonal s01, s02, s12.
    const T s00 = h[0] * unit, s11 = h[1] * unit, s22 = h[2] * unit;
    const T s01 = sqrtHalf * (h[3] * unit), s02 = sqrtHalf * (h[4] * unit),
            s12 = sqrtHalf * (h[5] * unit);
    const T tr = s00 + s11 + s22;
    const T t3 = tr / P::splat(3.0);
    // aS (S - tr/3 I) e + aT tr e
    const T aS = P::splat(aS_);
    const T c = P::splat(aT_) * tr;
    return {aS * ((s00 - t3) * e.x + s01 * e.y + s02 * e.z) + c * e.x,
            aS * (s01 * e.x + (s11 - t3) * e.y + s12 * e.z) + c * e.y,
            aS * (s02 * e.x + s12 * e.y + (s22 - t3) * e.z) + c * e.z};
  }

 private:
  CounterRng rng_;
  double aS_ = 0.0, aT_ = 0.0;
};

// Adds F^D + F^R of every edge to f (force on edge.i, its negative on
// edge.j). x, v: positions and (predicted) velocities; dt > 0 the time
// step; (seed, step) key the random numbers. Returns 0 (no potential).
inline double addMembraneViscosity(const MembraneViscosityParams& p,
                                   const std::vector<Edge>& edges, const Points& x,
                                   const Points& v, double dt, std::uint64_t seed,
                                   std::uint64_t step, Points& f) {
  p.validate();
  if (!(dt > 0.0)) {
    std::ostringstream msg;
    msg << "membrane viscosity: dt = " << dt << " must be > 0";
    throw InputError(msg.str());
  }
  const double gT = p.gammaT, gC = p.gammaC;
  if (!p.gaussianNoise) {
    using namespace kmath;
    const MembraneNoise noise(p, dt, seed, step);
    const double* xp = x.data();
    const double* vp = v.data();
    double* fp = f.data();
    for (const Edge& ed : edges) {
      const int i = ed.i, j = ed.j;
      const V3 xij = load(xp, i) - load(xp, j);
      const V3 vij = load(vp, i) - load(vp, j);
      const double l = std::sqrt(dot(xij, xij));
      const V3 e = l > 0.0 ? (1.0 / l) * xij : V3{0.0, 0.0, 0.0};
      const V3 fij = noise.force(i, j, e) - gT * vij - (gC * dot(vij, e)) * e;
      add(fp, i, fij);
      sub(fp, j, fij);
    }
    return 0.0;
  }
  // Gaussian noise: the nine entries of dW, numbers k = 0..4 of the pair.
  const CounterRng rng(seed, step, rngStream::membraneViscosity);
  const double amp = std::sqrt(2.0 * p.kBT / dt);
  const double aS = amp * std::sqrt(2.0 * p.gammaT);
  const double aT = amp * std::sqrt(std::max(0.0, 3.0 * p.gammaC - p.gammaT)) / 3.0;
  for (const Edge& ed : edges) {
    const int i = ed.i, j = ed.j;
    const Vec3 xij = x.col(i) - x.col(j);
    const Vec3 vij = v.col(i) - v.col(j);
    const double l = xij.norm();
    const Vec3 e = l > 0.0 ? Vec3(xij / l) : Vec3::Zero();
    double w[9];
    for (unsigned k = 0; k < 4; ++k)
      CounterRng::toGaussianPair(rng.bits(i, j, k), w[2 * k], w[2 * k + 1]);
    double unused;
    CounterRng::toGaussianPair(rng.bits(i, j, 4), w[8], unused);
    // dW row-major: w[3 r + c]. S = (W + W^T)/2, A = S - tr/3 I.
    const double tr = w[0] + w[4] + w[8];
    const double t3 = tr / 3.0;
    const double s01 = 0.5 * (w[1] + w[3]), s02 = 0.5 * (w[2] + w[6]), s12 = 0.5 * (w[5] + w[7]);
    const Vec3 Ae(
        (w[0] - t3) * e[0] + s01 * e[1] + s02 * e[2],
        s01 * e[0] + (w[4] - t3) * e[1] + s12 * e[2],
        s02 * e[0] + s12 * e[1] + (w[8] - t3) * e[2]);
    const Vec3 fij = -gT * vij - (gC * vij.dot(e)) * e + aS * Ae + (aT * tr) * e;
    f.col(i) += fij;
    f.col(j) -= fij;
  }
  return 0.0;
}

}  // namespace dpd

#endif
