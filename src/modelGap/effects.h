// The catalogue of candidate effects: each a named, self-contained change
// to the compression model (compressionModel.h) with one or two free
// parameters, their bounds and units, and the signature it is
// expected to leave in the camera data (issue 7, "Inputs").
//
// An effect TYPE is one of the physical terms below (selected by name, the
// list printed on an unknown name, as OpenFOAM's run-time selection does);
// a catalogue ENTRY is a type with its own name, bounds and nominal value
// (the strength at which its expected signature is computed), e.g. in
// system/modelGapDict:
//   membraneViscosity { type membraneViscosity; factor (1 0.2 20); nominal (5); }
// with (default lower upper) per parameter. The default is the value that
// leaves the model unchanged (factor 1, or 0 for an added term), and it
// must lie inside the bounds (std::invalid_argument otherwise: a fit could
// then never return to the model as it was).
//
//   type                | parameter | unit   | what it changes
//   membraneViscosity   | factor    | -      | eta_m x factor (eqs. 3-4)
//   bendingRigidity     | factor    | -      | kc x factor (eq. 12)
//   coreCompressibility | kvFactor  | -      | kv x kvFactor (eq. 14): volume loss under load
//   prestress           | tension   | N/m    | uniform shell tension T0 (rest-length deficit)
//   wallFriction        | zeta      | Pa s/m | viscous friction of the walls on the contact spots
//   adhesion            | stress    | Pa     | contact spots stick to the walls at release
//   interiorViscosity   | factor    | -      | the core's DPD friction gamma x factor (needs a core)
//   fluidForces         | (none)    |        | the flow case (spheroidFoam) instead of the
//                       |           |        | prescribed load: evaluated by running that case
//
// Calibration parameters (issue 7, step 3) use the same form; the only
// existing parameter of the compression model calibrated by default is
//   shearModulus        | factor    | -      | mu0 x factor
#ifndef MODELGAP_EFFECTS_H
#define MODELGAP_EFFECTS_H

#include <functional>
#include <string>
#include <vector>

#include "compressionModel.h"

namespace modelGap {

struct FreeParameter {
  std::string name;       // e.g. "membraneViscosity.factor"
  std::string unit;
  double initial = 0;     // the model's own value (effect off)
  double lower = 0, upper = 0;
  double nominal = 0;     // strength of the expected signature
  bool logScale = false;  // fitted in log(value)
  std::function<void(ModelVariant&, double)> set;

  // Fit coordinate in [0, 1] <-> value
  double toUnit(double value) const;
  double fromUnit(double u) const;
  void validate() const;  // bounds contain initial and nominal, lower < upper
};

struct Effect {
  std::string name;        // the catalogue entry
  std::string type;        // one of effectTypes()
  std::string description;
  std::string signature;   // the expected signature, in words
  std::vector<FreeParameter> parameters;
  bool needsCore = false;
  // fluidForces: the case to run and the command that runs it
  std::string caseDir, command;
};

// Type names, their default parameter, bounds, nominal value, description
// and signature.
std::vector<std::string> effectTypes();
// The effect of a type with its default bounds; std::invalid_argument
// (listing the valid types) for an unknown type.
Effect makeEffect(const std::string& type, const std::string& name);
// The calibration parameter of an existing model entry ("shearModulus",
// "membraneViscosity", "bendingRigidity", "kv"); std::invalid_argument
// otherwise.
FreeParameter makeCalibration(const std::string& entry);

// The default catalogue: one entry of every type, named after it.
std::vector<Effect> defaultCatalogue();

// A lower bound is a physical limit (no negative friction), and so is an
// upper bound that is the model's own value (kvFactor 1); any other upper
// bound is the catalogue's guess of the effect's range. Doubles the upper bound
// of each params[k], k >= first, that `values` lie on (unit coordinate
// within 1e-3 of 1) and that is not its default; returns one line per
// widened bound ("<name> <old> -> <new>"), none if the fit is inside.
std::vector<std::string> widenUpperBoundsAt(std::vector<FreeParameter>& params, size_t first,
                                            const std::vector<double>& values);

}  // namespace modelGap

#endif
