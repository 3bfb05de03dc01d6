#include "simulation/experiment/tilt_study.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <stdexcept>

#include "algorithms/common/angle.hpp"
#include "simulation/experiment/confidence.hpp"
#include "simulation/experiment/method_comparison.hpp"
#include "simulation/experiment/miss_anatomy.hpp"
#include "simulation/experiment/report_files.hpp"
#include "simulation/experiment/results.hpp"
#include "simulation/experiment/sweep.hpp"
#include "simulation/world/collimator.hpp"

namespace fidseek::sim {

namespace {

constexpr double kDegree = kPi / 180.0;

template <typename Methods>
std::vector<RunResult> sweep_methods(const Scenario& scenario, const Methods& methods,
                                     int repetitions, unsigned threads) {
  SweepSpec spec = sweep_from_scenario(scenario);
  spec.methods.assign(std::begin(methods), std::end(methods));
  spec.repetitions = repetitions;
  spec.threads = threads;
  return run_sweep(scenario, spec);
}

std::string interval(const MeanInterval& m, int digits) {
  return fixed(m.mean, digits) + " +- " + fixed(m.half_width, digits);
}

// n_f against sigma, and t_i against sigma: one line per method with its 95 % interval.
void write_gnuplot(std::ostream& out) {
  out << "# The 6DOF study's figures; run `gnuplot tilt.gp` in this folder.\n"
         "methods = \"";
  for (const mission::SearchMethod m : mission::kAllSearchMethods) {
    out << mission::to_string(m) << ' ';
  }
  out << "\"\n";
  for (const char* ext : {"png", "svg"}) {
    out << (std::string(ext) == "png" ? "set terminal pngcairo size 900,500 font \"sans,11\"\n"
                                      : "set terminal svg size 900,500 dynamic font \"sans,12\"\n");
    out << "set grid\nset key outside right\nset xlabel \"tube tilt sigma per axis (deg)\"\n"
        << "set output \"tilt-intercepted." << ext << "\"\n"
        << "set ylabel \"fiducials intercepted (of 6), mean and 95 % CI\"\nset yrange [0:6.2]\n"
        << "plot for [m=0:" << std::size(mission::kAllSearchMethods) - 1
        << "] \"ladder.dat\" using 1:(column(2+4*m)):(column(3+4*m)) with yerrorlines lw 2 "
           "title word(methods, m+1)\n"
        << "set output \"tilt-search-time." << ext << "\"\n"
        << "set ylabel \"mean search time per fiducial (s), 95 % CI\"\nset yrange [0:*]\n"
        << "plot for [m=0:" << std::size(mission::kAllSearchMethods) - 1
        << "] \"ladder.dat\" using 1:(column(4+4*m)):(column(5+4*m)) with yerrorlines lw 2 "
           "title word(methods, m+1)\n";
  }
}

// One row per rung, one column per method: the metric's mean and 95 % interval.
void write_ladder_table(std::ostream& md, const TiltStudy& study, RunMetric metric,
                        const char* label) {
  md << "| tilt sigma (deg) |";
  for (const mission::SearchMethod m : mission::kAllSearchMethods) {
    md << ' ' << mission::to_string(m) << ' ' << label << " |";
  }
  md << "\n|---|";
  for (std::size_t k = 0; k < std::size(mission::kAllSearchMethods); ++k) {
    md << "---|";
  }
  md << '\n';
  for (const TiltRung& rung : study.ladder) {
    md << "| " << fixed(rung.sigma_deg, 1) << " |";
    for (const mission::SearchMethod m : mission::kAllSearchMethods) {
      md << ' ' << interval(mean_interval(run_values(rung.results, m, metric)), 2) << " |";
    }
    md << '\n';
  }
}

// A paired change with the number of pairs: a run without a hit has no t_i, so fewer runs pair
// than either column averages.
std::string paired(const MeanInterval& d) {
  return interval(d, 2) + " (" + std::to_string(d.count) + " pairs)";
}

// The surveyed twin against the tilted world, method by method, each run paired with the run
// of the same speed and repetition there (the same world).
void write_surveyed_section(std::ostream& md, const TiltStudy& study, const std::string& heading) {
  md << '\n'
     << heading << " A surveyed artifact\n\nThe world: `" << study.surveyed_source
     << "`, the tilted world with each tube's lean measured once; the runs pair with the "
        "tilted world's (same seeds, same worlds). Change: surveyed - tilted, paired.\n\n"
        "| method | n_f tilted | n_f surveyed | n_f change | t_i (s) tilted | t_i (s) surveyed "
        "| t_i (s) change |\n|---|---|---|---|---|---|---|\n";
  for (const mission::SearchMethod m : kSurveyedMethods) {
    md << "| " << mission::to_string(m) << " |";
    for (const RunMetric metric : {RunMetric::kIntercepted, RunMetric::kMeanSearchTime}) {
      md << ' ' << interval(mean_interval(run_values(study.tilted, m, metric)), 2) << " | "
         << interval(mean_interval(run_values(study.surveyed, m, metric)), 2) << " | "
         << paired(paired_difference(study.surveyed, m, study.tilted, m, metric)) << " |";
    }
    md << '\n';
  }
}

// Where the 6DOF methods lose fiducials in the tilted world (miss_anatomy.hpp).
void write_miss_section(std::ostream& md, const Scenario& tilted, const TiltStudy& study,
                        const std::string& heading) {
  const double acceptance =
      Collimator(tilted.world.collimator, tilted.world.beam).acceptance_half_angle();
  md << '\n'
     << heading
     << " Where the 6DOF methods lose fiducials\n\nEach tube of the tilted world's runs by "
        "what came before it (after a hit the filter has measured the base's error; before the "
        "run's first hit the robot knows only its prior) and by its tilt: past "
     << fixed(acceptance / kDegree, 1)
     << " deg a tool-down beam cannot see it. The fiducials lost per run sum to the layout's count "
        "less n_f.\n";
  for (const mission::SearchMethod m : kSurveyedMethods) {
    md << "\n`" << mission::to_string(m) << "`:\n\n";
    write_miss_anatomy(md, tally_misses(study.tilted, m, acceptance));
  }
}

}  // namespace

void check_surveyed_twin(const Scenario& tilted, const Scenario& surveyed) {
  const auto differs = [&](const char* what) {
    throw ScenarioError(surveyed.source + ": its " + what + " is not " + tilted.source +
                        "'s, so its runs would not pair with the tilted ones");
  };
  const ExperimentPlan& a = tilted.experiment;
  const ExperimentPlan& b = surveyed.experiment;
  if (a.seed != b.seed) {
    differs("[experiment] seed");
  }
  if (a.speeds != b.speeds || a.heading != b.heading) {
    differs("[experiment] speeds or heading");
  }
  if (tilted.world.fiducials.size() != surveyed.world.fiducials.size() ||
      !std::equal(tilted.world.fiducials.begin(), tilted.world.fiducials.end(),
                  surveyed.world.fiducials.begin())) {
    differs("[fiducials] layout");
  }
  if (tilted.world.tube_tilt_sigma != surveyed.world.tube_tilt_sigma ||
      tilted.world.artifact_roll != surveyed.world.artifact_roll ||
      tilted.world.artifact_pitch != surveyed.world.artifact_pitch) {
    differs("[artifact] tilt");
  }
}

Scenario tilt_rung(const Scenario& tilted, double sigma_rad) {
  Scenario s = tilted;
  const double own = tilted.world.tube_tilt_sigma;
  const bool plate_tilted = tilted.world.artifact_roll != 0.0 || tilted.world.artifact_pitch != 0.0;
  if (!(own > 0.0) && plate_tilted) {
    throw ScenarioError(tilted.source +
                        ": a tilt ladder needs a tube tilt sigma to scale the "
                        "artifact's roll and pitch by");
  }
  const double scale = own > 0.0 ? sigma_rad / own : 0.0;
  s.world.tube_tilt_sigma = sigma_rad;
  s.world.artifact_roll = tilted.world.artifact_roll * scale;
  s.world.artifact_pitch = tilted.world.artifact_pitch * scale;
  return s;
}

TiltStudy run_tilt_study(const Scenario& tilted, const TiltStudyOptions& options,
                         const Scenario* surveyed) {
  TiltStudy study;
  if (surveyed != nullptr) {
    check_surveyed_twin(tilted, *surveyed);
  }
  std::cerr << "tilt: the tilted world, " << options.repetitions << " repetitions\n";
  study.tilted =
      sweep_methods(tilted, mission::kAllSearchMethods, options.repetitions, options.threads);
  if (surveyed != nullptr) {
    std::cerr << "tilt: the surveyed world, " << options.repetitions << " repetitions\n";
    study.surveyed =
        sweep_methods(*surveyed, kSurveyedMethods, options.repetitions, options.threads);
    study.surveyed_source = surveyed->source;
  }
  for (const double sigma : options.sigmas_deg) {
    std::cerr << "tilt: ladder rung " << sigma << " deg\n";
    study.ladder.push_back(TiltRung{
        sigma, sweep_methods(tilt_rung(tilted, sigma * kDegree), mission::kAllSearchMethods,
                             options.ladder_repetitions, options.threads)});
  }
  return study;
}

void write_tilt_sections(std::ostream& md, const Scenario& tilted, const TiltStudy& study,
                         const TiltStudyOptions& options, const std::string& heading,
                         const std::string& figures) {
  md << "The world: `" << tilted.source << "` (tubes leaning "
     << fixed(tilted.world.tube_tilt_sigma / kDegree, 1) << " deg per axis, the plate rolled "
     << fixed(tilted.world.artifact_roll / kDegree, 1) << " deg and pitched "
     << fixed(tilted.world.artifact_pitch / kDegree, 1) << " deg), " << options.repetitions
     << " repetitions per method and speed, paired seeds.\n\n"
     << "A beam must cross a tube's opening and its reflector, 66.7 mm below, within 5.35 mm "
        "of the axis; a tube leaning by theta puts those two discs H tan(theta) apart, so a "
        "tool-down beam sees a lens (4.9 mm wide at 5 deg) and nothing past 9.1 deg. "
        "`bayesian-6dof` searches position and the tube's lean together, tilting the tool; "
        "`spiral-6dof` is the filter's spiral repeated at five tool leans.\n\n"
     << heading << " The tilted world\n\n";
  write_method_comparison(md, {WorldRuns{"tilted", tilted.source, study.tilted}});
  write_miss_section(md, tilted, study, heading);
  md << "\n"
     << heading
     << " Against tube tilt\n\nEach rung: the tubes' lean sigma per axis, the plate's roll "
        "and pitch in proportion (0 deg is the hard world, every tube upright), "
     << options.ladder_repetitions << " repetitions per method and speed. Figures: " << figures
     << "tilt-intercepted.png, " << figures << "tilt-search-time.png (and .svg).\n\n";
  write_ladder_table(md, study, RunMetric::kIntercepted, "n_f");
  md << '\n';
  write_ladder_table(md, study, RunMetric::kMeanSearchTime, "t_i (s)");
  md << "\nPaired differences per rung (bayesian-6dof - bayesian; an interval that holds 0 "
        "is no difference the experiment resolves):\n\n| tilt sigma (deg) | n_f | t_i (s) |\n"
        "|---|---|---|\n";
  for (const TiltRung& rung : study.ladder) {
    md << "| " << fixed(rung.sigma_deg, 1) << " | "
       << interval(paired_difference(rung.results, mission::SearchMethod::kBayesian6dof,
                                     mission::SearchMethod::kBayesian, RunMetric::kIntercepted),
                   2)
       << " | "
       << interval(paired_difference(rung.results, mission::SearchMethod::kBayesian6dof,
                                     mission::SearchMethod::kBayesian, RunMetric::kMeanSearchTime),
                   2)
       << " |\n";
  }
  if (!study.surveyed.empty()) {
    write_surveyed_section(md, study, heading);
  }
}

void write_tilt_study(const std::string& folder, const Scenario& tilted, const TiltStudy& study,
                      const TiltStudyOptions& options, const std::string& command) {
  make_folder(folder);
  {
    std::ofstream csv = open_file(folder + "/runs.csv");
    write_runs_csv(csv, study.tilted);
  }
  if (!study.surveyed.empty()) {
    std::ofstream csv = open_file(folder + "/surveyed.csv");
    write_runs_csv(csv, study.surveyed);
  }
  {
    std::ofstream csv = open_file(folder + "/ladder.csv");
    std::ofstream dat = open_file(folder + "/ladder.dat");
    dat << "# sigma_deg, then per method (" << std::size(mission::kAllSearchMethods)
        << "): n_f, n_f 95 % half-width, t_i (s), t_i half-width\n";
    for (const TiltRung& rung : study.ladder) {
      csv << "# tube tilt sigma " << rung.sigma_deg << " deg\n";
      write_runs_csv(csv, rung.results);
      dat << rung.sigma_deg;
      for (const mission::SearchMethod m : mission::kAllSearchMethods) {
        const MeanInterval nf = mean_interval(run_values(rung.results, m, RunMetric::kIntercepted));
        const MeanInterval ti =
            mean_interval(run_values(rung.results, m, RunMetric::kMeanSearchTime));
        dat << ' ' << nf.mean << ' ' << nf.half_width << ' ' << ti.mean << ' ' << ti.half_width;
      }
      dat << '\n';
    }
  }
  {
    std::ofstream gp = open_file(folder + "/tilt.gp");
    write_gnuplot(gp);
  }
  std::ofstream md = open_file(folder + "/report.md");
  md << "# Search in position and tilt: the paper's future work\n\n"
     << "Written by `" << command << "`. ";
  write_tilt_sections(md, tilted, study, options, "##", "");
  if (!md) {
    throw std::runtime_error("cannot write " + folder + "/report.md");
  }
  md.close();
  if (options.plots) {
    std::string error;
    if (!render_plots(folder, error, "tilt.gp")) {
      throw std::runtime_error(error);
    }
  }
}

}  // namespace fidseek::sim
