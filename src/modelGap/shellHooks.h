// The shell commands of the model-gap programs (spheroidModelGap,
// modelGapSynthetic), handed to the workflow through WorkflowOptions: the
// library itself runs no shell. Header-only and outside the library on
// purpose: only the programs include it.
#ifndef MODELGAP_SHELLHOOKS_H
#define MODELGAP_SHELLHOOKS_H

#include <cstdlib>
#include <string>

#include "workflow.h"

namespace modelGap {

// Runs `command` in the flow case caseDir (a fluidForces effect), its
// output to caseDir/log.modelGap; true on exit status 0.
inline bool runFlowCaseInShell(const std::string& caseDir, const std::string& command) {
  const std::string cmd = "cd '" + caseDir + "' && " + command + " > log.modelGap 2>&1";
  return std::system(cmd.c_str()) == 0;
}

// Draws the gnuplot script dir/script (it names its own PNG); false if
// gnuplot is not on the PATH or fails.
inline bool plotWithGnuplot(const std::string& dir, const std::string& script) {
  static const bool found = std::system("command -v gnuplot > /dev/null 2>&1") == 0;
  if (!found) return false;
  const std::string cmd = "cd '" + dir + "' && gnuplot '" + script + "' > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

inline void useShellHooks(WorkflowOptions& opt) {
  opt.runFlowCase = runFlowCaseInShell;
  opt.plot = plotWithGnuplot;
}

}  // namespace modelGap

#endif
