#include "uncertainty.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace luding::fit {

namespace {

// Central differences where both sides fit in [0, 1], one-sided at a bound (u ± h, u ± 2h).
Eigen::MatrixXd jacobian(const Evaluator& e, const std::vector<double>& u, double h, long& evals) {
  const auto n = static_cast<Eigen::Index>(u.size());
  const Point p0 = e.evaluate(u);
  ++evals;
  const auto m = static_cast<Eigen::Index>(p0.weighted.size());
  Eigen::MatrixXd J(m, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    auto at = [&](double uj) {
      std::vector<double> v = u;
      v[j] = uj;
      ++evals;
      return e.evaluate(v).weighted;
    };
    const double uj = u[j];
    if (uj - h >= 0.0 && uj + h <= 1.0) {
      const auto a = at(uj + h), b = at(uj - h);
      for (Eigen::Index i = 0; i < m; ++i) J(i, j) = (a[i] - b[i]) / (2 * h);
    } else {
      const double s = uj - h < 0.0 ? h : -h;  // second-order one-sided difference
      const auto a = at(uj + s), b = at(uj + 2 * s);
      for (Eigen::Index i = 0; i < m; ++i) J(i, j) = (-3 * p0.weighted[i] + 4 * a[i] - b[i]) / (2 * s);
    }
  }
  return J;
}

std::vector<std::vector<double>> to_rows(const Eigen::MatrixXd& a) {
  std::vector<std::vector<double>> r(a.rows(), std::vector<double>(a.cols()));
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) r[i][j] = a(i, j);
  return r;
}

// Null direction v of the normalised Jacobian → exponents in ln x (linear units at x = 0).
Degeneracy exponents(const Evaluator& e, const std::vector<double>& u, const Eigen::VectorXd& v,
                     const Eigen::VectorXd& norm, const std::vector<int>& cols, double sv) {
  Degeneracy d;
  d.singular_value = sv;
  d.direction.assign(u.size(), 0.0);
  const auto x = e.physical(u);
  double big = 0.0;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const int j = cols[k];
    const double du = v(static_cast<Eigen::Index>(k)) / norm(j);
    const double dx = du * e.coordinates()[j].dx_du(u[j]);
    d.direction[j] = x[j] != 0.0 ? dx / std::fabs(x[j]) : dx;
    big = std::max(big, std::fabs(d.direction[j]));
  }
  int involved = 0;
  for (double& w : d.direction) {
    w = big > 0.0 ? w / big : 0.0;
    if (std::fabs(w) < 1e-6) w = 0.0;
    involved += w != 0.0;
  }
  // Sign: the first involved component positive (reads as "k1 up, ...").
  const auto first = std::find_if(d.direction.begin(), d.direction.end(), [](double w) { return w != 0.0; });
  if (first != d.direction.end() && *first < 0.0)
    for (double& w : d.direction) w = -w;
  d.single = involved == 1;
  return d;
}

}  // namespace

