// The bundle being written: its directory, every text file through PathNames, and the
// figures (script, data, gnuplot run, SVG/PNG/PDF) the sections make.
#pragma once

#include <atomic>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "reports/PathNames.h"
#include "reports/Section.h"

namespace amos::reports {

class Bundle {
 public:
  Bundle(std::filesystem::path root, std::string gnuplot, const std::atomic<bool>* stop, PathNames names);
  void write(const std::string& rel, const std::string& text);
  // Throws Interrupted when the stop flag is set.
  void checkStop() const;
  // Writes figures/ID.gp and its data, runs gnuplot, fixes the PDF.
  Figure figure(const std::string& id, const std::string& title, const std::string& caption,
                const std::vector<std::pair<std::string, std::string>>& data, int w, int h, const std::string& body);
  const std::filesystem::path& root() const { return root_; }
  std::string dataOf(const std::string& id) const;  // the figure's data files, ", "-separated

 private:
  std::filesystem::path root_;
  std::string gnuplot_;
  const std::atomic<bool>* stop_;
  PathNames names_;
  std::map<std::string, std::string> data_;
};

}  // namespace amos::reports
