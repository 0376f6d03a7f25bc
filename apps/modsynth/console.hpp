#pragma once
// What the CLI prints: the live progress line and the tables of synth and verify.
#include <string>

#include "modsynth/pipeline/folder_check.hpp"
#include "modsynth/results/result_file.hpp"
#include "modsynth/run/progress.hpp"

namespace modsynth::cli {

/// A progress line on stderr: redrawn in place on a terminal (at most 20 times a second
/// within a stage), at most one plain line a second otherwise; nothing when quiet.
class ProgressLine {
 public:
  explicit ProgressLine(bool quiet);
  void operator()(const run::Progress& p);
  void done();  ///< ends the line on a terminal

 private:
  bool quiet_, tty_, shown_ = false;
  double last_ = -1e9;
  std::string last_stage_;
};

/// The summary synth prints on stdout.
std::string resultSummary(const results::Result& result, const std::string& result_path);

/// One line per candidate given up before any start (synth prints them on stderr).
std::string skippedCandidates(const results::Result& result);

/// The tables verify prints on stdout, and its last line.
std::string verdictTables(const pipeline::FolderVerdict& verdict, int targets);

}  // namespace modsynth::cli
