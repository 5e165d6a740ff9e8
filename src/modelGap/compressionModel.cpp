#include "compressionModel.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "derivedProperties.h"
#include "meshCheck.h"
#include "outlineStrain.h"
#include "patchLoad.h"
#include "shapeObservables.h"
#include "sphereMesh.h"

namespace modelGap {

double LoadSchedule::factor(double t) const {
  if (t <= loadStart || t >= releaseEnd) return 0.0;
  if (t < loadEnd) return (t - loadStart) / (loadEnd - loadStart);
  if (t <= releaseStart) return 1.0;
  return (releaseEnd - t) / (releaseEnd - releaseStart);
}

void LoadSchedule::validate() const {
  if (!(0 <= loadStart && loadStart < loadEnd && loadEnd <= releaseStart &&
        releaseStart < releaseEnd && releaseEnd <= endTime))
    throw std::invalid_argument(
        "load schedule: need 0 <= loadStart < loadEnd <= releaseStart < releaseEnd <= endTime");
}

int Series::find(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

dpd::SpheroidParameters applyVariant(const CompressionSetup& s, const ModelVariant& v) {
  dpd::SpheroidParameters in = s.physical;
  if (in.shearModulus) *in.shearModulus *= v.shearModulusFactor;
  if (in.youngModulus) *in.youngModulus *= v.shearModulusFactor;
  // membraneViscosityModel stays: the time unit (paper eq. 18) scales with
  // eta_m, as it does when the entry membraneViscosity of a case changes;
  // every model-unit force is the same, the DPD step covers more seconds.
  in.membraneViscosity *= v.membraneViscosityFactor;
  in.bendingRigidity *= v.bendingFactor;
  in.kv *= v.kvFactor;
  in.coreGamma *= v.coreGammaFactor;
  in.timeStep.reset();
  return in;
}

// dA/dx of every vertex of the shell (x: shell vertices), accumulated
// into g; returns the area.
double areaGradient(const dpd::Points& x, const std::vector<dpd::Triangle>& tri, dpd::Points& g) {
  double area = 0;
  for (const dpd::Triangle& t : tri) {
    const dpd::Vec3 a = x.col(t[0]), b = x.col(t[1]), c = x.col(t[2]);
    const dpd::Vec3 n = (b - a).cross(c - a);
    const double nn = n.norm();
    if (!(nn > 0)) continue;
    area += 0.5 * nn;
    const dpd::Vec3 u = n / nn;
    g.col(t[0]) += 0.5 * (b - c).cross(u);
    g.col(t[1]) += 0.5 * (c - a).cross(u);
    g.col(t[2]) += 0.5 * (a - b).cross(u);
  }
  return area;
}

}  // namespace

dpd::ModelParameters variantParameters(const CompressionSetup& s, const ModelVariant& v,
                                       const dpd::TriMesh& shell, bool autoTimeStep) {
  dpd::SpheroidParameters in = applyVariant(s, v);
  const dpd::ReferenceShape ref = dpd::referenceShape(shell);
  if (!autoTimeStep && s.timeStep > 0) {
    const dpd::ModelParameters p0 = dpd::deriveModelParameters(in, ref);
    in.timeStep = p0.units.timeToModel(s.timeStep);
  }
  return dpd::deriveModelParameters(in, ref);
}

double stableTimeStep(const CompressionSetup& s, const ModelVariant& v) {
  const dpd::TriMesh shell = dpd::makeSphere(s.physical.numVertices, 0.5 * s.physical.d0Model);
  const dpd::ModelParameters p = variantParameters(s, v, shell, true);
  return p.units.timeToSI(dpd::estimateTimeStep(p).stable);
}

std::vector<std::string> compressionColumns(int numPoints) {
  std::vector<std::string> names = {"strain"};
  for (int k = 0; k < numPoints; ++k) names.push_back("segmentStrain" + std::to_string(k));
  for (const char* n : {"projectedArea", "lengthX", "lengthZ", "volume"}) names.push_back(n);
  return names;
}

Series simulateCompression(const CompressionSetup& s, const ModelVariant& v) {
  s.schedule.validate();
  const dpd::TriMesh shell = dpd::makeSphere(s.physical.numVertices, 0.5 * s.physical.d0Model);
  const dpd::ModelParameters p = variantParameters(s, v, shell, false);
  const dpd::UnitScaling& u = p.units;
  dpd::SpheroidModel model(p, shell, s.options);
  const int nv = model.numShell();

  // Load, friction and adhesion: one external-force callback
  struct Terms {
    dpd::PatchLoad load;
    std::vector<dpd::Vec3> sides;
    dpd::Points scratch;
    double force = 0, frictionCoeff = 0, tension = 0;
    double tetherK = 0, tetherMax = 0;
    std::vector<int> tethered;          // vertex ids
    std::vector<dpd::Vec3> anchor;      // position at releaseStart
    std::vector<dpd::Vec3> normal;      // wall normal of the vertex
    std::vector<char> broken;
    bool tethersSet = false;
  };
  auto terms = std::make_shared<Terms>();
  terms->force = u.toModel(dpd::Quantity::Force, s.force);
  terms->load = dpd::compressionLoad(shell.x, terms->force, s.contactFraction);
  for (const dpd::LoadPatch& lp : terms->load.patches) terms->sides.push_back(lp.direction);
  if (v.contactTilt != 0)  // the X contacts' centres tilted towards +Z; sides keep the push
    for (dpd::LoadPatch& lp : terms->load.patches)
      if (lp.direction.x() != 0)
        lp.direction = dpd::Vec3(lp.direction.x() * std::cos(v.contactTilt), 0, std::sin(v.contactTilt));
  terms->scratch.resize(3, nv);
  const double areaPerVertex = p.areaTotal / nv;  // model area
  // zeta [Pa s/m] A_v: a friction (force per velocity)
  terms->frictionCoeff =
      u.toModel(dpd::Quantity::Friction, v.wallFriction * u.toSI(dpd::Quantity::Area, areaPerVertex));
  terms->tension = u.toModel(dpd::Quantity::Modulus, v.surfaceTension);
  const double adhesionForce =
      u.toModel(dpd::Quantity::Force, v.adhesion * u.toSI(dpd::Quantity::Area, areaPerVertex));
  terms->tetherMax = adhesionForce;
  terms->tetherK = adhesionForce / (0.02 * p.diameter);
  const double tau = u.toSI(dpd::Quantity::Time, 1.0);
  const LoadSchedule sch = s.schedule;
  const std::vector<dpd::Triangle> tri = shell.tri;

  model.setExternalForce([terms, sch, tau, nv, tri](const dpd::Points& x, const dpd::Points& vel,
                                                    double tModel, dpd::Points& f) {
    Terms& T = *terms;
    const double t = tModel * tau;
    const double sf = sch.factor(t);
    if (sf > 0) {
      for (size_t k = 0; k < T.load.patches.size(); ++k)
        T.load.patches[k].totalForce = -T.force * sf * T.sides[k];
      T.scratch.setZero();
      T.load.apply(x, nv, T.scratch);
      f.leftCols(nv) += T.scratch;
      if (T.frictionCoeff > 0) {
        for (size_t k = 0; k < T.load.patches.size(); ++k) {
          const dpd::Vec3& n = T.sides[k];
          for (int i : T.load.patches[k].vertices) {
            const dpd::Vec3 vi = vel.col(i);
            f.col(i) -= T.frictionCoeff * sf * (vi - n * n.dot(vi));
          }
        }
      }
    }
    if (T.tension != 0) {
      T.scratch.setZero();
      areaGradient(x.leftCols(nv), tri, T.scratch);
      f.leftCols(nv) -= T.tension * T.scratch;
    }
    if (T.tetherMax > 0 && t >= sch.releaseStart) {
      if (!T.tethersSet) {
        // The contact spots at the end of the hold adhere
        for (size_t k = 0; k < T.load.patches.size(); ++k)
          for (int i : T.load.patches[k].vertices) {
            T.tethered.push_back(i);
            T.anchor.push_back(x.col(i));
            T.normal.push_back(T.sides[k]);
          }
        T.broken.assign(T.tethered.size(), 0);
        T.tethersSet = true;
      }
      for (size_t j = 0; j < T.tethered.size(); ++j) {
        if (T.broken[j]) continue;
        const int i = T.tethered[j];
        dpd::Vec3 d = x.col(i) - T.anchor[j];
        d -= T.normal[j] * T.normal[j].dot(d);  // in the wall's plane only
        const dpd::Vec3 fi = -T.tetherK * d;
        if (fi.norm() > T.tetherMax) {
          T.broken[j] = 1;
          continue;
        }
        f.col(i) += fi;
      }
    }
  });

  // Sampling
  const dpd::MeshTopology topo = dpd::buildTopology(shell);
  dpd::OutlineStrainOptions oo;
  oo.numPoints = s.numPoints;
  dpd::OutlineStrainTracker tracker(oo);
  tracker.setReference(dpd::silhouette(shell, topo, s.camera));

  Series out;
  out.names = compressionColumns(s.numPoints);
  out.values.assign(out.names.size(), {});

  const double dt = u.toSI(dpd::Quantity::Time, model.timeStep());
  const long every = std::max(1L, std::lround(s.sampleInterval / dt));
  const long numSteps = std::lround(s.schedule.endTime / dt);
  dpd::TriMesh cur = shell;
  auto sample = [&]() {
    cur.x = model.positions().leftCols(nv);
    const dpd::OutlineStrain o = tracker.measure(dpd::silhouette(cur, topo, s.camera));
    const dpd::Vec3 ext = dpd::extents(cur.x);
    out.time.push_back(model.time() * tau);
    size_t c = 0;
    out.values[c++].push_back(o.meanStrain);
    for (double e : o.segmentStrains) out.values[c++].push_back(e);
    out.values[c++].push_back(u.toSI(dpd::Quantity::Area, o.projectedArea));
    out.values[c++].push_back(u.toSI(dpd::Quantity::Length, ext.x()));
    out.values[c++].push_back(u.toSI(dpd::Quantity::Length, ext.z()));
    out.values[c++].push_back(u.toSI(dpd::Quantity::Volume, dpd::signedVolume(cur)));
    if (s.onSample) {
      dpd::TriMesh si = cur;
      si.x *= u.toSI(dpd::Quantity::Length, 1.0);
      s.onSample(out.time.back(), si);
    }
  };
  sample();
  for (long n = 1; n <= numSteps; ++n) {
    model.step();
    if (n % every == 0 || n == numSteps) sample();
  }
  return out;
}

}  // namespace modelGap
