// The sums of one row of the spheroid's core pair list (verletList.h),
// with the penalty of paper eq. 6 on vertex rows: the second half of
// SpheroidModel::pairForces (spheroidModelStep.cpp), after the pair values
// of a batch of rows (dpdPairValues.h).
//
// Pair force on i (on j its negative), Groot & Warren 1997 with the paper's
// eq. 2 conservative part, x_ij = x_i - x_j, r = |x_ij|, w = 1 - r/rc:
//     f_ij = [a w + w^R (sigma xi / sqrt(dt) - gamma w^R (x_ij . v_ij) / r)] x_ij / r,
// given per pair as g (and its energy a rc w^2 / 2). Vertex rows (i a shell
// vertex, every j a core particle): plus the penalty of eq. 6 on the core
// particle, -kPen (s + delta) n for s = n . (x_j - x_i) > -delta (n the
// vertex normal; as f_ij on i, +kPen (s + delta) n), and the nearest
// vertex of each core particle within rc (for the bounce-back). Sums in
// list order, so a run is bitwise the same whichever implementation made
// the pair values, and whether they came in a batch or one by one.
#ifndef DPDCORE_COREPAIRROW_H
#define DPDCORE_COREPAIRROW_H

#include "dpdPairValues.h"
#include "simdPack.h"

#include <cstdint>

namespace dpd {

struct CorePenalty {
  double kPen, delta;
  int nv;  // number of shell vertices: core particle j is column j, index j - nv
};

// Pair k of row i: the pair force g (plus, on vertex rows, the penalty)
// added to the row's sum fi and taken from particle j; nearest vertex.
template <bool VertexRow>
DPDCORE_ALWAYS_INLINE void corePairAdd(const CorePenalty& c, int i, int j, double xx, double xy,
                                       double xz, double rr, double fx, double fy, double fz,
                                       const double* __restrict nn, double* __restrict fp,
                                       double* __restrict nearestR2,
                                       int* __restrict nearestVertex, double& fix, double& fiy,
                                       double& fiz) {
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

// Row i with its m partners j (hj) at x_ij (hx, hy, hz, r2 hr), pair
// values g (gx, gy, gz) and energies e from a batch; returns the row's energy.
template <bool VertexRow>
double corePairRowSums(const CorePenalty& c, int i, int m, const int* __restrict hj,
                       const double* __restrict hx, const double* __restrict hy,
                       const double* __restrict hz, const double* __restrict hr,
                       const double* __restrict gx, const double* __restrict gy,
                       const double* __restrict gz, const double* __restrict e,
                       const double* __restrict nn, double* __restrict fp,
                       double* __restrict nearestR2, int* __restrict nearestVertex) {
  double fix = 0.0, fiy = 0.0, fiz = 0.0, energy = 0.0;
  for (int k = 0; k < m; ++k) {
    energy += e[k];
    corePairAdd<VertexRow>(c, i, hj[k], hx[k], hy[k], hz[k], hr[k], gx[k], gy[k], gz[k], nn, fp,
                           nearestR2, nearestVertex, fix, fiy, fiz);
  }
  fp[3 * i] += fix;
  fp[3 * i + 1] += fiy;
  fp[3 * i + 2] += fiz;
  return energy;
}

// The same row with its pair values computed on the way (dpdPairValue):
// the portable path, one pass and no batch buffers; the same numbers.
template <bool VertexRow, bool LinearWeight>
double corePairRowFused(const DpdPairConstants& pc, const CorePenalty& c, int i, int m,
                        const int* __restrict hj, const double* __restrict hx,
                        const double* __restrict hy, const double* __restrict hz,
                        const double* __restrict hr, const double* __restrict vp,
                        const double* __restrict nn, double* __restrict fp,
                        double* __restrict nearestR2, int* __restrict nearestVertex) {
  const double vix = vp[3 * i], viy = vp[3 * i + 1], viz = vp[3 * i + 2];
  double fix = 0.0, fiy = 0.0, fiz = 0.0, energy = 0.0;
  for (int k = 0; k < m; ++k) {
    const int j = hj[k];
    const double xx = hx[k], xy = hy[k], xz = hz[k], rr = hr[k];
    const double xv = xx * (vix - vp[3 * j]) + xy * (viy - vp[3 * j + 1]) +
                      xz * (viz - vp[3 * j + 2]);
    double fx, fy, fz, e, virial;
    dpdPairValue<LinearWeight>(pc, xx, xy, xz, rr, xv, static_cast<std::uint32_t>(i),
                               static_cast<std::uint32_t>(j), fx, fy, fz, e, virial);
    energy += e;
    corePairAdd<VertexRow>(c, i, j, xx, xy, xz, rr, fx, fy, fz, nn, fp, nearestR2,
                           nearestVertex, fix, fiy, fiz);
  }
  fp[3 * i] += fix;
  fp[3 * i + 1] += fiy;
  fp[3 * i + 2] += fiz;
  return energy;
}

}  // namespace dpd

#endif
