#include "simulation/experiment/miss_anatomy.hpp"

#include <initializer_list>

#include "algorithms/common/angle.hpp"
#include "simulation/experiment/report_files.hpp"

namespace fidseek::sim {

namespace {

const char* context_name(std::size_t context) {
  switch (static_cast<TubeContext>(context)) {
    case TubeContext::kFirst:
      return "the run's first tube";
    case TubeContext::kAfterHit:
      return "after a hit";
    case TubeContext::kAfterMissBeforeAnyHit:
      return "after a miss, no hit yet";
    case TubeContext::kAfterMissSinceHit:
      return "after a miss, a hit before";
  }
  return "?";
}

}  // namespace

MissAnatomy tally_misses(const std::vector<RunResult>& results, mission::SearchMethod method,
                         double acceptance_rad) {
  MissAnatomy anatomy;
  anatomy.acceptance_rad = acceptance_rad;
  for (const RunResult& run : results) {
    if (run.spec.method != method) {
      continue;
    }
    ++anatomy.runs;
    TubeContext context = TubeContext::kFirst;
    bool hit_yet = false;
    for (const FiducialOutcome& tube : run.fiducials) {
      const bool found = tube.record.state == mission::FiducialState::kIntercepted;
      if (!found && tube.record.state != mission::FiducialState::kMissed) {
        break;  // the run ended (a fault, its time) before this tube was decided
      }
      MissCell& cell =
          anatomy.cells[static_cast<std::size_t>(context)][tube.tube_tilt > acceptance_rad ? 1 : 0];
      ++cell.tubes;
      cell.found += found ? 1 : 0;
      hit_yet = hit_yet || found;
      context = found     ? TubeContext::kAfterHit
                : hit_yet ? TubeContext::kAfterMissSinceHit
                          : TubeContext::kAfterMissBeforeAnyHit;
    }
  }
  return anatomy;
}

void write_miss_anatomy(std::ostream& md, const MissAnatomy& anatomy) {
  const std::string limit = fixed(anatomy.acceptance_rad * 180.0 / kPi, 1);
  md << "| tube | tilt (deg) | found / tubes | found | fiducials lost per run |\n"
        "|---|---|---|---|---|\n";
  for (std::size_t context = 0; context < anatomy.cells.size(); ++context) {
    for (std::size_t past = 0; past < 2; ++past) {
      const MissCell& cell = anatomy.cells[context][past];
      md << "| " << context_name(context) << " | " << (past != 0 ? "> " : "<= ") << limit << " | "
         << cell.found << " / " << cell.tubes << " | "
         << (cell.tubes > 0
                 ? fixed(100.0 * static_cast<double>(cell.found) / static_cast<double>(cell.tubes),
                         0) +
                       " %"
                 : std::string("-"))
         << " | "
         << (anatomy.runs > 0 ? fixed(static_cast<double>(cell.tubes - cell.found) /
                                          static_cast<double>(anatomy.runs),
                                      2)
                              : std::string("-"))
         << " |\n";
    }
  }
  const auto cells_of = [&](std::initializer_list<TubeContext> contexts) {
    MissCell sum;
    for (const TubeContext c : contexts) {
      for (const MissCell& cell : anatomy.cells[static_cast<std::size_t>(c)]) {
        sum.tubes += cell.tubes;
        sum.found += cell.found;
      }
    }
    return sum;
  };
  const auto line = [&](const char* when, const MissCell& cell) {
    md << "- " << when << ": " << cell.found << " / " << cell.tubes << " found, "
       << (anatomy.runs > 0 ? fixed(static_cast<double>(cell.tubes - cell.found) /
                                        static_cast<double>(anatomy.runs),
                                    2)
                            : std::string("-"))
       << " fiducials lost per run\n";
  };
  md << '\n';
  line("before the run's first hit",
       cells_of({TubeContext::kFirst, TubeContext::kAfterMissBeforeAnyHit}));
  line("after it", cells_of({TubeContext::kAfterHit, TubeContext::kAfterMissSinceHit}));
}

}  // namespace fidseek::sim
