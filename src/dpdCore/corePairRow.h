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
// the pair values.
#ifndef DPDCORE_COREPAIRROW_H
#define DPDCORE_COREPAIRROW_H

namespace dpd {

struct CorePenalty {
  double kPen, delta;
  int nv;  // number of shell vertices: core particle j is column j, index j - nv
};

// Row i with its m partners j (hj) at x_ij (hx, hy, hz, r2 hr), pair
// values g (gx, gy, gz) and energies e; returns the row's energy.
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
    const int j = hj[k];
    energy += e[k];
    double fx = gx[k], fy = gy[k], fz = gz[k];
    if constexpr (VertexRow) {
      // Eq. 6: s = n_vertex . (x_core - x_vertex) = -n . x_ij, s < 0
      // inside. The penalty acts on the core particle j along -n, i.e.
      // +kPen (s + delta) n on the vertex i, as the pair force f_ij.
      const double s = -(nn[0] * hx[k] + nn[1] * hy[k] + nn[2] * hz[k]);
      if (s > -c.delta) {
        const double fpen = c.kPen * (s + c.delta);
        fx += fpen * nn[0];
        fy += fpen * nn[1];
        fz += fpen * nn[2];
      }
      const int cj = j - c.nv;
      if (hr[k] < nearestR2[cj]) nearestR2[cj] = hr[k], nearestVertex[cj] = i;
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
