// SPDX-License-Identifier: MIT
#include "integrate/monte_carlo.h"

namespace brdfbake {

double student_t_975(int r) {
  // Quantiles t_{0.975, nu} for nu = r - 1 = 1 ... 30 (any statistics table); 1.96 beyond.
  static const double t[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                               2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                               2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  const int nu = r - 1;
  return nu < 1 ? std::numeric_limits<double>::infinity() : nu <= 30 ? t[nu - 1] : 1.96;
}

}  // namespace brdfbake
