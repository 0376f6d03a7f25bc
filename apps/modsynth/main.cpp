// modsynth: the command line. Parses arguments, calls the library, maps statuses to
// exit codes (../shared/spec/RESULT_FORMAT.md): 0 done, 1 bad input or usage,
// 2 internal error, 3 ran but not fully solved.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "check_command.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/task_reader.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitInput = 1;
constexpr int kExitInternal = 2;

int runCheck(const std::string& task_file) {
  const auto task = modsynth::task::readTaskFile(task_file);
  fmt::print("{}", modsynth::cli::taskSummary(task));
  fmt::print("ok: {} is a valid task\n", task_file);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"modsynth: synthesizes task-specific modular robot arms from a task file.\n"
               "Task format: TASK_FORMAT.md; results: RESULT_FORMAT.md.",
               "modsynth"};
  app.set_version_flag("--version", "modsynth 0.1.0");
  app.require_subcommand(1);

  std::string task_file;
  CLI::App* check = app.add_subcommand("check", "Validate a task file and print a one-screen summary (exit 0 or 1)");
  check->add_option("TASK", task_file, "task file (YAML)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "modsynth: %s (see modsynth --help)\n", e.what());
    return kExitInput;
  }

  try {
    if (*check) return runCheck(task_file);
  } catch (const modsynth::task::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "modsynth: internal error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitInternal;
}
