// The DPD spheroid's state (spheroidModel.h): the finiteness check after
// each step, the restart from a saved state, and the observables (the shell
// mesh, kinetic temperatures, momentum, core particles outside the shell).
#include "spheroidModel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "shellContainment.h"

namespace dpd {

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
