// The parts of modelGapSynthetic besides its main (the program's only:
// not in the library): the hidden effects the generator knows, and the
// modes decompose and degrade (modelGapSynthetic.cpp gives their usage).
#ifndef MODELGAP_MODELGAPSYNTHETICMODES_H
#define MODELGAP_MODELGAPSYNTHETICMODES_H

#include <map>
#include <string>

#include "compressionModel.h"

namespace modelGap {

// The hidden effect at strength s: each parameter at s times its
// catalogue's nominal value (s = 1: the nominal strength; for a factor
// such as bending rigidity x 10, s = 2.5 gives x 25); a+b: both. False for
// an unknown effect or a value below the candidate's lower bound or above
// an upper one that the fit does not widen (it could not be fitted; the
// upper bounds above the model's value are widened, effects.h).
// tiltedContact is no catalogue effect: the X contacts 20
// deg (at s = 1) above the equator (compressionModel.h), for the test of
// "unexplained".
bool hiddenVariant(const std::string& effect, ModelVariant& v, double s = 1);

// decompose <effect>: where the after-fit residual comes from (lines
// "DECOMPOSE ..."); degrade <spheroid.dat> <data.dat>: a flow run's
// output as measured data. The options as modelGapSynthetic parsed them.
int decompose(const std::string& what, std::map<std::string, std::string>& o);
int degrade(const std::string& dat, const std::string& out, std::map<std::string, std::string>& o);

}  // namespace modelGap

#endif
