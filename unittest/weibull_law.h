// The Weibull law the thresholds are drawn from, P(F) = 1 - exp(-(F/F0)^m): the reference the
// tests compare the drawn thresholds with (the package draws by its inverse, weibull_quantile).
#ifndef PYROCRACK_TEST_WEIBULL_LAW_H
#define PYROCRACK_TEST_WEIBULL_LAW_H

#include <cmath>

namespace pyrocrack_test {

inline double weibull_cdf(double f, double f0, double m)
{
  return f <= 0.0 ? 0.0 : -std::expm1(-std::pow(f / f0, m));
}

}    // namespace pyrocrack_test

#endif
