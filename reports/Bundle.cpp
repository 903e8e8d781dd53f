// Writing a bundle's files: atomically per bundle (reports/Report renames the directory),
// each file through PathNames, each figure checked for all three formats.
#include "reports/Bundle.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "plot/Gnuplot.h"
#include "reports/Report.h"

namespace amos::reports {
namespace fs = std::filesystem;

Bundle::Bundle(fs::path root, std::string gnuplot, const std::atomic<bool>* stop, PathNames names)
    : root_(std::move(root)), gnuplot_(std::move(gnuplot)), stop_(stop), names_(std::move(names)) {
  fs::create_directories(root_ / "figures");
  fs::create_directories(root_ / "tables");
  write("figures/style.gp", styleScript());
}

void Bundle::write(const std::string& rel, const std::string& text) {
  checkStop();
  const fs::path p = root_ / rel;
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << names_.text(text);
  out.close();
  if (!out) throw std::runtime_error(p.string() + ": cannot write: " + std::strerror(errno));
}

void Bundle::checkStop() const {
  if (stop_ && stop_->load()) throw Interrupted("interrupted; the unfinished bundle " + root_.string() + " was removed");
}

Figure Bundle::figure(const std::string& id, const std::string& title, const std::string& caption,
                      const std::vector<std::pair<std::string, std::string>>& data, int w, int h, const std::string& body) {
  std::string names;
  for (const auto& [name, text] : data) {
    write("figures/" + name, text);
    names += (names.empty() ? "" : ", ") + name;
  }
  write("figures/" + id + ".gp", figureScript(id, title, names, w, h, body));
  runGnuplot(gnuplot_, (root_ / "figures").string(), id + ".gp");
  for (const char* ext : {".svg", ".png", ".pdf"})
    if (!fs::exists(root_ / "figures" / (id + ext)))
      throw std::runtime_error("gnuplot did not write figures/" + id + ext);
  stripPdfDates((root_ / "figures" / (id + ".pdf")).string());
  data_[id] = names;
  return {id, title, caption, w};
}

std::string Bundle::dataOf(const std::string& id) const {
  const auto it = data_.find(id);
  return it == data_.end() ? "" : it->second;
}

}  // namespace amos::reports
