#pragma once
// Sample statistics for aggregate.csv: mean and the two-sided 95 % confidence interval of the mean
// from Student's t distribution (n - 1 degrees of freedom).
#include <optional>
#include <utility>
#include <vector>

namespace zt::exp {

// P(|T| < t) for Student's t with `dof` (>= 1) degrees of freedom, from the closed forms for an
// integer dof (Abramowitz & Stegun 26.7.3 and 26.7.4).
double studentTCentralProbability(double t, int dof);

// t with P(|T| < t) = p, by bisection on the closed form (to 1e-12 relative).
double studentTQuantileTwoSided(double p, int dof);

struct SampleSummary {
  int n = 0;
  double mean = 0.0;
  std::optional<std::pair<double, double>> ci95;  // none for n < 2
};

SampleSummary summarize(const std::vector<double>& sample);

}  // namespace zt::exp
