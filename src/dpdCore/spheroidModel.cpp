// The DPD spheroid's set-up (spheroidModel.h): the membrane terms on the
// (prestressed) reference shell, the core filled at random inside it (the
// side test of eq. 6) and relaxed by steepest descent, Maxwell-Boltzmann
// velocities. The step is in spheroidModelStep.cpp, the state and the
// observables in spheroidModelState.cpp.
#include "spheroidModel.h"

#include <cmath>
#include <sstream>

#include "bendingForce.h"
#include "counterRng.h"
#include "meshCheck.h"
#include "neoHookeanTriangle.h"
#include "prestress.h"
#include "shellContainment.h"
#include "skalakTriangle.h"
#include "volumeConstraint.h"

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

}  // namespace dpd
