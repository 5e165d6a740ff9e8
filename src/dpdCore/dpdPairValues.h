// The DPD pair forces of a batch of pairs: the hot loop of the periodic
// fluid (dpdFluid.cpp) and of the spheroid's core (spheroidModelStep.cpp).
//
// Description
//     For each pair k of particles a, b, Groot & Warren 1997 (J Chem Phys
//     107:4423, eqs. 2-5) as in dpdPairForce.h, with x_ab, r = |x_ab|,
//     w = 1 - r/rc, w^R = w^wPower and xi = theta_ab / sqrt(dt) from the
//     pair's counter-RNG bits (counterRng.h: uniform, unit variance,
//     symmetric in a and b), xi = (bits xiScale) xiScale2:
//
//         g_k = [a w + w^R (sigma xi - gamma w^R (x_ab . v_ab) / r)] x_ab / r
//
//     (the force on a; on b its negative; 0 at r = 0), the energy
//     a rc w^2 / 2 and the virial g_k . x_ab. The caller sums them.
//
//     Two implementations of the same IEEE operations in the same order
//     (libdpdCore has -ffp-contract=off): scalar, and AVX-512 (F, VL, DQ;
//     eight pairs at a time, chosen at run time: kernelChoice.h).
//     Their results are bitwise the same; they differ in speed only.
//
// SourceFiles
//     dpdPairValues.cpp
#ifndef DPDCORE_DPDPAIRVALUES_H
#define DPDCORE_DPDPAIRVALUES_H

#include "counterRng.h"
#include "dpdPairForce.h"

#include <cmath>
#include <cstdint>

namespace dpd {

struct DpdPairConstants {
  double invRc, a, gamma, sigma, halfARc, wPower;
  double xiScale, xiScale2;  // signed 64 random bits -> xi = theta / sqrt(dt)
  std::uint64_t key;         // CounterRng(seed, step, dpdPair).key()

  static DpdPairConstants of(const DpdPairParams& p, double xiScale, double xiScale2,
                             std::uint64_t key) {
    return {1.0 / p.rc, p.a,     p.gamma,  p.sigma, 0.5 * p.a * p.rc,
            p.wPower,   xiScale, xiScale2, key};
  }
};

// Inputs: velocity components of particle i at vx[s i], vy[s i], vz[s i]
// (s = vStride), identities id[i] (or i itself where id is null); the n
// pairs (a[k], b[k]) with x_ab and r2. Outputs: g, energy, virial.
struct DpdPairBatch {
  const double* vx;
  const double* vy;
  const double* vz;
  int vStride;
  const int* id;
  int n;
  const int* a;
  const int* b;
  const double* dx;
  const double* dy;
  const double* dz;
  const double* r2;
  double* gx;
  double* gy;
  double* gz;
  double* energy;
  double* virial;
};

// One pair, the scalar operations of every implementation: x_ab (dx, dy,
// dz, r2), xv = x_ab . v_ab and the identities give g, energy and virial.
template <bool LinearWeight>
inline void dpdPairValue(const DpdPairConstants& c, double dx, double dy, double dz, double r2,
                         double xv, std::uint64_t ida, std::uint64_t idb, double& gx,
                         double& gy, double& gz, double& energy, double& virial) {
  const std::uint64_t lo = ida < idb ? ida : idb, hi = ida < idb ? idb : ida;
  const std::uint64_t bits = splitMix64(c.key + CounterRng::golden * ((lo << 32) | hi));
  const double xi = static_cast<double>(static_cast<std::int64_t>(bits)) * c.xiScale * c.xiScale2;
  const double r = std::sqrt(r2);
  const double invR = r2 > 0.0 ? 1.0 / r : 0.0;
  const double w = 1.0 - r * c.invRc;
  const double wR = LinearWeight ? w : std::pow(w, c.wPower);
  const double fr = (c.a * w + wR * (c.sigma * xi - c.gamma * wR * xv * invR)) * invR;
  gx = fr * dx;
  gy = fr * dy;
  gz = fr * dz;
  energy = c.halfARc * w * w;
  virial = fr * r2;
}

using DpdPairValues = void (*)(const DpdPairConstants& c, const DpdPairBatch& p);

// The fastest implementation this CPU runs, for w^R = w (linear) or not.
DpdPairValues dpdPairValues(bool linearWeight);

// The scalar one, for tests that compare the two.
DpdPairValues dpdPairValuesScalar(bool linearWeight);

}  // namespace dpd

#endif
