// What `ludingcal fit` shows on stderr while it works and when a fit ends.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "io/fit_result.hpp"
#include "run.hpp"

namespace luding::cli {

// Progress on stderr, at most every 0.2 s: stage, evaluations, best objective. Overwritten in
// place with \r on a terminal; a log gets no progress lines (only the summary).
std::function<std::function<void(const fit::Progress&)>(long)> fit_progress(const OutputOptions& out) {
  if (out.quiet || !stderr_is_terminal()) return {};
  return [](long budget) {
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    return std::function<void(const fit::Progress&)>([last, budget](const fit::Progress& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - *last < std::chrono::milliseconds(200) && p.evaluations < budget) return;
      *last = now;
      std::fprintf(stderr, "\rfit: %-40.40s evaluations %6ld/%ld  best objective %.6g   ", p.stage.c_str(),
                   p.evaluations, budget, p.best);
    });
  };
}

std::function<void(const fit::FitResult&, const std::string&)> fit_done(const OutputOptions& out) {
  if (out.quiet) return {};
  return [](const fit::FitResult& r, const std::string& pair) {
    if (!pair.empty()) std::cerr << "fit: pair \"" << pair << "\" in the joint fit (shared parameters first):\n";
    std::fprintf(stderr, "%sfit: %s after %ld evaluations, objective %.6g, %.3f s\n",
                 stderr_is_terminal() ? "\r\033[K" : "", r.converged ? "converged" : "NOT converged", r.evaluations,
                 r.objective, r.optimizer.seconds);
    std::cerr << io::fit_table(r);
  };
}

}  // namespace luding::cli
