#pragma once
// Uncertainty and identifiability at an optimum (docs/fit.md "Uncertainty"): finite-difference
// Jacobian of the weighted residuals in unit-cube coordinates, covariance (JᵀJ)⁻¹ scaled by the
// reduced χ² when it exceeds 1, and the near-null directions of the column-normalised Jacobian.
#include <vector>

#include "fit/problem.hpp"

namespace luding::fit {

// A direction along which the data do not constrain the fit (to the relative singular value).
struct Degeneracy {
  // Exponents: moving x_j → x_j s^{w_j} leaves the fit unchanged (ln-coordinates; for a parameter
  // at 0 the component is in its own units). Scaled so that max |w_j| = 1.
  std::vector<double> direction;
  double singular_value = 0.0;  // relative to the largest
  bool single = false;          // only one parameter involved: it is not determined at all
};

struct Uncertainty {
  std::vector<double> std;                       // physical units; NaN = not determined
  std::vector<std::vector<double>> correlation;  // NaN rows/columns for undetermined ones
  std::vector<std::vector<double>> covariance;   // physical units
  std::vector<std::vector<double>> jacobian;     // ∂((model − measured)/σ)/∂u, rows = data
  std::vector<double> singular_values;           // column-normalised J, relative, descending
  std::vector<Degeneracy> degeneracies;
  double chi2 = 0.0;
  int dof = 0;                // data − free parameters
  double reduced_chi2 = 0.0;  // χ²/dof (NaN when dof ≤ 0)
  bool scaled = false;        // covariance multiplied by the reduced χ² (> 1)
  long evaluations = 0;       // objective evaluations for the Jacobian
  double step = 0.0;          // finite-difference step in u
};

struct UncertaintyOptions {
  double step = 1e-5;              // ≈ ε^(1/3) on the unit cube: central-difference optimum
  double degenerate_below = 1e-6;  // relative singular value of a non-identifiable direction
};

// Throws EvaluationError when a residual throws.
Uncertainty analyse(const Evaluator& e, const std::vector<double>& u, const UncertaintyOptions& o = {});

}  // namespace luding::fit
