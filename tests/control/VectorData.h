// Loads the reference rows copied into tests/data/control (CSV with a header line).
#pragma once

#include <string>
#include <vector>

namespace amos::control::test {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const;  // throws if absent
  double at(size_t row, const std::string& name) const { return rows[row][col(name)]; }
};

// name: file inside the control test data directory.
Table loadTable(const std::string& name);
std::string dataPath(const std::string& name);

}  // namespace amos::control::test
