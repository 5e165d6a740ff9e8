// The DPD pair forces of one row of the spheroid's core pair list
// (verletList.h), with the penalty of paper eq. 6 on vertex rows: the hot
// loop of SpheroidModel::pairForces (spheroidModelStep.cpp), which filters
// each row to its pairs within rc and hands them here.
//
// Pair force on i (on j its negative), Groot & Warren 1997 with the paper's
// eq. 2 conservative part, x_ij = x_i - x_j, r = |x_ij|, w = 1 - r/rc:
//     f_ij = [a w + w^R (sigma xi / sqrt(dt) - gamma w^R (x_ij . v_ij) / r)] x_ij / r,
// w^R = w^wPower, xi the pair's unit-variance uniform number (counterRng.h,
// symmetric in i, j), conservative energy a rc w^2 / 2 per pair (returned).
// Vertex rows (i a shell vertex, every j a core particle): plus the penalty
// of eq. 6 on the core particle, -kPen (s + delta) n for
// s = n . (x_j - x_i) > -delta (n the vertex normal; as f_ij on i,
// +kPen (s + delta) n), and the nearest vertex of each core particle within
// rc (for the bounce-back). Templates: no branch on the row kind or the
// weight exponent inside the loop.
#ifndef DPDCORE_COREPAIRROW_H
#define DPDCORE_COREPAIRROW_H

#include <cmath>

#include "counterRng.h"

namespace dpd {

// The pair forces of one row of the pair list: particle i with the m
// partners j > i within rc (hit buffers: j, x_ij, r^2). VertexRow: i is a
// shell vertex and every j a core particle (the list has no vertex-vertex
// pairs): DPD forces plus the penalty of eq. 6, and the nearest vertex of
// each core particle (bounce-back). Otherwise core-core: DPD forces only.
// LinearWeight: w^R = 1 - r/rc (else (1 - r/rc)^wPower).
struct PairRowConstants {
  double invRc, a, gamma, sigma, halfARc, wPower, invSqrtDt, kPen, delta;
  int nv;
};

template <bool VertexRow, bool LinearWeight>
double pairRow(const PairRowConstants& c, const CounterRng& rng, int i, int m,
               const int* __restrict hj, const double* __restrict hx,
               const double* __restrict hy, const double* __restrict hz,
               const double* __restrict hr, const double* __restrict vp,
               const double* __restrict nn, double* __restrict fp,
               double* __restrict nearestR2, int* __restrict nearestVertex) {
  const double invRc = c.invRc, a = c.a, gamma = c.gamma, sigma = c.sigma;
  const double invSqrtDt = c.invSqrtDt;
  const double vix = vp[3 * i], viy = vp[3 * i + 1], viz = vp[3 * i + 2];
  double fix = 0.0, fiy = 0.0, fiz = 0.0, energy = 0.0;
  for (int k = 0; k < m; ++k) {
    const int j = hj[k];
    const double xx = hx[k], xy = hy[k], xz = hz[k], rr = hr[k];
    const double r = std::sqrt(rr);
    const double invR = rr > 0.0 ? 1.0 / r : 0.0;
    const double w = 1.0 - r * invRc;
    const double wR = LinearWeight ? w : std::pow(w, c.wPower);
    const double xv = xx * (vix - vp[3 * j]) + xy * (viy - vp[3 * j + 1]) +
                      xz * (viz - vp[3 * j + 2]);
    const double xi = rng.uniformUnit(i, j) * invSqrtDt;
    energy += c.halfARc * w * w;
    const double fr = (a * w + wR * (sigma * xi - gamma * wR * xv * invR)) * invR;
    double fx = fr * xx, fy = fr * xy, fz = fr * xz;
    if constexpr (VertexRow) {
      // Eq. 6: s = n_vertex . (x_core - x_vertex) = -n . x_ij, s < 0
      // inside. The penalty acts on the core particle j along -n, i.e.
      // +kPen (s + delta) n on the vertex i, as the pair force f_ij.
      const double s = -(nn[0] * xx + nn[1] * xy + nn[2] * xz);
      if (s > -c.delta) {
        const double fpen = c.kPen * (s + c.delta);
        fx += fpen * nn[0];
        fy += fpen * nn[1];
        fz += fpen * nn[2];
      }
      const int cj = j - c.nv;
      if (rr < nearestR2[cj]) nearestR2[cj] = rr, nearestVertex[cj] = i;
    }
    fix += fx;
    fiy += fy;
    fiz += fz;
    fp[3 * j] -= fx;
    fp[3 * j + 1] -= fy;
    fp[3 * j + 2] -= fz;
  }
  fp[3 * i] += fix;
  fp[3 * i + 1] += fiy;
  fp[3 * i + 2] += fiz;
  return energy;
}

}  // namespace dpd

#endif
