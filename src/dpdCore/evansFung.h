// Biconcave red-blood-cell surface of Evans & Fung 1972 (Microvasc. Res.
// 4:335), as used for the RBC validation of the membrane model (Fedosov,
// Caswell & Karniadakis 2010, Biophys. J. 98:2215):
//     z = +- D0 sqrt(1 - 4 r) (a0 + a1 r + a2 r^2),   r = (x^2 + y^2) / D0^2,
// D0 = 7.82 um, a0 = 0.0518, a1 = 2.0026, a2 = -4.491. The exact surface has
// area 134.09 um^2 and volume 94.10 um^3 (the usual "135 um^2, 94 um^3");
// geometryTest.cpp prints and checks those of the mesh. The variant with
// D0/2 in front of sqrt(1 - 4r) has half that volume: it is not the
// Evans-Fung cell.
//
// Mesh: the unit sphere u is mapped onto the surface by
//     X(u) = (D0/2 u_x, D0/2 u_y, D0 u_z (a0 + a1 r + a2 r^2)),
// r = (u_x^2 + u_y^2)/4, so sqrt(1 - 4r) = |u_z| and X(u) lies exactly on
// the surface; the vertices are then spread evenly over it (makeMappedSphere:
// repulsion, Delaunay flips, spring sweeps, all staying on the surface).
#ifndef DPDCORE_EVANSFUNG_H
#define DPDCORE_EVANSFUNG_H

#include "sphereMesh.h"

namespace dpd {

struct EvansFungShape {
  double D0 = 7.82;  // cell diameter [um in the default model units]
  double a0 = 0.0518, a1 = 2.0026, a2 = -4.491;
};

// The map X(u) above. Throws InputError unless D0 > 0 and the half
// thickness a0 + a1 r + a2 r^2 is positive for 0 <= r <= 1/4.
class EvansFungMap : public SphereMap {
 public:
  explicit EvansFungMap(const EvansFungShape& shape);
  Vec3 map(const Vec3& u) const override;
  Eigen::Matrix3d jacobian(const Vec3& u) const override;

  // Half thickness z >= 0 of the surface at cylindrical radius rho <= D0/2.
  double halfThickness(double rho) const;

 private:
  EvansFungShape s_;
};

// Closed, outward-oriented Evans-Fung mesh centred at the origin, axis z.
// numVertices >= 12, D0 > 0.
TriMesh makeEvansFung(int numVertices, double D0 = 7.82, int relaxSweeps = kDefaultRelaxSweeps,
                      int repulsionSteps = kDefaultRepulsionSteps);

}  // namespace dpd

#endif
