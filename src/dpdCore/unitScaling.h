// UnitScaling: the one place of spheroidFoam that converts between physical
// SI values and the model units used inside the DPD core (paper sec. 2.6,
// eqs. 15-18; Fedosov, Caswell & Karniadakis 2010, Biophys. J. 98:2215,
// section "Scaling of model and physical units").
//
// Interpretation of the paper's eqs. 15-18 (superscript P = physical SI,
// M = model value of the same quantity):
//   length unit   L   = D0^P / D0^M                                   (eq. 15)
//                       (Table 1: D0^M = 286.07, so L = 0.99976 um)
//   energy unit   E   = (Y^P / Y^M) L^2                               (eq. 16)
//                       i.e. (kBT)^M = (kBT)^P / E; Y is the membrane's
//                       (2D) Young modulus in N/m, Y^M = 400 in Table 1
//   force unit    F   = E / L = Y^P L / Y^M                           (eq. 17)
//   time unit     tau = L eta_m^P Y^M / (eta_m^M Y^P)                 (eq. 18)
//                       with the exponent alpha = 1, the only dimensionally
//                       consistent choice when eta_m is in Pa s and Y in N/m
//                       (m * Pa s / (N/m) = s). eta_m^M, the membrane
//                       viscosity's model value, is a free model parameter.
//   mass unit     M   = F tau^2 / L (Newton's law in model units).
// The paper's eq. 16 prints (kBT)^M = (Y^P/Y^M)(D0^P/D0^M)^2 (kBT)^P: read
// as an equation between values of kBT it is upside down; read as Fedosov
// does (the model energy unit expressed in J) it is E, and eq. 17 is F.
// Table 1's "(k_B)^M = (Y/Y0^M)(D0/D0^M)^2" and "N^M = (k_B)^M / r^M" are E
// and F in that sense.
// Every other unit follows from L, E, tau (see Quantity).
//
// Fedosov's convention, kept here: eta_m is quoted in Pa s and is equated, in
// model units, to sqrt(3) gammaT + sqrt(3) gammaC / 4 (eq. 4), a sum of
// friction coefficients (units F tau / L). The dimensionally correct 2D
// (surface) membrane viscosity in N s/m implied by a run is therefore
// eta_m^M * unit(Friction) = eta_m^P * L; it depends on the choice of D0^M.
//
// The masses are model parameters (spheroidParameters.h: the shell's surface
// density rho_s, so that its inertia does not depend on the number of
// vertices, and the core particle mass): the spheroid's inertia is
// artificial, and should stay small next to its viscous relaxation
// (derivedProperties prints m_v/gammaT against eta_m^M D0^M / Y^M).
//
// Usage
//     UnitScaling u = UnitScaling::fromMembrane(286e-6, 286.07, Y, 400, 5.1e-2, 20.4);
//     double fModel = u.forceToModel(2000e-12);      // 2000 pN
//     double tPhys  = u.timeToSI(100.0);             // seconds
//     std::cout << u.summary();
#ifndef DPDCORE_UNITSCALING_H
#define DPDCORE_UNITSCALING_H

#include <string>

namespace dpd {

// Boltzmann constant [J/K] (exact, SI 2019). Table 1 rounds it to 1.38e-23.
constexpr double kBoltzmann = 1.380649e-23;

// Physical quantities the core exchanges with the outside, with the SI unit
// of each and how one model unit of it is built from L, E, tau.
enum class Quantity {
  Length,           // m          L
  Area,             // m^2        L^2
  Volume,           // m^3        L^3
  Time,             // s          tau
  Mass,             // kg         E tau^2 / L^2
  Force,            // N          E / L
  Energy,           // J          E  (also kBT)
  Velocity,         // m/s        L / tau
  Viscosity,        // Pa s       E tau / L^3         (3D, eta_m as in the paper)
  Friction,         // N s/m      E tau / L^2         (gamma; 2D viscosity)
  Pressure,         // Pa         E / L^3             (also kv, a bulk modulus)
  Modulus,          // N/m        E / L^2             (mu0, Y, K, ka, kd; stiffness)
  BendingRigidity,  // J          E                   (kc, kb)
  NumberDensity     // 1/m^3      1 / L^3
};

// SI unit symbol of a quantity ("m", "Pa s", ...).
const char* siUnitName(Quantity q);

class UnitScaling {
 public:
  // Identity: one model unit = one SI unit (for tests, or a core run in SI).
  UnitScaling() = default;

