#include "control/CpgPostprocessing.h"

namespace amos::control {

void CpgPostprocessing::step(const std::array<double, 2>& cpg) {
  for (int i = 0; i < 2; ++i) {
    Channel& c = ch[i];
    const double setOld = c.set, upOld = c.count_up, downOld = c.count_down;
    c.set = cpg[i] >= 0.85 ? 1.0 : -1.0;
    if (c.set == 1.0) {
      c.count_up += 1.0;
      c.count_down = 0.0;
    } else {
      c.count_down += 1.0;
      c.count_up = 0.0;
    }
    const double diff = c.set - setOld;
    if (diff == -2.0) c.len_up = upOld;    // an up phase just ended
    if (diff == 2.0) c.len_down = downOld; // a down phase just ended
    // Before the first complete phase the length is 0: the original divides by zero
    // there and saturates at the clip, i.e. it outputs the thresholded value itself.
    double y;
    if (c.set >= 0.0)
      y = c.len_up == 0.0 ? 1.0 : ((2. / c.len_up) * c.count_up) - 1;
    else
      y = c.len_down == 0.0 ? -1.0 : ((-2. / c.len_down) * c.count_down) + 1;
    c.out = y > 1.0 ? 1.0 : (y < -1.0 ? -1.0 : y);
  }
}

}  // namespace amos::control
