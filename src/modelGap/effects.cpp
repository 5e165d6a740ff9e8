#include "effects.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace modelGap {

double FreeParameter::toUnit(double value) const {
  if (logScale) return std::log(value / lower) / std::log(upper / lower);
  return (value - lower) / (upper - lower);
}

double FreeParameter::fromUnit(double u) const {
  if (logScale) return lower * std::pow(upper / lower, u);
  return lower + u * (upper - lower);
}

void FreeParameter::validate() const {
  std::ostringstream m;
  if (!(lower < upper) || !std::isfinite(lower) || !std::isfinite(upper))
    m << "parameter " << name << ": bounds (" << lower << " " << upper << ") need lower < upper";
  else if (logScale && !(lower > 0))
    m << "parameter " << name << ": a log-scale parameter needs lower > 0, got " << lower;
  else if (!(initial >= lower && initial <= upper))
    m << "parameter " << name << ": bounds (" << lower << " " << upper
      << ") exclude its default " << initial << " (the model as it is)";
  else if (!(nominal >= lower && nominal <= upper))
    m << "parameter " << name << ": bounds (" << lower << " " << upper
      << ") exclude its nominal value " << nominal;
  if (!m.str().empty()) throw std::invalid_argument(m.str());
}

namespace {

FreeParameter param(const std::string& name, const std::string& unit, double initial, double lo,
                    double hi, double nominal, bool logScale,
                    std::function<void(ModelVariant&, double)> set) {
  FreeParameter p;
  p.name = name, p.unit = unit, p.initial = initial, p.lower = lo, p.upper = hi;
  p.nominal = nominal, p.logScale = logScale, p.set = std::move(set);
  return p;
}

using Setter = void (*)(ModelVariant&, double);

// The catalogue: one row per effect type, with what it changes, its
// signature in the data and its parameters (named <effect name>.<suffix>)
struct EffectKind {
  const char* type;
  const char* description;
  const char* signature;
  bool needsCore;
  std::vector<FreeParameter> (*parameters)(const std::string& prefix);
};

const std::vector<EffectKind>& effectKinds() {
  static const std::vector<EffectKind> kinds = {
      {"membraneViscosity", "membrane viscosity eta_m x factor (eqs. 3-4)",
       "timing: slower loading and recovery, a lag growing with the strain rate; "
       "no change of the held strain",
       false,
       [](const std::string& n) {
         return std::vector<FreeParameter>{
             param(n + "factor", "-", 1, 0.3, 10, 4, true,
                   Setter([](ModelVariant& v, double x) { v.membraneViscosityFactor = x; }))};
       }},
      {"bendingRigidity", "bending rigidity kc x factor (eq. 12)",
       "shape: the flattened contact spots round off, strain moves from the "
       "sides to the contact points (front against side points)",
       false,
       [](const std::string& n) {
         return std::vector<FreeParameter>{
             param(n + "factor", "-", 1, 0.1, 30, 10, true,
                   Setter([](ModelVariant& v, double x) { v.bendingFactor = x; }))};
       }},
      {"coreCompressibility", "core compressibility: volume modulus kv x kvFactor (eq. 14)",
       "volume loss under load: smaller outline strain and projected area "
       "while held, recovering at release",
       false,
       [](const std::string& n) {
         return std::vector<FreeParameter>{
             param(n + "kvFactor", "-", 1, 0.003, 1, 0.02, true,
                   Setter([](ModelVariant& v, double x) { v.kvFactor = x; }))};
       }},
      {"prestress", "prestress of the shell: uniform tension T0 (springs shorter at rest)",
       "a stiffer response to the area-changing part of the load (less strain "
       "while held, most at the contact points); a slight shrink before the load",
       false,
       [](const std::string& n) {
         return std::vector<FreeParameter>{
             param(n + "tension", "N/m", 0, 0, 5e-6, 1.5e-6, false,
                   Setter([](ModelVariant& v, double x) { v.surfaceTension = x; }))};
       }},
      {"wallFriction", "wall contact with friction: viscous friction on the contact spots",
       "contact points lag behind the side points while loading and releasing "
       "(asymmetry between loading and release)",
       false,
       [](const std::string& n) {
         return std::vector<FreeParameter>{
             param(n + "zeta", "Pa s/m", 0, 0, 8000, 3000, false,
                   Setter([](ModelVariant& v, double x) { v.wallFriction = x; }))};
       }},
      {"adhesion", "adhesion to the walls: contact spots stick at release",
       "residual strain after the release (after exit), at the contact points",
       false,
       [](const std::string& n) {
         return std::vector<FreeParameter>{
             param(n + "stress", "Pa", 0, 0, 300, 60, false,
                   Setter([](ModelVariant& v, double x) { v.adhesion = x; }))};
       }},
      {"interiorViscosity", "interior viscosity contrast: the core's DPD friction gamma x factor",
       "timing: a slower, more damped response of the whole spheroid",
       true,
       [](const std::string& n) {
         return std::vector<FreeParameter>{
             param(n + "factor", "-", 1, 0.2, 50, 10, true,
                   Setter([](ModelVariant& v, double x) { v.coreGammaFactor = x; }))};
       }},
      {"fluidForces", "fluid forces: the flow case (spheroidFoam) instead of the prescribed load",
       "position dependence: strain follows the passage (entry, inside, exit), "
       "asymmetry between entry and exit, front against rear points",
       false,
       [](const std::string&) { return std::vector<FreeParameter>{}; }},
  };
  return kinds;
}

// Recalibration of an existing parameter: entry, its factor's bounds, setter
struct CalibrationKind {
  const char* entry;
  double lower, upper;
  Setter set;
};

const std::vector<CalibrationKind>& calibrationKinds() {
  static const std::vector<CalibrationKind> kinds = {
      {"shearModulus", 0.33, 3, [](ModelVariant& v, double x) { v.shearModulusFactor = x; }},
      {"membraneViscosity", 0.2, 5,
       [](ModelVariant& v, double x) { v.membraneViscosityFactor = x; }},
      {"bendingRigidity", 0.1, 10, [](ModelVariant& v, double x) { v.bendingFactor = x; }},
      {"kv", 0.1, 10, [](ModelVariant& v, double x) { v.kvFactor = x; }},
  };
  return kinds;
}

}  // namespace