  // From the three base units: L [m], E [J], tau [s]; all > 0 (InputError).
  UnitScaling(double lengthUnit, double energyUnit, double timeUnit);

  // Paper eqs. 15-18 (see above). d0Physical [m], youngPhysical [N/m],
  // etaPhysical [Pa s]; d0Model, youngModel, etaModel are model values.
  // All > 0, InputError naming the offending argument otherwise.
  static UnitScaling fromMembrane(double d0Physical, double d0Model, double youngPhysical,
                                  double youngModel, double etaPhysical, double etaModel);

  // SI value of one model unit of q.
  double unit(Quantity q) const;
  double toSI(Quantity q, double modelValue) const { return modelValue * unit(q); }
  double toModel(Quantity q, double siValue) const { return siValue / unit(q); }

  // Base units.
  double length() const { return length_; }  // L [m]
  double energy() const { return energy_; }  // E [J]
  double time() const { return time_; }      // tau [s]
  double force() const { return energy_ / length_; }            // F [N]
  double mass() const { return unit(Quantity::Mass); }         // M [kg]

  // kBT of a temperature [K] in model energy units.
  double thermalEnergyToModel(double temperatureK) const {
    return kBoltzmann * temperatureK / energy_;
  }

  // Named conversions (model <-> SI), for readable call sites.
  double lengthToSI(double x) const { return toSI(Quantity::Length, x); }
  double lengthToModel(double x) const { return toModel(Quantity::Length, x); }
  double timeToSI(double x) const { return toSI(Quantity::Time, x); }
  double timeToModel(double x) const { return toModel(Quantity::Time, x); }
  double forceToSI(double x) const { return toSI(Quantity::Force, x); }
  double forceToModel(double x) const { return toModel(Quantity::Force, x); }
  double energyToSI(double x) const { return toSI(Quantity::Energy, x); }
  double energyToModel(double x) const { return toModel(Quantity::Energy, x); }
  double velocityToSI(double x) const { return toSI(Quantity::Velocity, x); }
  double velocityToModel(double x) const { return toModel(Quantity::Velocity, x); }
  double viscosityToSI(double x) const { return toSI(Quantity::Viscosity, x); }
  double viscosityToModel(double x) const { return toModel(Quantity::Viscosity, x); }
  double frictionToSI(double x) const { return toSI(Quantity::Friction, x); }
  double frictionToModel(double x) const { return toModel(Quantity::Friction, x); }
  double pressureToSI(double x) const { return toSI(Quantity::Pressure, x); }
  double pressureToModel(double x) const { return toModel(Quantity::Pressure, x); }
  double modulusToSI(double x) const { return toSI(Quantity::Modulus, x); }
  double modulusToModel(double x) const { return toModel(Quantity::Modulus, x); }
  double bendingRigidityToSI(double x) const { return toSI(Quantity::BendingRigidity, x); }
  double bendingRigidityToModel(double x) const {
    return toModel(Quantity::BendingRigidity, x);
  }
  double numberDensityToSI(double x) const { return toSI(Quantity::NumberDensity, x); }
  double numberDensityToModel(double x) const { return toModel(Quantity::NumberDensity, x); }
  double massToSI(double x) const { return toSI(Quantity::Mass, x); }
  double massToModel(double x) const { return toModel(Quantity::Mass, x); }

  // Multi-line table: one model unit of every Quantity in SI.
  std::string summary() const;

 private:
  double length_ = 1.0;  // L [m]
  double energy_ = 1.0;  // E [J]
  double time_ = 1.0;    // tau [s]
};

}  // namespace dpd

#endif
