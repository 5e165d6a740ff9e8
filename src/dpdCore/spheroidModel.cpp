#include "spheroidModel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

#include "bendingForce.h"
#include "corePairRow.h"
#include "counterRng.h"
#include "meshCheck.h"
#include "neoHookeanTriangle.h"
#include "prestress.h"
#include "shellContainment.h"
#include "skalakTriangle.h"
#include "volumeConstraint.h"

namespace {
// Elapsed time [s] of the steady clock: a few ns a call (vDSO), against a
// system call for the process CPU time
double clockSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

namespace dpd {

namespace {

// The in-plane law on the stress-free reference positions ref.
InPlaneLaw makeInPlaneLaw(const ModelParameters& p, const SpheroidModelOptions& o,
                          const TriMesh& shell, const Points& ref, const MeshTopology& topo) {
  switch (o.law) {
    case MembraneLaw::NeoHookean:
      return makeNeoHookeanTriangles(p.shearModulus, shell.tri, ref);
    case MembraneLaw::Skalak:
      return makeSkalakTriangles(p.shearModulus, o.skalakC, shell.tri, ref);
    case MembraneLaw::WlcPow:
    default: {
      WlcPowParams w;
      w.kBT = p.kBT;
      w.p = p.p;
      w.x0 = p.x0;
      w.m = p.m;
      w.restLength = o.restLength;
      return makeWlcPowSprings(w, topo.edges, ref);
    }
  }
}

}  // namespace

SpheroidModel::SpheroidModel(const ModelParameters& params, const TriMesh& shell,
                             const SpheroidModelOptions& options)
    : params_(params), options_(options), vv_(params.timeStep, options.lambda) {
  checkClosedSurface(shell, "spheroid shell");
  nv_ = shell.numVertices();
  nc_ = params.hasCore ? params.numCoreParticles : 0;
  topo_ = buildTopology(shell);

  // Elastic reference: the shell itself, or its stress-free shape scaled by
  // 1/(1 + alpha) when prestressed (prestress.h); the volume target is the
  // given shell's.
  const Points reference = prestressedReference(shell.x, params.prestress);
  if (options.law == MembraneLaw::WlcPow && !(params.x0 * (1.0 + params.prestress) < 1.0)) {
    std::ostringstream msg;
    msg << "spheroid: prestress alpha = " << params.prestress << " starts the WLC-POW springs at "
        << "(1 + alpha) x0 = " << params.x0 * (1.0 + params.prestress)
        << " of their maximum length, expected < 1";
    throw InputError(msg.str());
  }
  BendingParams bending{params.kb, params.theta0, {}, {}};
  if (options.spontaneousAngle == SpontaneousAngle::ReferenceShape)
    spontaneousAnglesFromShape(bending, reference, topo_.dihedrals);
  membrane_ = std::make_unique<MembraneForceSet>(
      shell.tri, topo_, makeInPlaneLaw(params, options, shell, reference, topo_),
      std::move(bending),
      makeAreaConstraint(params.ka, params.kd, shell.tri, reference, options.areaReference),
      makeVolumeConstraint(params.kv, shell.tri, shell.x));

  viscosity_ = MembraneViscosityParams{params.gammaT, params.gammaC, params.kBT, false};
  viscosity_.validate();
  if (nc_ > 0)
    corePair_ = DpdPairParams::fromTemperature(params.coreRepulsion, params.coreGamma,
                                               params.kBT, params.coreCutoff);
  penaltyStrength_ = params.penaltyStrength;
  penaltyRange_ = options.penaltyRange >= 0.0 ? options.penaltyRange : 0.25 * params.coreCutoff;
  neighbourSkin_ = options.neighbourSkin >= 0.0 ? options.neighbourSkin : 0.1 * params.coreCutoff;
  if (!std::isfinite(options.neighbourSkin)) {
    std::ostringstream msg;
    msg << "spheroid: neighbourSkin = " << options.neighbourSkin
        << " must be finite (>= 0, or < 0 for the default rc / 10)";
    throw InputError(msg.str());
  }

  const int n = nv_ + nc_;
  s_.resize(n);
  // Shell vertices: rho_s A0tot / Nv each (spheroidParameters.h); core: particleMass.
  if (params.vertexMass != 1.0 || params.mass != 1.0) {
    s_.invMass.resize(n);
    s_.invMass.head(nv_).setConstant(1.0 / params.vertexMass);
    s_.invMass.tail(nc_).setConstant(1.0 / params.mass);
  }
  s_.x.leftCols(nv_) = shell.x;
  xShell_.resize(3, nv_);
  fShell_.resize(3, nv_);
  normal_.resize(3, nv_);
  nearestVertex_.assign(nc_, -1);
  nearestR2_.assign(nc_, 0.0);

  // Normals of the initial shape, for the core fill and the first bounce-back.
  xShell_ = shell.x;
  fShell_.setZero();
  membrane_->compute(xShell_, fShell_);
  vertexNormals(membrane_->triangles(), membrane_->geometry().normal, normal_);
  fillCore();
  relaxCore();
  // The placement tests the side of the nearest vertex; on a shell too
  // coarse for its core that differs from the exact (winding-number) side
  if (const int out = countLeakedCore()) {
    std::ostringstream msg;
    msg << "core: " << out << " of " << nc_ << " core particles lie outside the shell right "
        << "after their placement: a shell of " << nv_ << " vertices is too coarse for its core "
        << "(its flat facets cut into the core's volume); use more vertices (numVertices)";
    throw InputError(msg.str());
  }

  // Maxwell-Boltzmann velocities, zero net momentum.
  const CounterRng rng(options_.seed, 0, rngStream::spheroidVelocities);
  for (int i = 0; i < n; ++i) {
    const double sd = std::sqrt(params.kBT / (i < nv_ ? params.vertexMass : params.mass));
    for (int d = 0; d < 3; ++d) s_.v(d, i) = sd * rng.gaussian(i, d);
  }
  if (n > 0) s_.v.colwise() -= totalMomentum() / (nv_ * params.vertexMass + nc_ * params.mass);

  vv_.initForces(s_, [this](const Points& x, const Points& v, Points& f) {
    computeForces(x, v, f);
  });
}

void SpheroidModel::fillCore() {
  if (nc_ == 0) return;
  const Points& xs = s_.x;
  const Vec3 lo = xs.leftCols(nv_).rowwise().minCoeff();
  const Vec3 hi = xs.leftCols(nv_).rowwise().maxCoeff();
  const double minDist2 = penaltyRange_ * penaltyRange_;
  const CounterRng rng(options_.seed, 0, rngStream::spheroidCorePositions);
  int placed = 0;
  const long maxTries = 1000L * nc_ + 100000L;
  for (long k = 0; placed < nc_ && k < maxTries; ++k) {
    const Vec3 u(rng.uniform(static_cast<int>(k), 0), rng.uniform(static_cast<int>(k), 1),
                 rng.uniform(static_cast<int>(k), 2));
    const Vec3 p = lo + u.cwiseProduct(hi - lo);
    // Inside by eq. 6 with respect to the nearest vertex, and not closer to
    // the membrane than the penalty range.
    int nearest = 0;
    double best = (xs.col(0) - p).squaredNorm();
    for (int j = 1; j < nv_; ++j) {
      const double d2 = (xs.col(j) - p).squaredNorm();
      if (d2 < best) best = d2, nearest = j;
    }
    if (best < minDist2 || normal_.col(nearest).dot(p - xs.col(nearest)) > -penaltyRange_)
      continue;
    s_.x.col(nv_ + placed++) = p;
  }
  if (placed < nc_) {
    std::ostringstream msg;
    msg << "core: could place only " << placed << " of " << nc_
        << " core particles inside the shell (number density too high for its volume?)";
    throw InputError(msg.str());
  }
}

void SpheroidModel::relaxCore() {
  // Random placement overlaps particles: at a_ij >> kBT that is a large
  // potential energy, which a run would turn into heat (tens of kBT, taking
  // many relaxation times to leave). Steepest descent on the core's
  // conservative and penalty energies first; the shell stays fixed.
  if (nc_ == 0) return;
  const double rc = corePair_.rc, a = corePair_.a;
  const double maxMove = 0.02 * rc;
  const double mobility = a > 0.0 ? maxMove / a : 0.0;
  Points fc(3, nc_);
  for (int iter = 0; iter < 300; ++iter) {
    fc.setZero();
    cells_.build(s_.x, rc, CellBox::open());
    cells_.forEachPair([&](int i, int j, const Vec3& xij, double r2) {
      const bool iShell = i < nv_, jShell = j < nv_;
      if (iShell && jShell) return;
      Vec3 fij;
      dpdConservativePair(corePair_, xij, fij);
      if (!iShell) fc.col(i - nv_) += fij;
      if (!jShell) fc.col(j - nv_) -= fij;
      if (iShell || jShell) {
        const int vtx = iShell ? i : j, core = (iShell ? j : i) - nv_;
        const Vec3 n = normal_.col(vtx);
        const double sgn = iShell ? -n.dot(xij) : n.dot(xij);
        if (sgn > -penaltyRange_) fc.col(core) -= penaltyStrength_ * (sgn + penaltyRange_) * n;
      }
      (void)r2;
    });
    for (int c = 0; c < nc_; ++c) {
      Vec3 dx = mobility * fc.col(c);
      const double len = dx.norm();
      if (len > maxMove) dx *= maxMove / len;
      s_.x.col(nv_ + c) += dx;
    }
  }
}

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

