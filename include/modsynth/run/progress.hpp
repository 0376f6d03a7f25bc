#pragma once
// What a long run reports while it works (the CLI draws a progress line from it).
#include <functional>
#include <string>

namespace modsynth::run {

struct Progress {
  std::string stage;        ///< screening, seeding, nlp, ga, planning, writing
  int dof = 0;              ///< joints of the candidate being searched
  int candidate = 0;        ///< 1-based
  int candidates = 0;       ///< the race: candidates up to this level; -1: the genetic search
  int seeds_started = 0;
  double best_cost = 0.0;   ///< best seeding residual so far (0: a start reached every target)
  int designs = 0;          ///< designs found so far that reach every target (a ranking runs on)
  int segment = 0;          ///< planning: 1-based segment and their number
  int segments = 0;
  double elapsed = 0.0;     ///< s since the run started
};

using ProgressFn = std::function<void(const Progress&)>;

}  // namespace modsynth::run
