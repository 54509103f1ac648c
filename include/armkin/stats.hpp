// Small order statistics for experiment summaries.
#pragma once

#include <vector>

namespace armkin {

// Each returns NaN when any input is not finite: a summary never turns a failure into a number.
// Median of the values (mean of the two middle ones for an even count); NaN when empty.
double median(std::vector<double> values);
// Largest value; NaN when empty.
double max_of(const std::vector<double>& values);
// Largest absolute elementwise difference of two equal-length arrays (0 when n is 0).
double max_abs_diff(const double* a, const double* b, int n);
// The running worst of a and b, where a NaN sticks (std::max(worst, NaN) would drop it).
inline double worst_of(double a, double b) { return a != a || b != b ? a + b : (a < b ? b : a); }

}  // namespace armkin
