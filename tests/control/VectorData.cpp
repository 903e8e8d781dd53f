#include "VectorData.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace amos::control::test {

std::string dataPath(const std::string& name) { return std::string(AMOS_CONTROL_TEST_DATA) + "/" + name; }

int Table::col(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw std::runtime_error("column " + name + " not found");
}

Table loadTable(const std::string& name) {
  std::ifstream f(dataPath(name));
  if (!f) throw std::runtime_error("cannot open " + dataPath(name));
  Table t;
  std::string line, cell;
  std::getline(f, line);
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) t.header.push_back(cell);
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    std::vector<double> r;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) r.push_back(std::stod(cell));
    t.rows.push_back(std::move(r));
  }
  return t;
}

}  // namespace amos::control::test
