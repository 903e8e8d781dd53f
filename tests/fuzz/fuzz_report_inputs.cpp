// The readers of result files that `amos report` and `amos render` use (plot/:
// reports::readCsv for time series, learning curves and tables; reports::readJsonFile for
// summaries and manifests). The input is written to a scratch file. The first byte chooses the
// text columns.
#include "plot/SeriesCsv.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::vector<std::string> text = data[0] & 1 ? std::vector<std::string>{"outcome", "key"}
                                                    : std::vector<std::string>{};
  const std::string& path = fuzz::writeScratch(data + 1, size - 1, ".csv");
  try {
    const reports::CsvTable t = reports::readCsv(path, text);
    AMOS_FUZZ_CHECK(t.rows.size() == t.lines.size());
    for (const auto& row : t.rows) AMOS_FUZZ_CHECK(row.size() == t.header.size());
    for (const auto& [name, values] : t.text) AMOS_FUZZ_CHECK(values.size() == t.rows.size());
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      for (const auto& [name, c] : t.col)
        if (!t.text.count(name)) (void)t.at(r, name);
  } catch (const reports::InputError& e) {
    AMOS_FUZZ_CHECK(std::string(e.what()).rfind(path, 0) == 0);  // names the file
  }
  try {
    (void)reports::readJsonFile(path);
  } catch (const reports::InputError& e) {
    AMOS_FUZZ_CHECK(std::string(e.what()).rfind(path, 0) == 0);
  }
  return 0;
}
