#include "simulation/experiment/method_comparison.hpp"

#include <cstdio>
#include <utility>

#include "simulation/experiment/confidence.hpp"

namespace fidseek::sim {

namespace {

std::string interval(const MeanInterval& m, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f +- %.*f", digits, m.mean, digits, m.half_width);
  return text;
}

bool has_method(const std::vector<RunResult>& results, mission::SearchMethod m) {
  for (const RunResult& r : results) {
    if (r.spec.method == m) {
      return true;
    }
  }
  return false;
}

}  // namespace

void write_method_comparison(std::ostream& out, const std::vector<WorldRuns>& worlds) {
  using mission::SearchMethod;
  out << "| world | method | runs | n_f (of 6), mean +- 95 % CI | t_i per run (s), mean +- 95 % "
         "CI |\n|---|---|---|---|---|\n";
  for (const WorldRuns& w : worlds) {
    for (const SearchMethod m : mission::kAllSearchMethods) {
      if (!has_method(w.results, m)) {
        continue;
      }
      const MeanInterval nf = mean_interval(run_values(w.results, m, RunMetric::kIntercepted));
      const MeanInterval ti = mean_interval(run_values(w.results, m, RunMetric::kMeanSearchTime));
      out << "| " << w.name << " | " << mission::to_string(m) << " | " << nf.count << " | "
          << interval(nf, 2) << " | " << interval(ti, 2) << " |\n";
    }
  }
  // a - b on the same worlds: what each comparison isolates.
  const std::pair<SearchMethod, SearchMethod> pairs[] = {
      {SearchMethod::kStochastic, SearchMethod::kSpiral},        // the paper's claim
      {SearchMethod::kBayesian, SearchMethod::kSpiral},          // ours against the baseline
      {SearchMethod::kBayesian, SearchMethod::kStochastic},      // ours against the paper's
      {SearchMethod::kSpiralFilter, SearchMethod::kSpiral},      // what the estimation buys
      {SearchMethod::kBayesian, SearchMethod::kSpiralFilter},    // what the search buys
      {SearchMethod::kBayesian6dof, SearchMethod::kBayesian},    // what the tilt buys
      {SearchMethod::kBayesian6dof, SearchMethod::kSpiral6dof},  // the paper's 6DOF claim
      {SearchMethod::kSpiral6dof, SearchMethod::kSpiralFilter},  // tilting the spiral
  };
  out << "\nPaired differences (a - b over the runs both made on the same world, 95 % CI; an "
         "interval that excludes 0 is a difference the experiment resolves):\n\n"
         "| world | a - b | n_f | t_i (s) |\n|---|---|---|---|\n";
  for (const WorldRuns& w : worlds) {
    for (const auto& [a, b] : pairs) {
      if (!has_method(w.results, a) || !has_method(w.results, b)) {
        continue;
      }
      const MeanInterval dn = paired_difference(w.results, a, b, RunMetric::kIntercepted);
      const MeanInterval dt = paired_difference(w.results, a, b, RunMetric::kMeanSearchTime);
      out << "| " << w.name << " | " << mission::to_string(a) << " - " << mission::to_string(b)
          << " | " << interval(dn, 2) << " | " << interval(dt, 2) << " |\n";
    }
  }
}

}  // namespace fidseek::sim
