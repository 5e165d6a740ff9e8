// Reads postProcessing/spheroid/<t>/spheroid.dat of dpdSpheroidFoam or
// spheroidFoam, or the spheroid.dat that spheroidImageStrain measures from
// camera frames (the same columns; header lines "# column i: name [unit]
// ...", SI; a quantity an image cannot give is written as nan) into a
// Series with the workflow's column names: meanStrain -> strain,
// strain<k> -> segmentStrain<k>; the other columns keep their names.
// DataError (file, line) on a malformed file.
#ifndef MODELGAP_SPHEROIDDAT_H
#define MODELGAP_SPHEROIDDAT_H

#include <string>

#include "compressionModel.h"
#include "dataTable.h"

namespace modelGap {
Series readSpheroidDat(const std::string& file);

// True if the file has spheroid.dat's "# column 1:" header
bool isSpheroidDat(const std::string& file);

// A spheroid.dat as measured data: time and every column the workflow
// knows (dataTable.h, knownColumns), in SI; a column that is nan in every
// row (not measured) is left out. DataError for a nan among the values of
// a measured column (its row named), for time that does not increase, or
// for no known column.
DataTable dataTableFromSpheroidDat(const std::string& file);

// The data of a case's `data` entry: a spheroid.dat (above) or a table
// with a name[unit] header (readDataTable).
DataTable readMeasuredData(const std::string& file);
}

#endif
