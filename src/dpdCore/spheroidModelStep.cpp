// One step of the DPD spheroid (spheroidModel.h): the modified velocity
// Verlet (Groot & Warren 1997) with the bounce-back, and the force
// evaluation of paper eq. 1: the membrane terms (eqs. 3-5, 7-14), the core's
// DPD pairs (eq. 2) with the penalty of eq. 6, the external forces.
#include "spheroidModel.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "corePairRow.h"
#include "counterRng.h"
#include "dpdPairValues.h"
#include "kernelChoice.h"
#include "shellContainment.h"

namespace {
// Elapsed time [s] of the steady clock: a few ns a call (vDSO), against a
// system call for the process CPU time
double clockSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

namespace dpd {

void SpheroidModel::computeForces(const Points& x, const Points& v, Points& f) {
  // Membrane: conservative terms, viscosity and its random force on the
  // first nv_ columns (membraneForces.h; no copies of the shell).
  double t0 = clockSeconds();
  energies_.membrane =
      membrane_->computeWithViscosity(x, v, viscosity_, vv_.dt(), options_.seed, step_, f);
  // Vertex normals serve only the core (penalty of eq. 6, bounce-back).
  if (nc_ > 0) vertexNormals(membrane_->triangles(), membrane_->geometry().normal, normal_);
  double t1 = clockSeconds();
  times_.shell += t1 - t0;

  const double exchanged = times_.pairExchange;
  pairForces(x, v, f);
  t0 = clockSeconds();
  times_.corePairs += t0 - t1 - (times_.pairExchange - exchanged);
  load_.apply(x, nv_, f);
  if (external_) external_(x, v, time(), f);
  times_.external += clockSeconds() - t0;
}

void SpheroidModel::pairForces(const Points& x, const Points& v, Points& f) {
  energies_.corePairs = 0.0;
  if (nc_ == 0) return;
  std::fill(nearestVertex_.begin(), nearestVertex_.end(), -1);
  std::fill(nearestR2_.begin(), nearestR2_.end(), corePair_.rc * corePair_.rc);

  // Verlet list with a skin (verletList.h), rebuilt only when a particle
  // moved more than skin/2; no vertex-vertex pairs (membrane terms only).
  // Its canonical order makes the sums below independent of when it was
  // built, so a run is bitwise the same for any skin.
  if (pairs_.needsRebuild(x)) {
    pairs_.build(x, corePair_.rc, neighbourSkin_, nv_);
    rowsShared_ = false;
  }
  // Shared among ranks: this rank's rows only (spheroidModelShare.cpp)
  const bool shared = share_.shared();
  if (shared && !rowsShared_) shareRows(x);
  if (shared) std::fill(rowEnergy_.begin(), rowEnergy_.end(), 0.0);
  const int maxRow = pairs_.maxRowLength();
  // Rows are gathered into batches of about pairBatch pairs: enough for the
  // vector kernel to run in full passes, few enough to stay in cache.
  constexpr int pairBatch = 256;
  const std::size_t cap = static_cast<std::size_t>(pairBatch + maxRow + 16);
  if (hitJ_.size() < cap) {
    for (auto* h : {&hitI_, &hitJ_, &rowI_, &rowEnd_}) h->resize(cap);
    for (auto* h : {&hitX_, &hitY_, &hitZ_, &hitR2_, &pairGx_, &pairGy_, &pairGz_, &pairE_,
                    &pairVirial_})
      h->resize(cap);
  }

  const DpdPairParams& pp = corePair_;
  // xi = uniformUnit(bits) / sqrt(dt) (counterRng.h), as two products.
  const DpdPairConstants c =
      DpdPairConstants::of(pp, 1.7320508075688772 * 0x1.0p-63, 1.0 / std::sqrt(vv_.dt()),
                           CounterRng(options_.seed, step_, rngStream::dpdPair).key());
  const bool linear = pp.wPower == 1.0;
  const DpdPairValues values = dpdPairValues(linear);
  // AVX-512: the pair values a batch of rows at a time, then the sums;
  // portable: one pass per row. The same numbers either way.
  const bool batched = avx512Kernels();
  const CorePenalty pen{penaltyStrength_, penaltyRange_, nv_};
  const int nv = nv_, n = nv_ + nc_;
  const double rc2 = pp.rc * pp.rc;
  const int* rowStart = shared ? shareRowStart_.data() : pairs_.rowStarts();
  const int* nb = shared ? shareNeighbours_.data() : pairs_.neighbours();
  double* rowEnergy = rowEnergy_.data();
  const double* __restrict xp = x.data();
  const double* vp = v.data();
  const double* np = normal_.data();
  double* fp = f.data();
  int* __restrict hi = hitI_.data();
  int* __restrict hj = hitJ_.data();
  double* __restrict hx = hitX_.data();
  double* __restrict hy = hitY_.data();
  double* __restrict hz = hitZ_.data();
  double* __restrict hr = hitR2_.data();
  int* __restrict rowI = rowI_.data();
  int* __restrict rowEnd = rowEnd_.data();
  double* nr2 = nearestR2_.data();
  int* nvx = nearestVertex_.data();
  double energy = 0.0;
  int total = 0, numRows = 0;
  // The pair values of the batch, then each row's sums in list order.
  auto flush = [&] {
    values(c, DpdPairBatch{vp, vp + 1, vp + 2, 3, nullptr, total, hi, hj, hx, hy, hz, hr,
                           pairGx_.data(), pairGy_.data(), pairGz_.data(), pairE_.data(),
                           pairVirial_.data()});
    for (int r = 0, k = 0; r < numRows; k = rowEnd[r++]) {
      const int i = rowI[r], m = rowEnd[r] - k;
      const double* gx = pairGx_.data() + k;
      const double* gy = pairGy_.data() + k;
      const double* gz = pairGz_.data() + k;
      const double* e = pairE_.data() + k;
      const double rowE =
          i < nv ? corePairRowSums<true>(pen, i, m, hj + k, hx + k, hy + k, hz + k, hr + k, gx,
                                         gy, gz, e, np + 3 * i, fp, nr2, nvx)
                 : corePairRowSums<false>(pen, i, m, hj + k, hx + k, hy + k, hz + k, hr + k, gx,
                                          gy, gz, e, np, fp, nr2, nvx);
      energy += rowE;
      if (shared) rowEnergy[i] = rowE;
    }
    total = numRows = 0;
  };
  // Each row: a branch-free filter of the listed pairs to those within rc
  // (every candidate is written, only hits advance m).
  for (int i = 0; i < n; ++i) {
    const int kBegin = rowStart[i], kEnd = rowStart[i + 1];
    if (kBegin == kEnd) continue;
    const double xix = xp[3 * i], xiy = xp[3 * i + 1], xiz = xp[3 * i + 2];
    int m = total;
    for (int k = kBegin; k < kEnd; ++k) {
      const int j = nb[k];
      const double dx = xix - xp[3 * j], dy = xiy - xp[3 * j + 1], dz = xiz - xp[3 * j + 2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      hj[m] = j;
      hx[m] = dx;
      hy[m] = dy;
      hz[m] = dz;
      hr[m] = r2;
      m += (r2 < rc2);
    }
    if (m == total) continue;
    if (!batched) {  // portable kernels: the row at once (corePairRow.h)
      const bool vertex = i < nv;
      const double* nn = vertex ? np + 3 * i : np;
      double rowE;
      if (vertex)
        rowE = linear ? corePairRowFused<true, true>(c, pen, i, m, hj, hx, hy, hz, hr, vp, nn, fp,
                                                     nr2, nvx)
                      : corePairRowFused<true, false>(c, pen, i, m, hj, hx, hy, hz, hr, vp, nn, fp,
                                                      nr2, nvx);
      else
        rowE = linear ? corePairRowFused<false, true>(c, pen, i, m, hj, hx, hy, hz, hr, vp, nn,
                                                      fp, nr2, nvx)
                      : corePairRowFused<false, false>(c, pen, i, m, hj, hx, hy, hz, hr, vp, nn,
                                                       fp, nr2, nvx);
      energy += rowE;
      if (shared) rowEnergy[i] = rowE;
      continue;
    }
    std::fill(hi + total, hi + m, i);  // the row of each pair, for the batch
    total = m;
    rowI[numRows] = i;
    rowEnd[numRows++] = total;
    if (total >= pairBatch) flush();
  }
  if (total > 0) flush();
  energies_.corePairs = energy;
  if (shared) {
    const double t0 = clockSeconds();
    gatherPairForces(f);
    times_.pairExchange += clockSeconds() - t0;
  }
}

void SpheroidModel::bounceBack() {
  for (int c = 0; c < nc_; ++c) {
    const int j = nearestVertex_[c];
    if (j < 0) continue;  // farther than rc from every vertex: deep inside
    const int i = nv_ + c;
    const Vec3 n = normal_.col(j);
    const double s = n.dot(s_.x.col(i) - s_.x.col(j));
    if (s <= 0.0) continue;
    s_.x.col(i) -= (2.0 * s) * n;
    // An elastic collision along n: the relative normal velocity reverses
    // and momentum is conserved (core mass mc, vertex mass mv; equal masses
    // exchange their normal components).
    const double vn = n.dot(s_.v.col(i) - s_.v.col(j));
    if (vn > 0.0) {
      const double mc = params_.mass, mv = params_.vertexMass;
      s_.v.col(i) -= (2.0 * mv / (mc + mv)) * vn * n;
      s_.v.col(j) += (2.0 * mc / (mc + mv)) * vn * n;
    }
  }
}

void SpheroidModel::step() {
  const double t0 = clockSeconds();
  vv_.drift(s_);
  const double t1 = clockSeconds();
  bounceBack();
  const double t2 = clockSeconds();
  times_.integrator += t1 - t0;
  times_.bounceBack += t2 - t1;
  ++step_;
  const Points& vt = vv_.predictsSeparately() ? s_.vTilde : s_.v;
  s_.f.setZero();
  computeForces(s_.x, vt, s_.f);
  const double t3 = clockSeconds();
  vv_.kick(s_);
  checkFinite();
  times_.integrator += clockSeconds() - t3;
}

}  // namespace dpd
