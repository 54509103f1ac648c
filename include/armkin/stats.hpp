// Small order statistics for experiment summaries.
#pragma once

#include <vector>

namespace armkin {

// Median of the values (mean of the two middle ones for an even count); NaN when empty.
double median(std::vector<double> values);
// Largest value; NaN when empty.
double max_of(const std::vector<double>& values);
// Largest absolute elementwise difference of two equal-length arrays.
double max_abs_diff(const double* a, const double* b, int n);

}  // namespace armkin
