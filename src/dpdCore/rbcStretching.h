// Optical-tweezers stretching of a red blood cell (Mills, Qie, Dao, Lim &
// Suresh 2004, Mech. Chem. Biosyst. 1:169; simulated as in Fedosov, Caswell
// & Karniadakis 2010, Biophys. J. 98:2215, "Mechanical properties: RBC
// stretching"): a reusable driver and the reader of the measured data.
//
// Description
//     The cell (a SpheroidModel without core: the membrane of
//     membraneForces.h, its viscosity and thermal noise) is pulled by two
//     equal and opposite total forces F along `axis`, each shared equally by
//     a fixed material patch (patchLoad.h, stretchLoad): the fraction
//     `contactFraction` of the vertices farthest along +axis and -axis on
//     the REFERENCE shape, the same vertices for every force (the beads stay
//     glued to the same membrane). For each force of the list, in the order
//     given, the run continues from the state of the previous force:
//       1. relaxSteps steps to reach the new steady state,
//       2. averageSteps steps during which, every sampleEvery steps,
//            D_A = max_i (x_i . a) - min_i (x_i . a)     (axial diameter)
//            D_T = max_i (x_i . t) - min_i (x_i . t)     (transverse diameter)
//          are sampled, a = axis, t = transverse (unit vectors; t is the
//          in-plane direction perpendicular to a, Fedosov's definition of
//          D_T as the extent across the stretch in the plane of the disc);
//     and returns their means and standard deviations. The extents are
//     translation invariant, so the (zero-mean) thermal drift of the cell
//     does not enter. The thickness D_N along n = a x t, the area and the
//     volume are returned for diagnosis.
//
//     The steady state does not depend on the membrane viscosity or on the
//     particle mass: the stationary distribution of the thermostatted
//     membrane is the Boltzmann distribution of its energy (membrane terms
//     + load) at kBT. They only set how many steps it takes to get there.
//
// Conventions
//     Everything in model units (unitScaling.h): forces in model force
//     units (params.units.forceToModel(F in N)), lengths in model lengths.
//     A force F = 0 means no load.
//
// Usage
//     SpheroidParameters in = healthyRbcFedosov2010();
//     TriMesh mesh = makeEvansFung(in.numVertices, in.d0Model);
//     ModelParameters p = deriveModelParameters(in, referenceShape(mesh));
//     RbcStretchingOptions o;   // axis x, transverse y, 2 %, 4000 + 2000 steps
//     std::vector<RbcStretchingPoint> r =
//         runRbcStretching(p, mesh, {0.0, p.units.forceToModel(100e-12)}, o);
//
// SourceFiles
//     rbcStretching.cpp
#ifndef DPDCORE_RBCSTRETCHING_H
#define DPDCORE_RBCSTRETCHING_H

#include <functional>
#include <string>
#include <vector>

#include "spheroidModel.h"

namespace dpd {

struct RbcStretchingOptions {
  Vec3 axis = Vec3::UnitX();        // stretch direction (in the disc plane)
  Vec3 transverse = Vec3::UnitY();  // in-plane direction perpendicular to axis
  double contactFraction = 0.02;    // fraction of the vertices at EACH end, (0, 0.5]
  // Steps per force. The defaults suit healthyRbcFedosov2010 (dt = 6.8e-4;
  // D_A's relaxation time: validation/rbcStretching/README.md): 2.7 model
  // times to relax, 1.4 to average.
  long relaxSteps = 4000;           // before averaging (>= 0)
  long averageSteps = 2000;         // averaging window (>= sampleEvery)
  int sampleEvery = 50;             // steps between samples (>= 1)
  // Law, rest lengths, seed, ... Default: as SpheroidModelOptions, except
  // the spontaneous angles, one per hinge from the Evans-Fung reference
  // shape (SpontaneousAngle::ReferenceShape): the reference cell is then
  // stress-free in bending as it is for the springs. With Fedosov's
  // theta0(Nv) of a sphere the unloaded biconcave mesh is not in bending
  // equilibrium: it flattens and widens, which lifts D_T above the Mills
  // band at several forces (validation/rbcStretching/README.md).
  SpheroidModelOptions model = [] {
    SpheroidModelOptions m;
    m.spontaneousAngle = SpontaneousAngle::ReferenceShape;
    return m;
  }();
};

// Steady-state shape at one force (model units).
struct RbcStretchingPoint {
  double force = 0;                    // total force on each patch
  double axial = 0, axialSd = 0;       // D_A: mean and standard deviation of the samples
  double transverse = 0, transverseSd = 0;  // D_T
  double thickness = 0;                // mean extent along axis x transverse
  double areaRatio = 0, volumeRatio = 0;    // mean A / A0tot and V / V0tot
  int samples = 0;
  double time = 0;                     // model time at the end of the window
};

// Runs the protocol above for the forces in order. params.hasCore must be
// false (a red cell has no core particles) and mesh must be the reference
// shape the parameters were derived from (same vertex count). onPoint, if
// set, is called after each force (progress output). Throws InputError for
// inconsistent options (naming them), InstabilityError from the model.
std::vector<RbcStretchingPoint> runRbcStretching(
    const ModelParameters& params, const TriMesh& mesh, const std::vector<double>& forces,
    const RbcStretchingOptions& options,
    const std::function<void(const RbcStretchingPoint&)>& onPoint = {});

// One row of reference-data/mills2004-rbc-stretching.dat (SI-ish units as
// in the file: F in pN, diameters in um). The file's column order is
// F, D_T mean, D_A mean, D_T low, D_T high, D_A low, D_A high.
struct MillsStretchingRow {
  double forcePN = 0;
  double transverseMean = 0, axialMean = 0;
  double transverseLow = 0, transverseHigh = 0;
  double axialLow = 0, axialHigh = 0;
};

// Reads the file ('#' comment lines, 7 numbers a row). Throws InputError if
// it cannot be opened, a row is malformed or low > high.
std::vector<MillsStretchingRow> readMillsStretchingData(const std::string& path);

}  // namespace dpd

#endif
