// The conservative membrane forces of one shell, summed (paper eq. 8):
//     V = V_in-plane + V_bending + V_area + V_volume
// f_i = -dV/dx_i added into f (the paper's eq. 7 lacks the minus sign).
//
// The in-plane law is chosen once at set-up, std::variant of
//   WlcPowSprings        (paper eqs. 9-11, wlcPowSpring.h),
//   NeoHookeanTriangles  (neoHookeanTriangle.h, capsule benchmarks),
//   SkalakTriangles      (skalakTriangle.h, capsule benchmarks);
// compute() dispatches with one std::visit per call, so the per-edge /
// per-triangle loops are monomorphic (no virtual call inside).
// Bending (eq. 12, bendingForce.h), area (eq. 13, areaConstraint.h) and
// volume (eq. 14, volumeConstraint.h) follow; a term with zero coefficient
// is skipped. The geometry pass (triangle normals and areas) runs on every
// call (its normals serve bending, area and volume), and reports the total
// area and enclosed volume. With both constraints on, the area and volume
// forces are added in one fused pass over the triangles (same forces as the
// two kernels; membraneForceSetTest.cpp checks it).
// Scratch arrays are allocated once in the constructor: compute() does not
// allocate. computeWithViscosity() adds the membrane viscosity (eqs. 3-5)
// and, for WLC-POW, evaluates springs, bending and viscosity in one pass
// over the edges (membraneEdgeForces.h); this is what SpheroidModel calls.
// The geometry pass also sums the enclosed volume (measure(): one pass over
// the triangles instead of two), and the passes over triangles run two
// triangles at a time in SSE2 lanes (simdPack.h), bitwise the same numbers.
// Instruction counts of the fused edge pass and of the triangle passes
// (geometry + volume, area + volume forces), by callgrind: bench/README.md.
#ifndef DPDCORE_MEMBRANEFORCES_H
#define DPDCORE_MEMBRANEFORCES_H

#include <variant>

#include "areaConstraint.h"
#include "bendingForce.h"
#include "membraneEdgeForces.h"
#include "membraneGeometry.h"
#include "membraneViscosity.h"
#include "neoHookeanTriangle.h"
#include "skalakTriangle.h"
#include "volumeConstraint.h"
#include "wlcPowSpring.h"

namespace dpd {

using InPlaneLaw = std::variant<WlcPowSprings, NeoHookeanTriangles, SkalakTriangles>;

// Energies by term (model units) and the measured geometry at x.
struct EnergyBreakdown {
  double inPlane = 0.0;     // eq. 9 (or the FE strain energy)
  double bending = 0.0;     // eq. 12
  double areaGlobal = 0.0;  // eq. 13, first term
  double areaLocal = 0.0;   // eq. 13, second term
  double volume = 0.0;      // eq. 14
  double totalArea = 0.0;   // A
  double enclosedVolume = 0.0;  // V
  double total() const { return inPlane + bending + areaGlobal + areaLocal + volume; }
};

// Set-up helpers for the in-plane laws (reference = stress-free shape).
NeoHookeanTriangles makeNeoHookeanTriangles(double Gs, const std::vector<Triangle>& tri,
                                            const Points& reference);
SkalakTriangles makeSkalakTriangles(double Gs, double C, const std::vector<Triangle>& tri,
                                    const Points& reference);

class MembraneForceSet {
 public:
  // tri is copied and the bending hinges built from topo (the set owns
  // what its loops read); the law and constraints come from the make*
  // functions of each term. Throws InputError if the area constraint was
  // made for another number of triangles.
  MembraneForceSet(std::vector<Triangle> tri, const MeshTopology& topo, InPlaneLaw inPlane,
                   BendingParams bending, AreaConstraint area, VolumeConstraint volume);

  // Adds all membrane forces at x (3 x Nv) to f (3 x Nv) and returns the
  // energies. Not const: it writes the preallocated geometry scratch (one
  // set per shell; not to be shared between threads). Throws InputError if
  // x or f has not Nv columns, InstabilityError from the springs (l >= lmax).
  EnergyBreakdown compute(const Points& x, Points& f);

  // compute(x, f) followed by addMembraneViscosity(visc, edges, x, v, dt,
  // seed, step, f) on the edges of the topology (membraneViscosity.h): the
  // conservative forces plus the membrane viscosity and its random force.
  // x, v, f may have more than Nv columns (the first Nv are the shell; the
  // rest is not touched), so a caller with more particles needs no copies.
  // For the WLC-POW law with uniform noise the spring, bending and
  // viscosity terms of each edge are evaluated in one pass
  // (membraneEdgeForces.h): the same forces to round-off. Throws as
  // compute() and addMembraneViscosity do.
  EnergyBreakdown computeWithViscosity(const Points& x, const Points& v,
                                       const MembraneViscosityParams& visc, double dt,
                                       std::uint64_t seed, std::uint64_t step, Points& f);
  // True if computeWithViscosity takes the fused edge pass.
  bool fusesEdgeTerms(const MembraneViscosityParams& visc) const {
    return !fusedEdges_.empty() && !visc.gaussianNoise;
  }

  // Total area and enclosed volume at x, without forces.
  void measure(const Points& x, double& totalArea, double& volume);

  const InPlaneLaw& inPlane() const { return inPlane_; }
  const BendingParams& bending() const { return bending_; }
  const AreaConstraint& area() const { return area_; }
  const VolumeConstraint& volume() const { return volume_; }
  const std::vector<Triangle>& triangles() const { return tri_; }
  const std::vector<BendingHinge>& hinges() const { return hinges_; }
  // Triangle normals and areas at the x of the last compute() / measure().
  const TriangleGeometry& geometry() const { return geo_; }

 private:
  int nv_;
  std::vector<Triangle> tri_;
  std::vector<BendingHinge> hinges_;
  InPlaneLaw inPlane_;
  BendingParams bending_;
  AreaConstraint area_;
  VolumeConstraint volume_;
  TriangleGeometry geo_;  // scratch, sized once
  std::vector<Edge> edges_;                // the topology's edges (viscosity)
  std::vector<MembraneEdge> fusedEdges_;   // WLC-POW only, else empty
  Points xScratch_, fScratch_;             // shell copies, unfused path only

  // The area and volume forces and energies into e (geometry pass done).
  void addAreaVolume(const Points& x, EnergyBreakdown& e, Points& f);
};

}  // namespace dpd

#endif
