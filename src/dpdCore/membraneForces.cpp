// Set-up of the membrane force terms (reference quantities precomputed once)
// and the summed evaluation. The hot loops are the inline kernels of the
// per-term headers.
#include "membraneForces.h"

#include "simdPack.h"

#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

namespace dpd {

namespace {
[[noreturn]] void fail(const std::string& what) { throw InputError(what); }
}  // namespace

AreaConstraint makeAreaConstraint(double ka, double kd, const std::vector<Triangle>& tri,
                                  const Points& reference, AreaReference ref) {
  if (!(ka >= 0)) fail("area constraint: ka = " + std::to_string(ka) + ", expected >= 0");
  if (!(kd >= 0)) fail("area constraint: kd = " + std::to_string(kd) + ", expected >= 0");
  if (tri.empty()) fail("area constraint: the surface has no triangles");
  AreaConstraint c;
  c.ka = ka;
  c.kd = kd;
  const int nt = static_cast<int>(tri.size());
  c.A0.resize(nt);
  c.invA0.resize(nt);
  double total = 0.0;
  for (int k = 0; k < nt; ++k) {
    const Triangle& t = tri[k];
    const Vec3 xa = reference.col(t[0]);
    const double a =
        0.5 * (reference.col(t[1]) - xa).cross(reference.col(t[2]) - xa).norm();
    if (!(a > 0))
      fail("area constraint: reference triangle " + std::to_string(k) + " has zero area");
    c.A0[k] = a;
    total += a;
  }
  c.A0tot = total;
  if (ref == AreaReference::Mean)
    for (double& a : c.A0) a = total / nt;
  for (int k = 0; k < nt; ++k) c.invA0[k] = 1.0 / c.A0[k];
  return c;
}

VolumeConstraint makeVolumeConstraint(double kv, const std::vector<Triangle>& tri,
                                      const Points& reference) {
  if (!(kv >= 0)) fail("volume constraint: kv = " + std::to_string(kv) + ", expected >= 0");
  TriangleGeometry geo(static_cast<int>(tri.size()));
  computeTriangleGeometry(tri, reference, geo);
  const double v = enclosedVolume(tri, reference, geo);
  if (!(v > 0))
    fail("volume constraint: reference volume is " + std::to_string(v) +
         ", expected > 0 (a closed surface with outward-oriented triangles)");
  return {kv, v};
}

std::vector<CstTriangle> makeCstTriangles(const std::vector<Triangle>& tri,
                                          const Points& reference) {
  std::vector<CstTriangle> out;
  out.reserve(tri.size());
  for (std::size_t k = 0; k < tri.size(); ++k) {
    const Triangle& t = tri[k];
    const Vec3 xa = reference.col(t[0]);
    const Vec3 e1 = reference.col(t[1]) - xa, e2 = reference.col(t[2]) - xa;
    const double g11 = e1.squaredNorm(), g22 = e2.squaredNorm(), g12 = e1.dot(e2);
    const double det = g11 * g22 - g12 * g12;  // (2 A0)^2
    if (!(det > 1e-24 * g11 * g22))
      fail("in-plane law: reference triangle " + std::to_string(k) + " is degenerate");
    const double inv = 1.0 / det;
    out.push_back({t[0], t[1], t[2], g22 * inv, -g12 * inv, g11 * inv, inv,
                   0.5 * std::sqrt(det)});
  }
  return out;
}

NeoHookeanTriangles makeNeoHookeanTriangles(double Gs, const std::vector<Triangle>& tri,
                                            const Points& reference) {
  if (!(Gs > 0)) fail("neo-Hookean law: Gs = " + std::to_string(Gs) + ", expected > 0");
  return {NeoHookeanLaw{Gs}, makeCstTriangles(tri, reference)};
}

SkalakTriangles makeSkalakTriangles(double Gs, double C, const std::vector<Triangle>& tri,
                                    const Points& reference) {
  if (!(Gs > 0)) fail("Skalak law: Gs = " + std::to_string(Gs) + ", expected > 0");
  if (!(C >= 0)) fail("Skalak law: C = " + std::to_string(C) + ", expected >= 0");
  return {SkalakLaw{Gs, C}, makeCstTriangles(tri, reference)};
}

std::vector<BendingHinge> makeBendingHinges(const std::vector<Triangle>& tri,
                                            const MeshTopology& topo) {
  // the triangle that is a cyclic rotation of (a, b, c), searched among a's
  auto find = [&](int a, int b, int c) {
    if (a >= 0 && a < static_cast<int>(topo.vertexTriangles.size()))
      for (int t : topo.vertexTriangles[a])
        for (int r = 0; r < 3; ++r)
          if (tri[t][r] == a && tri[t][(r + 1) % 3] == b && tri[t][(r + 2) % 3] == c) return t;
    fail("bending: no triangle (" + std::to_string(a) + ", " + std::to_string(b) + ", " +
         std::to_string(c) + ") in the mesh for a dihedral; the topology does not belong to "
         "these triangles");
  };
  std::vector<BendingHinge> hinges;
  hinges.reserve(topo.dihedrals.size());
  for (const Dihedral& d : topo.dihedrals)
    hinges.push_back({d.v0, d.v1, d.v2, d.v3, find(d.v0, d.v1, d.v2), find(d.v3, d.v2, d.v1)});
  return hinges;
}

MembraneForceSet::MembraneForceSet(std::vector<Triangle> tri, const MeshTopology& topo,
                                   InPlaneLaw inPlane, BendingParams bending,
                                   AreaConstraint area, VolumeConstraint volume)
    : nv_(static_cast<int>(topo.vertexTriangles.size())),
      tri_(std::move(tri)),
      hinges_(makeBendingHinges(tri_, topo)),
      inPlane_(std::move(inPlane)),
      bending_(bending),
      area_(std::move(area)),
      volume_(volume),
      geo_(static_cast<int>(tri_.size())),
      edges_(topo.edges) {
  if (const auto* springs = std::get_if<WlcPowSprings>(&inPlane_)) {
    const bool anglesMatch = bending_.cos0.empty() || bending_.cos0.size() == hinges_.size();
    if (!anglesMatch || !makeMembraneEdges(*springs, hinges_, fusedEdges_)) fusedEdges_.clear();
    for (std::size_t k = 0; k < fusedEdges_.size(); ++k)
      if (fusedEdges_[k].i != edges_[k].i || fusedEdges_[k].j != edges_[k].j) {
        fusedEdges_.clear();  // springs not on the topology's edges: unfused
        break;
      }
  }
  if ((area_.ka != 0.0 || area_.kd != 0.0) && area_.A0.size() != tri_.size())
    fail("membrane forces: the area constraint has " + std::to_string(area_.A0.size()) +
         " reference areas for " + std::to_string(tri_.size()) + " triangles");
}

namespace {
// The triangle passes in lanes of triangles (simdPack.h: two per step with
// SSE2, the same numbers bitwise as one by one; sums taken in triangle
// order). Vertex a, b, c of the triangle in lane l: t[l][0], t[l][1], t[l][2]
// with t = tri + k (read where used, not copied into index arrays).
template <class T, int V>
DPDCORE_ALWAYS_INLINE simd::V3<T> corner(const double* xp, const Triangle* t) {
  return simd::gather3<T>(xp, [t](int l) { return t[l][V]; });
}

// computeTriangleGeometry (membraneGeometry.h) and enclosedVolume
// (volumeConstraint.h) in one pass: the same operations in the same order.
template <class T>
DPDCORE_ALWAYS_INLINE void geometryBlock(const Triangle* tri, int k, const double* xp,
                                         const simd::V3<T>& o, TriangleGeometry& geo,
                                         double& total, double& volume) {
  using P = simd::Pack<T>;
  const Triangle* t = tri + k;
  const simd::V3<T> xa = corner<T, 0>(xp, t);
  const simd::V3<T> n = simd::cross(corner<T, 1>(xp, t) - xa, corner<T, 2>(xp, t) - xa);
  const T len = simd::sqrt(simd::dot(n, n));
  const T area = P::splat(0.5) * len, inv = P::splat(1.0) / len;
  const T dv = simd::dot(xa - o, n);
  double* np = geo.normal.data();
  for (int l = 0; l < P::W; ++l) {
    np[3 * (k + l)] = P::lane(n.x, l);
    np[3 * (k + l) + 1] = P::lane(n.y, l);
    np[3 * (k + l) + 2] = P::lane(n.z, l);
    geo.area[k + l] = P::lane(area, l);
    geo.invNormLength[k + l] = P::lane(inv, l);
    total += P::lane(len, l);
    volume += P::lane(dv, l);
  }
}
}  // namespace

void MembraneForceSet::measure(const Points& x, double& totalArea, double& volume) {
  const int nt = static_cast<int>(tri_.size());
  double total = 0.0, v = 0.0;
  if (nt > 0) {
    const double* xp = x.data();
    const Triangle* tri = tri_.data();
    const int o = tri[0][0];
    int k = 0;
#if DPDCORE_HAVE_D2
    using P2 = simd::Pack<simd::D2>;
    const simd::V3<simd::D2> o2{P2::splat(xp[3 * o]), P2::splat(xp[3 * o + 1]),
                                P2::splat(xp[3 * o + 2])};
    for (; k + 1 < nt; k += 2) geometryBlock<simd::D2>(tri, k, xp, o2, geo_, total, v);
#endif
    const simd::V3<double> o1{xp[3 * o], xp[3 * o + 1], xp[3 * o + 2]};
    for (; k < nt; ++k) geometryBlock<double>(tri, k, xp, o1, geo_, total, v);
  }
  geo_.totalArea = 0.5 * total;
  totalArea = geo_.totalArea;
  volume = v / 6.0;
}

namespace {
// Area (eq. 13) and volume (eq. 14) forces of triangles k .. k + W - 1.
template <class T>
DPDCORE_ALWAYS_INLINE void areaVolumeBlock(const Triangle* tri, int k, const double* xp,
                                           const TriangleGeometry& geo, const AreaConstraint& p,
                                           double cGlobal, double cVolume, double* fp,
                                           double& local) {
  using P = simd::Pack<T>;
  using V = simd::V3<T>;
  const Triangle* t = tri + k;
  const T dAk = P::gather([&](int l) { return geo.area[k + l]; }) -
                P::gather([&](int l) { return p.A0[k + l]; });
  const T cLocal = P::splat(p.kd) * dAk * P::gather([&](int l) { return p.invA0[k + l]; });
  const T eLocal = cLocal * dAk;
  const V nk = simd::gather3<T>(geo.normal.data(), [k](int l) { return k + l; });
  const V n = (P::splat(-0.5) * (P::splat(cGlobal) + cLocal) *
               P::gather([&](int l) { return geo.invNormLength[k + l]; })) *
              nk;
  const V fv = P::splat(cVolume) * nk;
  const V xa = corner<T, 0>(xp, t), xb = corner<T, 1>(xp, t), xc = corner<T, 2>(xp, t);
  const V fa = simd::cross(n, xc - xb), fb = simd::cross(n, xa - xc);
  const V fA = fa + fv, fB = fb + fv, fC = fv - (fa + fb);
  for (int l = 0; l < P::W; ++l) {
    local += P::lane(eLocal, l);
    simd::addLane(fp, t[l][0], fA, l);
    simd::addLane(fp, t[l][1], fB, l);
    simd::addLane(fp, t[l][2], fC, l);
  }
}

// Area (eq. 13) and volume (eq. 14) forces in one pass over the triangles:
// the same forces as areaConstraintForces + volumeConstraintForces (the
// MembraneForceSet test checks that), with one read-modify-write of each
// vertex force instead of two.
AreaEnergy areaAndVolumeForces(const AreaConstraint& p, const VolumeConstraint& v,
                               const std::vector<Triangle>& tri, const Points& x,
                               const TriangleGeometry& geo, double volume, Points& f) {
  AreaEnergy en;
  const double dA = geo.totalArea - p.A0tot;
  const double cGlobal = p.ka * dA / p.A0tot;
  en.global = 0.5 * p.ka * dA * dA / p.A0tot;
  const double cVolume = -v.kv * (volume - v.V0tot) / (6.0 * v.V0tot);
  const double* xp = x.data();
  double* fp = f.data();
  double local = 0.0;
  const int nt = static_cast<int>(tri.size());
  int k = 0;
#if DPDCORE_HAVE_D2
  for (; k + 1 < nt; k += 2)
    areaVolumeBlock<simd::D2>(tri.data(), k, xp, geo, p, cGlobal, cVolume, fp, local);
#endif
  for (; k < nt; ++k)
    areaVolumeBlock<double>(tri.data(), k, xp, geo, p, cGlobal, cVolume, fp, local);
  en.local = 0.5 * local;
  return en;
}
}  // namespace

EnergyBreakdown MembraneForceSet::compute(const Points& x, Points& f) {
  if (x.cols() != nv_ || f.cols() != nv_)
    fail("membrane forces: positions have " + std::to_string(x.cols()) + " and forces " +
         std::to_string(f.cols()) + " columns, expected the shell's " + std::to_string(nv_) +
         " vertices");
  EnergyBreakdown e;
  e.inPlane = std::visit(
      [&](const auto& law) -> double {
        using T = std::decay_t<decltype(law)>;
        if constexpr (std::is_same_v<T, WlcPowSprings>) {
          return wlcPowForces(law, x, f);
        } else {
          return cstTriangleForces(law.law, law.ref, x, f);
        }
      },
      inPlane_);
  measure(x, e.totalArea, e.enclosedVolume);
  e.bending = bendingForces(bending_, hinges_, x, geo_, f);
  addAreaVolume(x, e, f);
  return e;
}

void MembraneForceSet::addAreaVolume(const Points& x, EnergyBreakdown& e, Points& f) {
  const bool hasArea = area_.ka != 0.0 || area_.kd != 0.0;
  if (hasArea && volume_.kv != 0.0) {
    const AreaEnergy a =
        areaAndVolumeForces(area_, volume_, tri_, x, geo_, e.enclosedVolume, f);
    e.areaGlobal = a.global;
    e.areaLocal = a.local;
    const double dV = e.enclosedVolume - volume_.V0tot;
    e.volume = 0.5 * volume_.kv * dV * dV / volume_.V0tot;
  } else {
    const AreaEnergy a = areaConstraintForces(area_, tri_, x, geo_, f);
    e.areaGlobal = a.global;
    e.areaLocal = a.local;
    e.volume = volumeConstraintForces(volume_, tri_, geo_, e.enclosedVolume, f);
  }
}

EnergyBreakdown MembraneForceSet::computeWithViscosity(const Points& x, const Points& v,
                                                       const MembraneViscosityParams& visc,
                                                       double dt, std::uint64_t seed,
                                                       std::uint64_t step, Points& f) {
  if (x.cols() < nv_ || v.cols() != x.cols() || f.cols() != x.cols())
    fail("membrane forces: positions have " + std::to_string(x.cols()) + ", velocities " +
         std::to_string(v.cols()) + " and forces " + std::to_string(f.cols()) +
         " columns, expected the same number, at least the shell's " + std::to_string(nv_));
  visc.validate();
  if (!(dt > 0.0)) fail("membrane viscosity: dt = " + std::to_string(dt) + " must be > 0");
  EnergyBreakdown e;
  if (!fusesEdgeTerms(visc)) {
    if (x.cols() == nv_) {
      e = compute(x, f);
    } else {  // compute() wants exactly Nv columns
      xScratch_ = x.leftCols(nv_);
      fScratch_.setZero(3, nv_);
      e = compute(xScratch_, fScratch_);
      f.leftCols(nv_) += fScratch_;
    }
    addMembraneViscosity(visc, edges_, x, v, dt, seed, step, f);
    return e;
  }
  measure(x, e.totalArea, e.enclosedVolume);  // reads the triangles' vertices only
  const MembraneEdgeEnergies ee =
      membraneEdgeForces(fusedEdges_, std::get<WlcPowSprings>(inPlane_), bending_, geo_, visc,
                         dt, seed, step, x, v, f);
  e.inPlane = ee.spring;
  e.bending = ee.bending;
  addAreaVolume(x, e, f);
  return e;
}

bool makeMembraneEdges(const WlcPowSprings& springs, const std::vector<BendingHinge>& hinges,
                       std::vector<MembraneEdge>& out) {
  out.clear();
  if (springs.springs.size() != hinges.size()) return false;
  out.reserve(hinges.size());
  for (std::size_t k = 0; k < hinges.size(); ++k) {
    const WlcPowSpring& s = springs.springs[k];
    const BendingHinge& h = hinges[k];
    if (s.i == h.v1 && s.j == h.v2) {
      out.push_back({s.i, s.j, h.v0, h.v3, h.t1, h.t2, s.lmax, s.invLmax, s.kp});
    } else if (s.i == h.v2 && s.j == h.v1) {
      // the same hinge relabelled (v3, v2, v1, v0): triangles swap roles
      out.push_back({s.i, s.j, h.v3, h.v0, h.t2, h.t1, s.lmax, s.invLmax, s.kp});
    } else {
      out.clear();
      return false;
    }
  }
  return true;
}

}  // namespace dpd
