#include "joint.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>

#include "fit/damping.hpp"
#include "fit/material.hpp"
#include "model/time_step.hpp"

namespace luding::fit {

namespace {

// A pair's residual in the joint problem: the same datum, evaluated with its pair's law.
class PairResidual : public Residual {
 public:
  PairResidual(ResidualPtr inner, std::size_t pair) : Residual(inner->datum()), inner_(std::move(inner)), pair_(pair) {}
  double model(const model::LawParams& p) const override { return inner_->model(p); }
  std::string method(const model::LawParams& p) const override { return inner_->method(p); }
  std::pair<double, double> attainable() const override { return inner_->attainable(); }
  double peak_overlap(const model::LawParams& p) const override { return inner_->peak_overlap(p); }
  double nominal_seconds() const override { return inner_->nominal_seconds(); }
  std::size_t pair() const override { return pair_; }

 private:
  ResidualPtr inner_;
  std::size_t pair_;
};

// Each pair's law from the joint values: what Evaluator::assemble does for one pair (problem.cpp),
// with the pair's own base, derived forms, m* (eq. 10) and kp/k1 limit.
class PairLaws : public LawMap {
 public:
  struct Pair {
    model::LawParams base;
    std::vector<std::pair<std::size_t, Param>> coords;
    std::function<void(model::LawParams&)> derive;
    double m_eff = NAN, max_kp_ratio = INFINITY;
  };
  explicit PairLaws(std::vector<Pair> p) : pairs_(std::move(p)) {}
  std::size_t pairs() const override { return pairs_.size(); }
  double laws(const std::vector<double>& x, std::vector<model::LawParams>& out, double* kp_le_k1) const override {
    out.resize(pairs_.size());
    double violation = 0.0, kp = 0.0;
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const Pair& p = pairs_[k];
      model::LawParams& law = out[k];
      law = p.base;
      for (const auto& [c, q] : p.coords) set(law, q, x[c]);
      const double v = repair_kp(law);
      kp += v, violation += v;
      if (law.kp > p.max_kp_ratio * law.k1) {
        violation += std::log(law.kp / (p.max_kp_ratio * law.k1));
        law.kp = p.max_kp_ratio * law.k1;
      }
      if (p.derive) p.derive(law);
      for (const auto& [c, q] : p.coords)
        if (q == Param::e) set_restitution(law, x[c], p.m_eff);
    }
    if (kp_le_k1) *kp_le_k1 = kp;
    return violation;
  }

 private:
  std::vector<Pair> pairs_;
};

const FreeParameter* free_of(const Problem& p, Param q) {
  for (const auto& f : p.free)
    if (f.param == q) return &f;
  return nullptr;
}

// As fit.cpp's shift_derived_kc: a derived kc box gets the shift 10⁻³ of k1's lower bound.
Problem resolved(const Problem& given) {
  Problem p = resolve_bounds(given);
  const FreeParameter* k1 = free_of(p, Param::k1);
  for (std::size_t i = 0; i < p.free.size(); ++i)
    if (p.free[i].param == Param::kc && std::isnan(given.free[i].lo) && std::isnan(p.free[i].shift))
      p.free[i].shift = 1e-3 * (k1 ? k1->lo : p.base.k1);
  return p;
}

// The shared parameter's coordinate: the bounds common to its pairs that free it.
FreeParameter shared_free(const std::vector<Problem>& pairs, const SharedParameter& sp, std::size_t index) {
  const std::string key = "shared[" + std::to_string(index) + "]";
  const Param q = sp.param;
  std::optional<FreeParameter> f;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const FreeParameter* g = sp.applies(k) ? free_of(pairs[k], q) : nullptr;
    if (!g) continue;
    if (!f) {
      f = *g;
      continue;
    }
    f->lo = std::max(f->lo, g->lo), f->hi = std::min(f->hi, g->hi);
  }
  if (!f) throw std::invalid_argument(key + ": \"" + param_symbol(q) + "\" is free in none of its pairs (list it in a pair's free)");
  if (!(f->lo < f->hi))
    throw std::invalid_argument(key + ": \"" + param_symbol(q) + "\" has no bounds common to the pairs that free it");
  if (!(f->start >= f->lo && f->start <= f->hi)) f->start = NAN;
  return *f;
}