  pairForces(x, v, f);
  t0 = clockSeconds();
  times_.corePairs += t0 - t1;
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
  if (pairs_.needsRebuild(x)) pairs_.build(x, corePair_.rc, neighbourSkin_, nv_);
  const int maxRow = pairs_.maxRowLength();
  if (static_cast<int>(hitJ_.size()) < maxRow) {
    hitJ_.resize(maxRow);
    for (auto* h : {&hitX_, &hitY_, &hitZ_, &hitR2_}) h->resize(maxRow);
  }

  const CounterRng rng(options_.seed, step_, rngStream::dpdPair);
  const DpdPairParams& pp = corePair_;
  const PairRowConstants c{1.0 / pp.rc, pp.a, pp.gamma, pp.sigma, 0.5 * pp.a * pp.rc,
                           pp.wPower, 1.0 / std::sqrt(vv_.dt()), penaltyStrength_,
                           penaltyRange_, nv_};
  const bool linear = pp.wPower == 1.0;
  const int nv = nv_, n = nv_ + nc_;
  const double rc2 = pp.rc * pp.rc;
  const int* rowStart = pairs_.rowStarts();
  const int* nb = pairs_.neighbours();
  const double* __restrict xp = x.data();
  const double* vp = v.data();
  const double* np = normal_.data();
  double* fp = f.data();
  int* __restrict hj = hitJ_.data();
  double* __restrict hx = hitX_.data();
  double* __restrict hy = hitY_.data();
  double* __restrict hz = hitZ_.data();
  double* __restrict hr = hitR2_.data();
  double* nr2 = nearestR2_.data();
  int* nvx = nearestVertex_.data();
  double energy = 0.0;
  // Each row: a branch-free filter of the listed pairs to those within rc
  // (every candidate is written, only hits advance m), then their forces.
  for (int i = 0; i < n; ++i) {
    const int kBegin = rowStart[i], kEnd = rowStart[i + 1];
    if (kBegin == kEnd) continue;
    const double xix = xp[3 * i], xiy = xp[3 * i + 1], xiz = xp[3 * i + 2];
    int m = 0;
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
    if (m == 0) continue;
    if (i < nv) {
      const double* nn = np + 3 * i;
      energy += linear ? pairRow<true, true>(c, rng, i, m, hj, hx, hy, hz, hr, vp, nn, fp, nr2, nvx)
                       : pairRow<true, false>(c, rng, i, m, hj, hx, hy, hz, hr, vp, nn, fp, nr2, nvx);
    } else {
      energy += linear ? pairRow<false, true>(c, rng, i, m, hj, hx, hy, hz, hr, vp, np, fp, nr2, nvx)
                       : pairRow<false, false>(c, rng, i, m, hj, hx, hy, hz, hr, vp, np, fp, nr2, nvx);
    }
  }
  energies_.corePairs = energy;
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

namespace {
// True if every entry is finite (neither NaN nor infinite): its exponent
// bits are not all ones. An integer OR-reduction that the compiler
// vectorises, instead of Eigen's allFinite() (its cost: bench/README.md).
bool allFinite(const Points& a) {
  constexpr std::uint64_t expMask = 0x7ff0000000000000ULL;
  const double* p = a.data();
  const long n = static_cast<long>(a.size());
  std::uint64_t bad = 0;
  for (long k = 0; k < n; ++k) {
    std::uint64_t b;
    std::memcpy(&b, p + k, sizeof b);
    bad |= static_cast<std::uint64_t>((b & expMask) == expMask);
  }
  return bad == 0;
}
}  // namespace

void SpheroidModel::checkFinite() const {
  if (allFinite(s_.x) && allFinite(s_.v)) return;
  std::ostringstream msg;
  msg << "spheroid: a position or velocity became NaN or infinite at step " << step_
      << " (time step " << vv_.dt() << " too large for the forces?)";
  throw InstabilityError(msg.str());
}

void SpheroidModel::setState(const Points& x, const Points& v, const Points& f,
                             std::uint64_t step) {
  const int n = nv_ + nc_;
  if (x.cols() != n || v.cols() != n || f.cols() != n) {
    std::ostringstream msg;
    msg << "spheroid state: " << x.cols() << " positions, " << v.cols() << " velocities and "
        << f.cols() << " forces given, expected " << n << " (" << nv_ << " shell + " << nc_
        << " core)";
    throw InputError(msg.str());
  }
  // Finite, and positions within a million diameters of the origin: a
  // corrupt or hand-edited state would otherwise overflow in the forces
  const double far = 1e6 * std::max(1.0, params_.diameter);
  const auto check = [&](const Points& a, const char* what, double bound) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(a(i, j)) || std::abs(a(i, j)) > bound) {
          std::ostringstream msg;
          msg << "spheroid state: " << what << " of particle " << j << " has the component "
              << a(i, j) << " (model units), expected a finite value"
              << (bound < HUGE_VAL ? " within 1e6 diameters of the origin" : "");
          throw InputError(msg.str());
        }
  };
  check(x, "the position", far);
  check(v, "the velocity", HUGE_VAL);
  check(f, "the force", HUGE_VAL);
  s_.x = x;
  s_.v = v;
  step_ = step;
  // Rebuild what the next step reads from the last force evaluation (normals,
  // nearest vertices: functions of x only), then keep the saved forces, whose
  // velocity-dependent part was evaluated at v~, not v.
  computeForces(s_.x, s_.v, s_.f);
  s_.f = f;
}

TriMesh SpheroidModel::shell() const {
  TriMesh m;
  m.x = s_.x.leftCols(nv_);
  m.tri = membrane_->triangles();
  return m;
}

namespace {
double groupTemperature(const Points& v, double mass) {
  const int n = static_cast<int>(v.cols());
  if (n < 2) return 0.0;
  const Vec3 mean = v.rowwise().mean();
  return mass * (v.colwise() - mean).squaredNorm() / (3.0 * (n - 1));
}
}  // namespace

double SpheroidModel::shellTemperature() const {
  return groupTemperature(s_.v.leftCols(nv_), params_.vertexMass);
}

double SpheroidModel::coreTemperature() const {
  return groupTemperature(s_.v.rightCols(nc_), params_.mass);
}

Vec3 SpheroidModel::totalMomentum() const {
  return params_.vertexMass * s_.v.leftCols(nv_).rowwise().sum() +
         params_.mass * s_.v.rightCols(nc_).rowwise().sum();
}

int SpheroidModel::countLeakedCore() const {
  return countOutside(s_.x.leftCols(nv_), membrane_->triangles(), s_.x.rightCols(nc_));
}

}  // namespace dpd