namespace {

// The sensitive columns, normalised, with the pseudo-inverse of their JᵀJ over the
// non-degenerate singular directions (Cn), and what is undetermined.
struct Spectrum {
  Eigen::VectorXd norm;   // column norms of J
  std::vector<int> cols;  // columns with an influence (norm > 1e-10 max)
  Eigen::MatrixXd Cn;     // (JnᵀJn)⁺ on those columns
  std::vector<bool> undetermined;
};

// Column-normalised J is invariant to the units and scale of each coordinate: its singular
// values measure collinearity (identifiability), not sensitivity.
Spectrum spectrum(const Evaluator& e, const std::vector<double>& u, const Eigen::MatrixXd& J,
                  const UncertaintyOptions& o, Uncertainty& out) {
  const auto n = J.cols();
  Spectrum sp{J.colwise().norm().transpose(), {}, {}, std::vector<bool>(n, false)};
  const double biggest = n ? sp.norm.maxCoeff() : 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (sp.norm(j) > 1e-10 * biggest && sp.norm(j) > 0.0) {
      sp.cols.push_back(static_cast<int>(j));
      continue;
    }
    sp.undetermined[j] = true;
    Degeneracy d;
    d.direction.assign(n, 0.0);
    d.direction[j] = 1.0;
    d.single = true;
    out.degeneracies.push_back(d);
  }
  const auto k = static_cast<Eigen::Index>(sp.cols.size());
  sp.Cn = Eigen::MatrixXd::Zero(k, k);
  if (k == 0) return sp;
  Eigen::MatrixXd Jn(J.rows(), k);
  for (Eigen::Index c = 0; c < k; ++c) Jn.col(c) = J.col(sp.cols[c]) / sp.norm(sp.cols[c]);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jn, Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  const double smax = sv.size() ? sv(0) : 0.0;
  for (Eigen::Index i = 0; i < k; ++i) {
    const double rel = (i < sv.size() && smax > 0.0) ? sv(i) / smax : 0.0;  // fewer data than columns: 0
    out.singular_values.push_back(rel);
    const auto v = svd.matrixV().col(i);
    if (rel >= o.degenerate_below) {
      sp.Cn += v * v.transpose() / (sv(i) * sv(i));
      continue;
    }
    Degeneracy d = exponents(e, u, v, sp.norm, sp.cols, rel);
    for (std::size_t j = 0; j < d.direction.size(); ++j)
      if (std::fabs(d.direction[j]) > 1e-3) sp.undetermined[j] = true;
    out.degeneracies.push_back(d);
  }
  return sp;
}

// Back to physical units: C_x = D N⁻¹ Cn N⁻¹ D, D = dx/du, N = column norms; correlations before
// the χ² scaling (a perfect fit, χ² = 0, keeps them), std after.
void covariance(const Evaluator& e, const std::vector<double>& u, const Spectrum& sp, Uncertainty& out) {
  const auto n = static_cast<Eigen::Index>(u.size());
  const auto k = static_cast<Eigen::Index>(sp.cols.size());
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index a = 0; a < k; ++a)
    for (Eigen::Index b = 0; b < k; ++b) {
      const int i = sp.cols[a], j = sp.cols[b];
      C(i, j) =
          sp.Cn(a, b) / (sp.norm(i) * sp.norm(j)) * e.coordinates()[i].dx_du(u[i]) * e.coordinates()[j].dx_du(u[j]);
    }
  out.correlation.assign(n, std::vector<double>(n, NAN));
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      if (!sp.undetermined[i] && !sp.undetermined[j]) out.correlation[i][j] = C(i, j) / std::sqrt(C(i, i) * C(j, j));
  if (out.scaled) C *= out.reduced_chi2;
  out.covariance = to_rows(C);
  out.std.assign(n, NAN);
  for (Eigen::Index i = 0; i < n; ++i)
    if (!sp.undetermined[i]) out.std[i] = std::sqrt(C(i, i));
}

}  // namespace

Uncertainty analyse(const Evaluator& e, const std::vector<double>& u, const UncertaintyOptions& o) {
  Uncertainty out;
  out.step = o.step;
  const Eigen::MatrixXd J = jacobian(e, u, o.step, out.evaluations);
  out.jacobian = to_rows(J);
  out.chi2 = e.evaluate(u).chi2;
  out.dof = static_cast<int>(J.rows() - J.cols());
  out.reduced_chi2 = out.dof > 0 ? out.chi2 / out.dof : NAN;
  // Scaled up only (the Particle Data Group's scale factor S = √(χ²/dof) when S > 1): σ that look
  // too small widen the intervals, a χ² below its dof by chance never narrows them (scaling it
  // down too made 2σ intervals Student-t ones, 93 % instead of 95 %, in the recovery study).
  out.scaled = out.dof > 0 && out.reduced_chi2 > 1.0;
  covariance(e, u, spectrum(e, u, J, o, out), out);
  return out;
}

}  // namespace luding::fit