// Pair k's bound on replay work (fit.cpp bound_replay_work), as its single fit would have it but
// on the joint coordinates it takes: the shared ones (jp_free[s]) in place of its own. Narrowed
// bounds go back to those coordinates (a shared k1 takes the highest lower bound of its pairs),
// the kp/k1 limit to the pair; the notes are the pair's, after `who` (its name). An error names
// pairs[k].
std::vector<std::string> bound_pair_work(Problem& pair, std::size_t k, const std::vector<SharedParameter>& shared,
                                         std::vector<FreeParameter>& jp_free, const std::string& who) {
  Problem q;
  q.base = pair.base, q.replay_work = pair.replay_work, q.max_kp_ratio = pair.max_kp_ratio;
  std::vector<FreeParameter*> origin;  // q.free[i] is a copy of *origin[i]
  for (std::size_t s = 0; s < shared.size(); ++s)
    if (shared[s].applies(k)) q.free.push_back(jp_free[s]), origin.push_back(&jp_free[s]);
  for (FreeParameter& f : pair.free) {
    const bool taken = std::any_of(shared.begin(), shared.end(),
                                   [&](const SharedParameter& sp) { return sp.param == f.param && sp.applies(k); });
    if (!taken) q.free.push_back(f), origin.push_back(&f);
  }
  std::vector<std::string> notes;
  try {
    notes = bound_replay_work(q);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("pairs[" + std::to_string(k) + "]." + e.what());
  }
  for (std::size_t i = 0; i < q.free.size(); ++i) *origin[i] = q.free[i];
  pair.max_kp_ratio = q.max_kp_ratio;
  for (std::string& n : notes) n = who + ": " + n;
  return notes;
}

// `phi_f shared by "A-A", "A-wall"` (pairs without a name: by their number, 1-based).
std::string shared_name(const SharedParameter& sp, const std::vector<std::string>& names) {
  std::string s = std::string(param_symbol(sp.param)) + " shared by ";
  if (names.size() <= *std::max_element(sp.pairs.begin(), sp.pairs.end())) s += "pairs ";
  for (std::size_t i = 0; i < sp.pairs.size(); ++i) {
    const std::size_t k = sp.pairs[i];
    s += (i ? ", " : "") + (k < names.size() ? "\"" + names[k] + "\"" : std::to_string(k + 1));
  }
  return s;
}

}  // namespace

bool SharedParameter::applies(std::size_t k) const {
  return pairs.empty() || std::find(pairs.begin(), pairs.end(), k) != pairs.end();
}

JointProblem joint_problem(const std::vector<Problem>& given, const std::vector<SharedParameter>& shared,
                           const std::vector<std::string>& names) {
  const auto pair_name = [&](std::size_t k) {
    return k < names.size() ? "pair \"" + names[k] + "\"" : "pair " + std::to_string(k + 1);
  };
  if (given.empty()) throw std::invalid_argument("pairs: no pair to fit");
  for (std::size_t s = 0; s < shared.size(); ++s)
    for (std::size_t t = 0; t < s; ++t)
      for (std::size_t k = 0; k < given.size(); ++k)
        if (shared[s].param == shared[t].param && shared[s].applies(k) && shared[t].applies(k))
          throw std::invalid_argument("shared[" + std::to_string(s) + "]: pair " + std::to_string(k + 1) + " shares " +
                                      param_symbol(shared[s].param) + " already in shared[" + std::to_string(t) + "]");
  JointProblem j;
  j.shared = shared;
  for (const Problem& p : given) j.pairs.push_back(resolved(p));
  Problem& jp = j.problem;
  jp.base = j.pairs[0].base;
  jp.m_eff = j.pairs[0].m_eff;
  for (std::size_t s = 0; s < shared.size(); ++s) {
    jp.free.push_back(shared_free(j.pairs, shared[s], s));
    jp.names.push_back(shared[s].pairs.empty() ? "" : shared_name(shared[s], names));
  }
  j.notes.resize(j.pairs.size());
  for (std::size_t k = 0; k < j.pairs.size(); ++k) j.notes[k] = bound_pair_work(j.pairs[k], k, shared, jp.free, pair_name(k));
  std::vector<PairLaws::Pair> laws;
  for (std::size_t k = 0; k < j.pairs.size(); ++k) {
    const Problem& p = j.pairs[k];
    PairLaws::Pair pl{p.base, {}, p.derive, p.m_eff, p.max_kp_ratio};
    j.coords.emplace_back(), j.params.emplace_back();
    const auto shares = [&](Param q) {
      return std::any_of(shared.begin(), shared.end(), [&](const SharedParameter& sp) { return sp.param == q && sp.applies(k); });
    };
    for (std::size_t s = 0; s < shared.size(); ++s) {
      if (!shared[s].applies(k)) continue;
      pl.coords.push_back({s, shared[s].param});
      if (!free_of(p, shared[s].param))
        j.notes[k].push_back("pair " + std::to_string(k + 1) + " does not free " + param_symbol(shared[s].param) +
                          ": it takes the shared value, fitted to the other pairs' data with its own");
    }
    for (const FreeParameter& f : p.free) {
      if (shares(f.param)) continue;
      pl.coords.push_back({jp.free.size(), f.param});
      jp.free.push_back(f);
      jp.names.push_back(std::string(param_symbol(f.param)) + " of " + pair_name(k));
    }
    for (const auto& [c, q] : pl.coords) j.coords.back().push_back(c), j.params.back().push_back(q);
    for (const auto& r : p.residuals) jp.residuals.push_back(std::make_shared<PairResidual>(r, k));
    // A continuum search first when any pair replays (fit/multifidelity.hpp); a pair that does not
    // is its own continuum.
    for (const auto& r : p.continuum.empty() ? p.residuals : p.continuum)
      jp.continuum.push_back(std::make_shared<PairResidual>(r, k));
    jp.threads = std::max(jp.threads, p.threads);
    jp.f0_available = jp.f0_available && p.f0_available;
    laws.push_back(std::move(pl));
  }
  const bool replay = std::any_of(j.pairs.begin(), j.pairs.end(), [](const Problem& p) { return !p.continuum.empty(); });
  if (!replay) jp.continuum.clear();
  j.map = std::make_shared<PairLaws>(std::move(laws));
  jp.joint = j.map;
  return j;
}

