// Sub-grid lubrication of the film between a shell vertex and a wall: the
// part of the film's shear that a finite-volume mesh cannot resolve.
//
// Description
//     A vertex at distance d from a stationary wall, with velocity v, wall
//     normal n (into the fluid) and membrane area a (a third of its
//     triangles), slides over a Newtonian film of viscosity mu and thickness
//     d. Plane Couette flow in the film puts on it the tangential force
//     -mu a v_t / d, v_t = (I - n n) v. The fluid mesh already carries the
//     membrane's motion to the no-slip wall over the distance dP from the
//     wall face to the centre of its cell (the finite-volume wall shear
//     mu u_P / dP), so only the difference is added:
//
//         gamma = mu a (1/max(d, dMin) - 1/dP)      for d < dP, else 0
//
//     (film(a, d) = mu a/max(d, dMin) is the whole film's friction, for a
//     caller that measures the resolved part instead of assuming it.)
//         F     = -gamma (I - n n) v + sqrt(2 gamma kBT / dt) (I - n n) xi
//
//     xi standard normal per component (counterRng.h, stream
//     rngStream::wallLubrication): <F^R F^R^T> dt = 2 kBT gamma (I - n n),
//     the fluctuation-dissipation theorem for the tangential friction, as
//     the membrane viscosity (membraneViscosity.h) and the DPD pairs have.
//     dMin bounds gamma (gamma <= mu a / dMin) where the contact force lets
//     a vertex closer than the film it normally keeps.
//
//     The subtracted mu a/dP assumes the wall cell moves with the vertex;
//     spheroidWallContact (resolvedPart measured) takes the wall cell's own
//     velocity instead, on the fluid side.
//
//     The correction of a resolved force by its unresolved part is how
//     suspension codes treat near contacts (lattice Boltzmann: Ladd 1997,
//     Nguyen & Ladd 2002, Phys Rev E 66:046708; immersed boundaries:
//     Breugem 2012, J Comput Phys 231:4469, sec. 2.4), there for the
//     normal (squeeze) film between spheres. Here the tangential film is
//     the one that matters: a spheroid squeezed through a constriction
//     slides along the walls. The normal squeeze film (~ mu a v_n R^2/d^3)
//     is left out: the contact force holds d.
//
// Usage (model units)
//     WallLubrication lub{mu, dMin, kBT, dt};
//     double gamma = lub.friction(a, d, dP);  // or lub.film(a, d)
//     lub.addForce(gamma, n, v, xi, f);       // f += F of one vertex
//
//     entry     | description                                  | default
//     viscosity | mu of the film [viscosity]                   | (required)
//     minGap    | dMin [length]                                | (required)
//     kBT       | temperature [energy]; 0 = no thermal noise   | (required)
//     dt        | DPD time step [time]                         | (required)
#ifndef DPDCORE_WALLLUBRICATION_H
#define DPDCORE_WALLLUBRICATION_H

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "types.h"

namespace dpd {

struct WallLubrication {
  double viscosity = 0.0;
  double minGap = 0.0;
  double kBT = 0.0;
  double dt = 0.0;

  // gamma of a vertex of area a at distance d from the wall, dP the
  // distance from the wall face to its cell centre.
  double friction(double area, double d, double dP) const {
    if (d >= dP) return 0.0;
    return film(area, d) - viscosity * area / dP;
  }

  // The whole film's mu a/max(d, dMin), nothing subtracted.
  double film(double area, double d) const {
    return viscosity * area / std::max(d, minGap);
  }

  // The largest gamma for area a (d <= minGap, dP -> infinity).
  double maxFriction(double area) const { return viscosity * area / minGap; }

  // f += -gamma (I - n n) v + sqrt(2 gamma kBT/dt) (I - n n) xi; n a unit
  // vector.
  void addForce(double gamma, const Vec3& n, const Vec3& v, const Vec3& xi,
                Vec3& f) const {
    if (gamma <= 0.0) return;
    const double sigma = kBT > 0.0 ? std::sqrt(2.0 * gamma * kBT / dt) : 0.0;
    const Vec3 vt = v - n.dot(v) * n;
    const Vec3 xit = xi - n.dot(xi) * n;
    f += -gamma * vt + sigma * xit;
  }
};

// a_i: a third of the area of the triangles around each of the vertices
// 0..area.size()-1 (area sized by the caller: no allocation).
void vertexAreas(const std::vector<Triangle>& tri, const Points& x,
                 Eigen::VectorXd& area);

}  // namespace dpd

#endif  // DPDCORE_WALLLUBRICATION_H
