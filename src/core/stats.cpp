#include "armkin/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armkin {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
}  // namespace

// A non-finite value fails the whole summary: NaN, never a number that hides it (std::max and
// nth_element would silently drop or misplace a NaN).
double median(std::vector<double> v) {
  if (v.empty() || !all_finite(v)) return kNaN;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double hi = v[mid];
  if (v.size() % 2) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + mid);
  return 0.5 * (lo + hi);
}

double max_of(const std::vector<double>& v) {
  if (v.empty() || !all_finite(v)) return kNaN;
  return *std::max_element(v.begin(), v.end());
}

double max_abs_diff(const double* a, const double* b, int n) {
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (!std::isfinite(d)) return kNaN;
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace armkin