namespace {

template <class T>
std::vector<T> pick(const std::vector<T>& v, const std::vector<std::size_t>& idx) {
  std::vector<T> out;
  for (std::size_t i : idx) out.push_back(i < v.size() ? v[i] : T{});
  return out;
}

std::vector<std::vector<double>> pick2(const std::vector<std::vector<double>>& m, const std::vector<std::size_t>& rows,
                                       const std::vector<std::size_t>& cols) {
  std::vector<std::vector<double>> out;
  for (std::size_t r : rows)
    if (r < m.size()) out.push_back(pick(m[r], cols));
  return out;
}

// The joint uncertainty restricted to pair k's coordinates (rows of its data in the Jacobian);
// χ², dof and the singular values stay the joint fit's: the intervals come from it.
Uncertainty restrict(const Uncertainty& u, const std::vector<std::size_t>& c, const std::vector<std::size_t>& rows) {
  Uncertainty out = u;
  out.std = pick(u.std, c);
  out.correlation = pick2(u.correlation, c, c);
  out.covariance = pick2(u.covariance, c, c);
  out.jacobian = pick2(u.jacobian, rows, c);
  out.degeneracies.clear();
  for (const Degeneracy& d : u.degeneracies) {
    Degeneracy e = d;
    e.direction = pick(d.direction, c);
    if (std::any_of(e.direction.begin(), e.direction.end(), [](double w) { return std::fabs(w) > 1e-3; }))
      out.degeneracies.push_back(std::move(e));
  }
  return out;
}

}  // namespace

std::vector<FitResult> split_result(const JointProblem& j, const FitResult& joint) {
  std::vector<model::LawParams> laws;
  j.map->laws(joint.values, laws, nullptr);
  std::vector<FitResult> out;
  std::size_t first = 0;  // pair k's data: joint residuals [first, first + size)
  for (std::size_t k = 0; k < j.pairs.size(); ++k) {
    const Problem& p = j.pairs[k];
    const std::vector<std::size_t>& c = j.coords[k];
    FitResult r;
    r.params = j.params[k];
    r.values = pick(joint.values, c);
    r.bounds = pick(joint.bounds, c);
    r.k1_hertz = hertz_k1(p);
    r.law = laws[k];
    r.converged = joint.converged;
    r.evaluations = joint.evaluations;
    r.objective = 0.0;
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < p.residuals.size(); ++i) {
      ResidualReport rr = joint.residuals.at(first + i);
      rr.method = p.residuals[i]->method(r.law);
      r.objective += rr.weighted * rr.weighted;
      if (!rr.method.empty() && std::find(r.methods.begin(), r.methods.end(), rr.method) == r.methods.end())
        r.methods.push_back(rr.method);
      r.residuals.push_back(std::move(rr));
      rows.push_back(first + i);
    }
    first += p.residuals.size();
    r.uncertainty = restrict(joint.uncertainty, c, rows);
    r.profiles = joint.profiles;
    r.profiles.intervals = pick(joint.profiles.intervals, c);
    r.warnings = joint.warnings;
    r.warnings.insert(r.warnings.end(), j.notes[k].begin(), j.notes[k].end());
    r.optimizer = joint.optimizer;
    for (Basin& b : r.optimizer.basins) b.values = b.values.empty() ? b.values : pick(b.values, c);
    r.delta_star = model::delta_star(r.law);
    if (std::isfinite(p.m_eff)) {
      r.contact_time_kp = model::contact_period(p.m_eff, r.law.kp);
      r.dem_time_step = r.contact_time_kp / 50.0;
    }
    const auto sane = sanity_warnings(p, r.law, r.dem_time_step);
    r.warnings.insert(r.warnings.end(), sane.begin(), sane.end());
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace luding::fit
