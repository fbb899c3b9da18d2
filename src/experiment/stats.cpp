#include "experiment/stats.hpp"

#include <cmath>
#include <numbers>
#include <numeric>

namespace zt::exp {

double studentTCentralProbability(double t, int dof) {
  t = std::abs(t);
  const double theta = std::atan(t / std::sqrt(static_cast<double>(dof)));
  const double c2 = std::cos(theta) * std::cos(theta);
  const double s = std::sin(theta);
  if (dof % 2 == 0) {
    // sin(theta) * (1 + 1/2 c^2 + 1*3/(2*4) c^4 + ... up to c^(dof-2))
    double term = 1.0, sum = 1.0;
    for (int k = 2; k <= dof - 2; k += 2) {
      term *= c2 * (k - 1) / k;
      sum += term;
    }
    return s * sum;
  }
  if (dof == 1) return 2.0 * theta / std::numbers::pi;
  // 2/pi * (theta + sin cos (1 + 2/3 c^2 + 2*4/(3*5) c^4 + ... up to c^(dof-3)))
  double term = 1.0, sum = 1.0;
  for (int k = 3; k <= dof - 2; k += 2) {
    term *= c2 * (k - 1) / k;
    sum += term;
  }
  return 2.0 / std::numbers::pi * (theta + s * std::cos(theta) * sum);
}

double studentTQuantileTwoSided(double p, int dof) {
  double lo = 0.0, hi = 1.0;
  while (studentTCentralProbability(hi, dof) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCentralProbability(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SampleSummary summarize(const std::vector<double>& x) {
  SampleSummary s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) return s;
  s.mean = std::accumulate(x.begin(), x.end(), 0.0) / s.n;
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  const double sem = std::sqrt(ss / (s.n - 1)) / std::sqrt(static_cast<double>(s.n));
  const double half = studentTQuantileTwoSided(0.95, s.n - 1) * sem;
  s.ci95 = std::pair{s.mean - half, s.mean + half};
  return s;
}

}  // namespace zt::exp
