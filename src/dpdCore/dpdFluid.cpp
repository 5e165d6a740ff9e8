// Periodic DPD fluid: set-up, force sweep, observables (see dpdFluid.h).
#include "dpdFluid.h"

#include "counterRng.h"
#include "dpdPairValues.h"

#include <cmath>
#include <sstream>

namespace dpd {

namespace {

DpdFluidParams checked(const DpdFluidParams& p) {
  std::ostringstream msg;
  if (p.numParticles < 2)
    msg << "DpdFluid: numParticles = " << p.numParticles << " must be >= 2";
  else if (!(p.density > 0.0))
    msg << "DpdFluid: density = " << p.density << " must be > 0";
  else if (p.sortEvery < 0)
    msg << "DpdFluid: sortEvery = " << p.sortEvery << " must be >= 0 (0: never)";
  if (!msg.str().empty()) throw InputError(msg.str());
  return p;
}

}  // namespace

DpdFluid::DpdFluid(const DpdFluidParams& p)
    : p_(checked(p)),
      pair_(DpdPairParams::fromTemperature(p.a, p.gamma, p.kBT, p.rc, p.wPower)),
      vv_(p.dt, p.lambda),
      L_(std::cbrt(p.numParticles / p.density)) {
  if (L_ < 3.0 * p.rc) {
    std::ostringstream msg;
    msg << "DpdFluid: box side L = (numParticles/density)^(1/3) = " << L_
        << " must be >= 3 rc = " << 3.0 * p.rc << "; use more particles";
    throw InputError(msg.str());
  }
  const int n = p.numParticles;
  state_.resize(n);
  id_.resize(n);
  const CounterRng rx(p.seed, 0, rngStream::initialPositions);
  const CounterRng rv(p.seed, 0, rngStream::initialVelocities);
  const double sv = std::sqrt(p.kBT);
  for (int i = 0; i < n; ++i) {
    id_[i] = i;
    for (int d = 0; d < 3; ++d) {
      state_.x(d, i) = L_ * rx.uniform(i, i, d);
      state_.v(d, i) = sv * rv.gaussian(i, i, d);
    }
  }
  state_.v.colwise() -= state_.v.rowwise().mean();

  vxs_.resize(n);
  vys_.resize(n);
  vzs_.resize(n);
  fxs_.resize(n);
  fys_.resize(n);
  fzs_.resize(n);
  ids_.resize(n);
  tmp_.resize(3, n);
  tmpId_.resize(n);

  vv_.initForces(state_, [this](const Points& x, const Points& v, Points& f) {
    computeForces(x, v, f);
  });
}

void DpdFluid::step() {
  ++step_;
  vv_.step(state_, [this](const Points& x, const Points& v, Points& f) {
    computeForces(x, v, f);
  });
  if (p_.sortEvery > 0 && step_ % p_.sortEvery == 0) sortParticles();
}

void DpdFluid::computeForces(const Points& x, const Points& v, Points& f) {
  cells_.build(x, p_.rc, CellBox::periodicBox(Vec3::Constant(L_)));
  const int n = cells_.size();
  const int* __restrict ord = cells_.order().data();
  double* __restrict vx = vxs_.data();
  double* __restrict vy = vys_.data();
  double* __restrict vz = vzs_.data();
  double* __restrict fx = fxs_.data();
  double* __restrict fy = fys_.data();
  double* __restrict fz = fzs_.data();
  int* __restrict id = ids_.data();
  for (int a = 0; a < n; ++a) {
    const int i = ord[a];
    vx[a] = v(0, i);
    vy[a] = v(1, i);
    vz[a] = v(2, i);
    id[a] = id_[i];
    fx[a] = fy[a] = fz[a] = 0.0;
  }

  const DpdPairParams& pp = pair_;
  // theta / sqrt(dt) straight from the 64 random bits (uniform, unit variance).
  const DpdPairConstants c =
      DpdPairConstants::of(pp, 1.7320508075688772 * 0x1.0p-63 / std::sqrt(p_.dt), 1.0,
                           CounterRng(p_.seed, step_, rngStream::dpdPair).key());
  const DpdPairValues values = dpdPairValues(pp.wPower == 1.0);
  const std::size_t cap = cells_.hitCapacity();
  for (auto* buf : {&gxs_, &gys_, &gzs_, &es_, &virs_})
    if (buf->size() < cap) buf->resize(cap);
  double* __restrict gx = gxs_.data();
  double* __restrict gy = gys_.data();
  double* __restrict gz = gzs_.data();
  double* __restrict e = es_.data();
  double* __restrict vir = virs_.data();
  double energy = 0.0, virial = 0.0;
  // A cell's pairs at once (dpdPairValues.h), then the sums in list
  // order: the force on a over its row, and -g on each partner b.
  cells_.forEachCellHits([&](int numRows, const int* rowEnd, int numPairs, const int* pa,
                             const int* pb, const double* dx, const double* dy,
                             const double* dz, const double* r2) {
    values(c, DpdPairBatch{vx, vy, vz, 1, id, numPairs, pa, pb, dx, dy, dz, r2, gx, gy, gz, e,
                           vir});
    for (int r = 0, k = 0; r < numRows; ++r) {
      const int a = pa[k];
      double fxa = 0.0, fya = 0.0, fza = 0.0;
      for (; k < rowEnd[r]; ++k) {
        const int bb = pb[k];
        energy += e[k];
        virial += vir[k];
        fxa += gx[k];
        fya += gy[k];
        fza += gz[k];
        fx[bb] -= gx[k];
        fy[bb] -= gy[k];
        fz[bb] -= gz[k];
      }
      fx[a] += fxa;
      fy[a] += fya;
      fz[a] += fza;
    }
  });

  for (int a = 0; a < n; ++a) {
    const int i = ord[a];
    f(0, i) += fx[a];
    f(1, i) += fy[a];
    f(2, i) += fz[a];
  }
  energy_ = energy;
  virial_ = virial;
}

void DpdFluid::sortParticles() {
  // The cell order of the last force evaluation is the order of the
  // current positions (x has not moved since). Wrap x into the box.
  const std::vector<int>& ord = cells_.order();
  const int n = state_.size();
  auto permute = [&](Points& m) {
    for (int a = 0; a < n; ++a) tmp_.col(a) = m.col(ord[a]);
    m.swap(tmp_);
  };
  for (int a = 0; a < n; ++a) {
    tmp_(0, a) = cells_.xs()[a];
    tmp_(1, a) = cells_.ys()[a];
    tmp_(2, a) = cells_.zs()[a];
  }
  state_.x.swap(tmp_);
  permute(state_.v);
  permute(state_.f);
  for (int a = 0; a < n; ++a) tmpId_[a] = id_[ord[a]];
  id_.swap(tmpId_);
  // cells_ now refers to the old order; computeForces() rebuilds it.
}

double DpdFluid::kineticTemperature() const {
  const int n = state_.size();
  return state_.v.squaredNorm() / (3.0 * n - 3.0);
}

Vec3 DpdFluid::totalMomentum() const { return state_.v.rowwise().sum(); }

double DpdFluid::pressure() const {
  const double V = L_ * L_ * L_;
  return (state_.v.squaredNorm() + virial_) / (3.0 * V);
}

}  // namespace dpd
