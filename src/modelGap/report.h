// The workflow's report (issue 7, "Output"): report.md with the gap per
// phase and observable, the ranking table, the verdict and the gap before
// and after, plus PNG plots by gnuplot (pngcairo) of data, the model as
// given and the new model, and the data files behind them (readable
// without the tool).
#ifndef MODELGAP_REPORT_H
#define MODELGAP_REPORT_H

#include <string>

#include "workflow.h"

namespace modelGap {
// Writes <dir>/report.md, <dir>/*.dat, <dir>/*.gp and, with opt.plot,
// <dir>/*.png. Creates dir.
void writeReport(const std::string& dir, const Observations& obs, const WorkflowResult& r,
                 const WorkflowOptions& opt);
}

#endif
