#include "spheroidDat.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace modelGap {

namespace {
// One value of a row; nan and inf as strtod reads them
bool readValue(std::istringstream& is, double& x) {
  std::string tok;
  if (!(is >> tok)) return false;
  char* end = nullptr;
  x = std::strtod(tok.c_str(), &end);
  return end != tok.c_str() && *end == '\0';
}

std::string siUnit(Dimension d) {
  switch (d) {
    case Dimension::Time: return "s";
    case Dimension::Length: return "m";
    case Dimension::Area: return "m2";
    case Dimension::Volume: return "m3";
    default: return "-";
  }
}
}  // namespace

Series readSpheroidDat(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw DataError(file, 0, 0, "cannot open");
  Series s;
  std::vector<std::string> names;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.rfind("# column ", 0) == 0) {
      const auto colon = line.find(':');
      std::istringstream is(line.substr(colon + 1));
      std::string name;
      is >> name;
      if (name == "meanStrain") name = "strain";
      else if (name.rfind("strain", 0) == 0 && name.size() > 6 &&
               name.find_first_not_of("0123456789", 6) == std::string::npos)
        name = "segmentStrain" + name.substr(6);
      names.push_back(name);
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    if (names.empty()) throw DataError(file, lineNo, 0, "data before the column header");
    if (s.names.empty()) {
      s.names.assign(names.begin() + 1, names.end());
      s.values.assign(s.names.size(), {});
    }
    std::istringstream is(line);
    double t;
    if (!readValue(is, t) || !std::isfinite(t)) throw DataError(file, lineNo, 1, "time is not a number");
    s.time.push_back(t);
    for (size_t c = 0; c < s.names.size(); ++c) {
      double x;
      if (!readValue(is, x))
        throw DataError(file, lineNo, static_cast<int>(c) + 2, "too few values or not a number");
      s.values[c].push_back(x);
    }
  }
  if (s.time.size() < 2) throw DataError(file, lineNo, 0, "fewer than 2 rows");
  return s;
}

bool isSpheroidDat(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# column 1:", 0) == 0) return true;
    if (!line.empty() && line[0] != '#') return false;
  }
  return false;
}

DataTable dataTableFromSpheroidDat(const std::string& file) {
  const Series s = readSpheroidDat(file);
  DataTable t;
  t.file = file;
  t.names = {"time"};
  t.units = {"s"};
  t.cols = {s.time};
  for (size_t i = 1; i < s.time.size(); ++i)
    if (!(s.time[i] > s.time[i - 1]))
      throw DataError(file, 0, 1, "time does not increase after t = " + std::to_string(s.time[i - 1]) + " s");
  for (size_t c = 0; c < s.names.size(); ++c) {
    Dimension d;
    if (!columnDimension(s.names[c], d) || s.names[c] == "time") continue;
    const std::vector<double>& y = s.values[c];
    size_t numNan = 0, firstNan = y.size();
    for (size_t i = 0; i < y.size(); ++i)
      if (!std::isfinite(y[i])) firstNan = std::min(firstNan, i), ++numNan;
    if (numNan == y.size()) continue;  // not measured
    if (numNan > 0)
      throw DataError(file, 0, static_cast<int>(c) + 2,
                      "column '" + s.names[c] + "' is not a number in data row " +
                          std::to_string(firstNan + 1) + " (t = " + std::to_string(s.time[firstNan]) +
                          " s) but measured in others");
    t.names.push_back(s.names[c]);
    t.units.push_back(siUnit(d));
    t.cols.push_back(y);
  }
  if (t.names.size() < 2) throw DataError(file, 0, 0, "no column the workflow knows besides time");
  return t;
}

DataTable readMeasuredData(const std::string& file) {
  return isSpheroidDat(file) ? dataTableFromSpheroidDat(file) : readDataTable(file);
}

}  // namespace modelGap
