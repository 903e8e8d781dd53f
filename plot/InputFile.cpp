#include "plot/InputFile.h"

#include <algorithm>

#include "common/ParseJson.h"
#include "common/ReadFile.h"

namespace amos::reports {
namespace {

int lineOfOffset(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

}  // namespace

std::string readWhole(const std::string& path) {
  // Summaries and manifests are JSON, but time series and records are line files: the
  // larger limit for all (report inputs are what amos itself wrote).
  try {
    return readFileLimited(path, kLineFileLimit);
  } catch (const amos::Interrupted&) {  // a stop signal, not a bad file
    throw;
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

std::vector<std::string> splitLines(const std::string& text, bool* complete) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {
      lines.push_back(text.substr(start));
      *complete = false;
      return lines;
    }
    std::string l = text.substr(start, nl - start);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
    start = nl + 1;
  }
  *complete = true;
  return lines;
}

nlohmann::json readJsonFile(const std::string& path) {
  const std::string text = readWhole(path);
  try {
    return parseJson(text, path);
  } catch (const JsonInputError& e) {  // too deep, a key twice: named already
    throw InputError(e.what());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ":" + std::to_string(lineOfOffset(text, e.byte > 0 ? e.byte - 1 : 0)) + ": not valid JSON (" +
                     e.what() + ")");
  } catch (const nlohmann::json::exception& e) {  // out_of_range: 1e400 (found by fuzzing)
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace amos::reports
