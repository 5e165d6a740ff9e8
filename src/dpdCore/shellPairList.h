// SPDX-License-Identifier: GPL-3.0-or-later
// The (vertex, other body) pairs between the shells of different bodies:
// found once per evaluation and shared by every force that acts across the
// gap between two shells (ShellContact, ShellAdhesion), with a Verlet skin
// so that the cell-list search is not redone at every step.
//
// Description
//     For each vertex x_i of body a and each other body b whose surface
//     comes nearer to x_i than the range, the pair holds b's nearest point
//     p (the minimum over b's triangles of the point-triangle distance,
//     ties to the lower triangle index over all bodies; ShellPair in
//     shellProximity.h). Pairs are sorted by (a, i, b).
//
//     Verlet list (as LAMMPS' neighbor skin): a build lists, for each
//     vertex, the other bodies' triangles nearer than range + skin
//     (ShellProximity). Until some vertex has moved by skin/2 from where
//     it was at the build, every triangle nearer than the range is among
//     them (the distance moves by at most |dx| + max_k |dy_k| <= skin), so
//     an update only evaluates the listed triangles. The pairs are then
//     those of a full search, bitwise, whenever the list was built: the
//     skin changes the cost, never the forces. skin = 0: a full search at
//     every update.
//
// Usage
//     ShellPairList list(skin);
//     for (const VertexPair& p : list.update(surfaces, range, "MyForce")) ...
//
// SourceFiles
//     shellPairList.cpp
#ifndef DPDCORE_SHELLPAIRLIST_H
#define DPDCORE_SHELLPAIRLIST_H

#include <vector>

#include "shellProximity.h"

namespace dpd {

// Vertex i of body a and the nearest point e of another body.
struct VertexPair {
  int a, i;
  ShellPair e;
};

class ShellPairList {
 public:
  // Throws InputError unless skin is finite and >= 0.
  explicit ShellPairList(double skin = 0.0);

  double skin() const { return skin_; }
  // Number of builds (cell-list searches) so far.
  long builds() const { return builds_; }

  // The pairs nearer than range for the current positions. Rebuilds on the
  // first call, when the range, the number of bodies or of a body's
  // vertices or triangles changed, or when a vertex has moved by skin/2;
  // a caller that changes triangles otherwise must call invalidate().
  // Throws InputError if a triangle index is out of range or range is not
  // finite and > 0, InstabilityError if a position is not finite. who names
  // the caller in the messages.
  const std::vector<VertexPair>& update(const std::vector<ContactSurface>& surfaces,
                                        double range, const char* who);

  void invalidate() { built_ = false; }

 private:
  bool needsBuild(const std::vector<ContactSurface>& surfaces, double range) const;
  void build(const std::vector<ContactSurface>& surfaces, double range, const char* who);

  // The vertices with listed triangles: candidates_[begin, end) of vertex i of body a.
  struct Row {
    int a, i, begin, end;
  };

  double skin_;
  bool built_ = false;
  long builds_ = 0;
  double range_ = 0.0;
  std::vector<int> numVertices_, numTriangles_;
  std::vector<int> offset_;      // first triangle index of each body
  std::vector<int> triBody_;     // body of each triangle index
  std::vector<Points> xBuild_;   // positions at the build
  std::vector<Row> rows_;
  std::vector<int> candidates_;  // triangle indices, ascending in each row
  std::vector<VertexPair> pairs_;
  ShellProximity proximity_;
};

}  // namespace dpd

#endif  // DPDCORE_SHELLPAIRLIST_H
