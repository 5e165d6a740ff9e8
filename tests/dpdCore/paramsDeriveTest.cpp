// Tests of deriveModelParameters, the derived-properties table and the
// presets (spheroidParameters.h, derivedProperties.h, parameterPresets.h):
// each derived number against its formula computed here independently,
// the mu0 round trip through the WLC-POW parameters (relative 1e-12), and
// the Table 1 numbers fixed by formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "derivedProperties.h"
#include "parameterPresets.h"
#include "sphereMesh.h"
#include "wlcPowSpring.h"

namespace {

using namespace dpd;

const double kPi = std::acos(-1.0);
const double kSqrt3 = std::sqrt(3.0);

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// mu0 recomputed from p, lmax, kp with Fedosov's formula (wlcPowSpring.h).
double recomputedMu0(const ModelParameters& p) {
  return wlcPowShearModulus(p.kBT, p.p, p.lmax, p.x0, p.kp, p.m, p.l0);
}

TEST(ParamsDerive, Table1NumbersFixedByFormulas) {
  const ModelParameters p = deriveModelParameters(paperTable1());
  std::cout << derivedPropertiesTable(p);

  // Units: L = D0 / D0^M ~ 1 um; Y^P from K = 2 mu0 + ka + kd.
  EXPECT_DOUBLE_EQ(p.units.length(), 286e-6 / 286.07);
  EXPECT_GT(p.units.length(), 0.999e-6);
  EXPECT_LT(p.units.length(), 1.0e-6);
  const double K = 2 * 6.3e-6 + 6.17e-5 + 1.26e-5;
  const double Y = 4 * K * 6.3e-6 / (K + 6.3e-6);
  EXPECT_LT(rel(p.units.modulusToSI(p.youngModulus), Y), 1e-12);
  EXPECT_LT(rel(p.youngModulus, 400.0), 1e-12);  // Y^M as chosen
  EXPECT_LT(rel(p.kBT, kBoltzmann * 296.15 / p.units.energy()), 1e-12);

  // Mesh counts: Nt = 2 Nv - 4 = 3876, Ns = 3 Nt / 2.
  EXPECT_EQ(p.numVertices, 1940);
  EXPECT_EQ(p.numTriangles, 3876);
  EXPECT_EQ(p.numEdges, 5814);

  // Geometry of Table 1: A0 = pi D0^2 / Nt, L_eff = sqrt(4 A0 / sqrt3) = 12.37 um.
  const double A0 = kPi * 286e-6 * 286e-6 / 3876;
  const double Leff = std::sqrt(4 * A0 / kSqrt3);
  EXPECT_LT(rel(p.units.lengthToSI(p.l0), Leff), 1e-12);
  EXPECT_NEAR(Leff, 12.37e-6, 0.01e-6);
  EXPECT_LT(rel(p.lmax, 2.2 * p.l0), 1e-12);
  EXPECT_LT(rel(p.units.toSI(Quantity::Volume, p.volumeTotal), kPi * std::pow(286e-6, 3) / 6),
            1e-12);

  // theta0(1940) = acos((sqrt3 (Nv-2) - 5 pi) / (sqrt3 (Nv-2) - 3 pi)) = 0.0613 rad.
  const double s = kSqrt3 * 1938;
  EXPECT_DOUBLE_EQ(p.theta0, std::acos((s - 5 * kPi) / (s - 3 * kPi)));
  EXPECT_NEAR(p.theta0, 0.06128, 1e-5);
  // kb = 2 kc / sqrt3 = 4.157e-15 J.
  EXPECT_LT(rel(p.units.bendingRigidityToSI(p.kb), 2 * 3.6e-15 / kSqrt3), 1e-12);

  // kp makes the spring force-free at l0: dU_WLC/dl = kp / l0^m.
  const double x0 = 1 / 2.2;
  const double fWlc = p.kBT / p.p * (0.25 / ((1 - x0) * (1 - x0)) - 0.25 + x0);
  EXPECT_LT(rel(p.kp / std::pow(p.l0, p.m), fWlc), 1e-12);
  // Linear spring stiffness of a force-free WLC-POW spring: 4 mu0 / sqrt3.
  EXPECT_LT(rel(wlcPowStiffness(p.kBT, p.p, p.lmax, p.kp, p.m, p.l0),
                4 * p.shearModulus / kSqrt3),
            1e-12);

  // Membrane viscosity (eq. 4) with gammaC = gammaT / 3.
  EXPECT_LT(rel(kSqrt3 * p.gammaT + kSqrt3 * p.gammaC / 4, p.membraneViscosity), 1e-12);
  EXPECT_LT(rel(p.gammaC, p.gammaT / 3), 1e-12);
  EXPECT_DOUBLE_EQ(p.membraneViscosity, 20.4);

  // Moduli in model units.
  EXPECT_LT(rel(p.units.modulusToSI(p.ka), 6.17e-5), 1e-12);
  EXPECT_LT(rel(p.units.modulusToSI(p.kd), 1.26e-5), 1e-12);
  EXPECT_LT(rel(p.units.pressureToSI(p.kv), 836.18), 1e-12);

  // Core: rc = 16 um = 1.29 L_eff, n rc^3 = 2, N = n pi D0^3 / 6 = 5981.
  EXPECT_NEAR(p.coreCutoff / p.l0, 1.29, 0.01);
  EXPECT_NEAR(p.coreNumberDensity * std::pow(p.coreCutoff, 3), 2.0, 1e-12);
  const double nCore = 2.0 / std::pow(16e-6, 3) * kPi * std::pow(286e-6, 3) / 6;
  EXPECT_EQ(p.numCoreParticles, static_cast<int>(std::llround(nCore)));
  EXPECT_GE(p.numCoreParticles, 5900);
  EXPECT_LE(p.numCoreParticles, 6100);
  EXPECT_LT(rel(p.penaltyStrength, 4 * p.shearModulus / kSqrt3), 1e-12);

  // Inertia negligible and the automatic dt is stable, two digits.
  EXPECT_LT(p.vertexMass / p.gammaT, 0.1 * p.membraneViscosity * p.diameter / p.youngModulus);
  EXPECT_LE(p.timeStep, stableTimeStep(p));
  EXPECT_GT(p.timeStep, 0.9 * stableTimeStep(p));
}

TEST(ParamsDerive, ShearModulusRoundTripsThroughWlcPow) {
  for (double x0 : {0.3, 1 / 2.2, 0.7}) {
    for (double m : {1.0, 2.0, 2.5, 4.0}) {
      SpheroidParameters in = paperTable1();
      in.x0 = x0;
      in.m = m;
      const ModelParameters p = deriveModelParameters(in);
      EXPECT_LT(rel(recomputedMu0(p), p.shearModulus), 1e-12) << "x0 " << x0 << " m " << m;
      EXPECT_LT(rel(p.units.modulusToSI(recomputedMu0(p)), 6.3e-6), 1e-12);
    }
  }
  // Young modulus as input: mu0 from the inverse formula, Y^M back.
  SpheroidParameters in = paperTable1();
  in.shearModulus.reset();
  in.youngModulus = 2.0e-5;
  const ModelParameters p = deriveModelParameters(in);
  EXPECT_LT(rel(p.units.modulusToSI(p.youngModulus), 2.0e-5), 1e-12);
  EXPECT_LT(rel(p.units.modulusToSI(recomputedMu0(p)),
                shearModulusFromYoung(2.0e-5, in.ka, in.kd)),
            1e-12);
  // The table reports the round trip.
  for (const DerivedProperty& d : derivedProperties(p)) {
    if (d.name == "mu0 round-trip relative error") {
      EXPECT_LT(d.model, 1e-12);
    }
  }
}

TEST(ParamsDerive, MacroscopicModuliFormulas) {
  const double mu = 6.3e-6, ka = 6.17e-5, kd = 1.26e-5;
  const double K = areaCompressionModulus(mu, ka, kd);
  EXPECT_DOUBLE_EQ(K, 2 * mu + ka + kd);
  const double Y = youngFromShearModulus(mu, ka, kd);
  const double nu = poissonRatio(mu, ka, kd);
  EXPECT_LT(rel(Y, 2 * mu * (1 + nu)), 1e-14);  // 2D isotropic identity
  EXPECT_LT(rel(nu, (K - mu) / (K + mu)), 1e-14);
  EXPECT_LT(rel(shearModulusFromYoung(Y, ka, kd), mu), 1e-12);
  // Without area constraints K = 2 mu, Y = 8 mu / 3 (the spring network).
  EXPECT_LT(rel(shearModulusFromYoung(8.0, 0.0, 0.0), 3.0), 1e-14);
}

TEST(ParamsDerive, MeshOverloadTakesTheMeshsOwnGeometry) {
  const SpheroidParameters in = paperTable1();
  const TriMesh mesh = makeSphere(in.numVertices, 0.5 * in.d0Model);
  const ReferenceShape shape = referenceShape(mesh);
  const ModelParameters p = deriveModelParameters(in, shape);
  const ModelParameters q = deriveModelParameters(in);
  EXPECT_TRUE(p.l0FromMesh);
  EXPECT_FALSE(q.l0FromMesh);
  EXPECT_DOUBLE_EQ(p.l0, shape.meanEdgeLength);
  EXPECT_DOUBLE_EQ(p.areaTotal, shape.area);
  EXPECT_DOUBLE_EQ(p.volumeTotal, shape.volume);
  // The inscribed polyhedron is slightly smaller than the sphere; its mean
  // edge is close to (a little above, the triangles not being equilateral) L_eff.
  EXPECT_LT(p.areaTotal, q.areaTotal);
  EXPECT_GT(p.areaTotal, 0.99 * q.areaTotal);
  EXPECT_NEAR(p.l0 / q.l0, 1.0, 0.03);
  EXPECT_LT(rel(recomputedMu0(p), p.shearModulus), 1e-12);
  EXPECT_NE(derivedPropertiesTable(p).find("mesh mean edge"), std::string::npos);
}

TEST(ParamsDerive, GivenTimeStepIsKept) {
  SpheroidParameters in = paperTable1();
  in.timeStep = 1e-3;
  EXPECT_DOUBLE_EQ(deriveModelParameters(in).timeStep, 1e-3);
}

TEST(ParamsPresets, PaperTable1IsTheDefault) {
  const SpheroidParameters a = paperTable1(), b;
  EXPECT_EQ(a.diameter, b.diameter);
  EXPECT_EQ(a.numVertices, b.numVertices);
  EXPECT_EQ(a.temperature, b.temperature);
  EXPECT_EQ(*a.shearModulus, *b.shearModulus);
  EXPECT_EQ(a.bendingRigidity, b.bendingRigidity);
  EXPECT_EQ(a.ka, b.ka);
  EXPECT_EQ(a.kd, b.kd);
  EXPECT_EQ(a.kv, b.kv);
  EXPECT_EQ(a.membraneViscosityModel, b.membraneViscosityModel);
  EXPECT_EQ(a.coreNumberDensity, b.coreNumberDensity);
  EXPECT_DOUBLE_EQ(a.temperature, 296.15);
  EXPECT_DOUBLE_EQ(a.innerViscosity, 5 * a.outerViscosity);
  EXPECT_DOUBLE_EQ(a.membraneViscosityModel, 400 * a.membraneViscosity);
}

TEST(ParamsPresets, HealthyRbcReproducesFedosovsModelConstants) {
  const ModelParameters p = deriveModelParameters(healthyRbcFedosov2010());
  std::cout << derivedPropertiesTable(p);
  EXPECT_NEAR(p.units.length(), 1e-6, 1e-18);
  // Fedosov's model numbers: mu0 = 100, ka = 4900, kd = 100, kv = 5000,
  // Y = 392.453 (K = 5200).
  EXPECT_LT(rel(p.shearModulus, 100.0), 1e-12);
  EXPECT_LT(rel(p.ka, 4900.0), 1e-12);
  EXPECT_LT(rel(p.kd, 100.0), 1e-12);
  EXPECT_LT(rel(p.kv, 5000.0), 1e-12);
  EXPECT_NEAR(p.youngModulus, 392.453, 5e-4);
  EXPECT_LT(rel(p.areaCompressionModulus, 5200.0), 1e-12);
  // SI: ka = 49 mu0, kd = mu0, kv = 315 Pa, kc = 2.4e-19 J = 58.7 kBT at 296 K.
  EXPECT_LT(rel(p.units.modulusToSI(p.ka), 3.087e-4), 1e-12);
  EXPECT_LT(rel(p.units.pressureToSI(p.kv), 315.0), 1e-12);
  EXPECT_NEAR(2.4e-19 / (kBoltzmann * 296.0), 58.7, 0.05);
  EXPECT_NEAR(p.kc / p.kBT, 58.7, 0.05);
  // Evans-Fung targets, reduced volume 0.64, no core.
  EXPECT_DOUBLE_EQ(p.areaTotal, 135.0);
  EXPECT_DOUBLE_EQ(p.volumeTotal, 94.0);
  EXPECT_FALSE(p.hasCore);
  EXPECT_EQ(p.numCoreParticles, 0);
  EXPECT_EQ(p.numVertices, 500);
  EXPECT_LT(rel(recomputedMu0(p), 100.0), 1e-12);
  // L_eff from the RBC's own area: sqrt(4 (135 / 996) / sqrt3) = 0.559 um.
  EXPECT_NEAR(p.l0, std::sqrt(4 * 135.0 / 996 / kSqrt3), 1e-12);
  // Inertia negligible with eta_m^M = 100.
  EXPECT_LT(p.vertexMass / p.gammaT, 0.01 * p.membraneViscosity * p.diameter / p.youngModulus);
  EXPECT_NE(derivedPropertiesTable(p).find("Inertia negligible"), std::string::npos);
}

}  // namespace