std::vector<std::string> effectTypes() {
  std::vector<std::string> t;
  for (const EffectKind& k : effectKinds()) t.push_back(k.type);
  return t;
}

Effect makeEffect(const std::string& type, const std::string& name) {
  for (const EffectKind& k : effectKinds()) {
    if (type != k.type) continue;
    Effect e;
    e.name = name;
    e.type = type;
    e.description = k.description;
    e.signature = k.signature;
    e.needsCore = k.needsCore;
    e.parameters = k.parameters(name + ".");
    for (const FreeParameter& p : e.parameters) p.validate();
    return e;
  }
  std::string list;
  for (const std::string& t : effectTypes()) list += (list.empty() ? "" : " ") + t;
  throw std::invalid_argument("unknown effect type '" + type + "'; valid types: " + list);
}

FreeParameter makeCalibration(const std::string& entry) {
  std::string list;
  for (const CalibrationKind& k : calibrationKinds()) {
    if (entry == k.entry) return param("calibration." + entry, "x", 1, k.lower, k.upper, 1, true, k.set);
    list += (list.empty() ? "" : " ") + std::string(k.entry);
  }
  throw std::invalid_argument("unknown calibration entry '" + entry + "'; valid: " + list);
}

std::vector<Effect> defaultCatalogue() {
  std::vector<Effect> c;
  for (const std::string& t : effectTypes()) c.push_back(makeEffect(t, t));
  return c;
}

std::vector<std::string> widenUpperBoundsAt(std::vector<FreeParameter>& params, size_t first,
                                            const std::vector<double>& values) {
  std::vector<std::string> widened;
  for (size_t k = first; k < params.size() && k < values.size(); ++k) {
    FreeParameter& p = params[k];
    if (!(p.upper > p.initial) || !(p.toUnit(values[k]) >= 1 - 1e-3)) continue;
    std::ostringstream m;
    m << p.name << " " << p.upper << " -> " << 2 * p.upper;
    p.upper *= 2;
    widened.push_back(m.str());
  }
  return widened;
}

}  // namespace modelGap
