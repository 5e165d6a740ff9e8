#include "parameterPresets.h"

namespace dpd {

SpheroidParameters paperTable1() {
  SpheroidParameters s;  // the defaults are Table 1; spelled out here for the reader
  s.diameter = 286e-6;
  s.numVertices = 1940;
  s.targetArea.reset();    // sphere: pi D0^2
  s.targetVolume.reset();  // sphere: pi D0^3 / 6
  s.temperature = 23.0 + 273.15;
  s.shearModulus = 6.3e-6;
  s.youngModulus.reset();
  s.x0 = 1.0 / 2.2;
  s.m = 2.0;
  s.bendingRigidity = 3.6e-15;
  s.ka = 6.17e-5;
  s.kd = 1.26e-5;
  s.kv = 836.18;
  s.membraneViscosity = 5.1e-2;
  s.gammaCOverGammaT = 1.0 / 3.0;
  s.outerViscosity = 1.2e-3;
  s.innerViscosity = 5.0 * 1.2e-3;
  s.d0Model = 286.07;
  s.youngModel = 400.0;
  s.membraneViscosityModel = 400.0 * 5.1e-2;
  s.particleMass = 1.0;
  s.shellSurfaceDensity = kDefaultShellSurfaceDensity;  // 1 per vertex at 1940 vertices
  s.hasCore = true;
  s.coreCutoff = kDefaultCoreCutoff;
  s.coreNumberDensity = kDefaultCoreNumberDensity;
  s.coreRepulsion = 20.0;
  s.coreGamma = 20.0;
  s.penaltyStrength.reset();
  s.timeStep.reset();
  s.timeStepSafety = 0.2;
  return s;
}

SpheroidParameters healthyRbcFedosov2010() {
  SpheroidParameters s;
  const double mu0 = 6.3e-6;             // N/m
  const double mu0Fedosov = 100.0;       // Fedosov's mu0 in his model units
  const double lengthFedosov = 1e-6;     // assumed L_F (see the header)
  s.diameter = 7.82e-6;
  s.numVertices = 500;
  s.targetArea = 135e-12;
  s.targetVolume = 94e-18;
  s.temperature = 296.0;
  s.shearModulus = mu0;
  s.youngModulus.reset();
  s.x0 = 1.0 / 2.2;
  s.m = 2.0;
  s.bendingRigidity = 2.4e-19;
  s.ka = 4900.0 / mu0Fedosov * mu0;                   // 3.087e-4 N/m
  s.kd = 100.0 / mu0Fedosov * mu0;                    // 6.3e-6 N/m
  s.kv = 5000.0 / mu0Fedosov * mu0 / lengthFedosov;   // 315 Pa
  s.membraneViscosity = 0.022;
  s.gammaCOverGammaT = 1.0 / 3.0;
  s.outerViscosity = 1.2e-3;
  s.innerViscosity = 5.0 * 1.2e-3;
  s.d0Model = 7.82;  // L = 1 um
  // Y^M = 4 K mu0 / (K + mu0) with Fedosov's mu0^M = 100, K^M = 5200: 392.453.
  s.youngModel = 4.0 * 5200.0 * mu0Fedosov / (5200.0 + mu0Fedosov);
  s.membraneViscosityModel = 100.0;
  s.particleMass = 1.0;
  s.shellSurfaceDensity = 500.0 / 135.0;  // Fedosov's unit mass per vertex at Nv = 500
  s.hasCore = false;
  s.penaltyStrength.reset();
  s.timeStep.reset();
  s.timeStepSafety = 0.2;
  return s;
}

}  // namespace dpd
