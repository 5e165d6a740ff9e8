// The distance filter of the cell list (cellList.h): which candidates of
// one particle's stencil segments lie within rc.
//
// Description
//     For segment q < numSegments, candidates b in [begin[q], end[q]) of the
//     sorted coordinate arrays X, Y, Z, at the particle's image origin
//     o[q] (its position minus the segment's periodic shift):
//
//         d = o[q] - (X[b], Y[b], Z[b]),   hit if (dx dx + dy dy) + dz dz < rc2.
//
//     The hits' indices b and segments q are written in candidate order to
//     hb and hs, and their number is returned. Every implementation does
//     these IEEE operations in this order (no FMA: libdpdCore is compiled
//     with -ffp-contract=off), so they find the same hits, bitwise; they
//     differ in speed only:
//     - scalar/SSE2 (every x86-64 CPU): two candidates at a time in lanes,
//       branch-free compaction (every candidate is written, hits advance n);
//     - AVX-512 (F, VL, DQ; chosen at run time when the CPU has them):
//       eight at a time, compressed into place with a mask.
//     hb and hs must have room for as many entries as there are
//     candidates, plus 8.
//
// SourceFiles
//     cellHits.cpp
#ifndef DPDCORE_CELLHITS_H
#define DPDCORE_CELLHITS_H

namespace dpd {

struct HitSegments {
  int numSegments;
  const int* begin;
  const int* end;
  const double* ox;
  const double* oy;
  const double* oz;
};

using HitScan = int (*)(const double* X, const double* Y, const double* Z, double rc2,
                        const HitSegments& seg, int* hb, int* hs);

// The fastest filter this CPU runs (checked once).
HitScan hitScan();

// The portable one, for tests that compare the two.
int hitScanPortable(const double* X, const double* Y, const double* Z, double rc2,
                    const HitSegments& seg, int* hb, int* hs);

}  // namespace dpd

#endif
