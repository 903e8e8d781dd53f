// The learned-weights table (app::loadWeights on weights.json: --weights,
// data/learned_weights.json) and its lookup at heights and c values inside, at the edges of
// and outside the table: an accepted table gives a finite rho1 in [0, 100] everywhere, and
// outsideCells / coverage answer for every point (a stored cell itself is covered).
#include <cmath>

#include "experiments/Weights.h"
#include "world/Gaits.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeScratch(data, size, ".json");
  const auto loaded = fuzz::loadOrRefused(path, [&] { return app::loadWeights(path); });  // and field
  if (!loaded) return 0;
  const app::WeightsTable& t = *loaded;
  AMOS_FUZZ_CHECK(!t.cells.empty());
  for (const app::WeightsCell& c : t.cells) {  // a cell holds together (issue 33, class 14)
    AMOS_FUZZ_CHECK(c.n_converged <= c.n && c.converged_fraction >= 0 && c.converged_fraction <= 1);
    if (!c.gait.empty()) AMOS_FUZZ_CHECK(world::findGait(c.gait) && std::abs(world::findGait(c.gait)->c - c.c) <= 1e-9);
  }
  std::vector<double> hs = {-1, 0, 0.02, 0.08, 0.5, 1, 10}, cs = {1e-9, 0.03, 0.1, 0.19, 5};
  for (const app::WeightsCell& c : t.cells) hs.push_back(c.h_m), cs.push_back(c.c);
  std::vector<std::pair<double, double>> points;
  for (double h : hs)
    for (double c : cs) {
      const double r = t.lookup(h, c);
      AMOS_FUZZ_CHECK(std::isfinite(r) && r >= 0 && r <= 100);
      (void)t.outsideCells(h, c);  // any point, also c +- the tolerance at a row's ends
      for (double d : {-1e-9, 1e-9}) (void)t.outsideCells(h, c + d);
      points.push_back({h, c});
    }
  for (const app::WeightsCell& c : t.cells) {  // (rows closer than the tolerance aside)
    bool nearRow = false;
    for (const app::WeightsCell& o : t.cells) nearRow = nearRow || (o.h_m != c.h_m && std::abs(o.h_m - c.h_m) < 1e-6);
    if (!nearRow) AMOS_FUZZ_CHECK(t.outsideCells(c.h_m, c.c).empty());
  }
  const app::WeightsTable::Coverage cov = t.coverage(points);
  AMOS_FUZZ_CHECK(cov.uncovered <= cov.points && (cov.uncovered == 0) == cov.first.empty());
  // Written again (as amos run weights does), it reads back to the same table.
  const app::WeightsTable back = app::WeightsTable::fromJson(t.toJson(), "again");
  AMOS_FUZZ_CHECK(back.cells.size() == t.cells.size());
  for (const app::WeightsCell& c : t.cells) AMOS_FUZZ_CHECK(back.lookup(c.h_m, c.c) == t.lookup(c.h_m, c.c));
  return 0;
}
