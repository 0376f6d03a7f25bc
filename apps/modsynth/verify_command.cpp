#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "console.hpp"
#include "modsynth/pipeline/folder_check.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/task_reader.hpp"
#include "modsynth/task/text_file.hpp"

namespace modsynth::cli {

int runVerify(const std::string& task_file, const std::string& out_dir, const task::ReadOptions& read) {
  const task::TaskSpec task = task::readTaskFile(task_file, read);
  const std::string path = (std::filesystem::path(out_dir) / results::kResultJson).string();
  const results::Result result =
      results::parseResultJson(task::readFolderFile(out_dir, results::kResultJson, "result", task::FileLimits::result), path);
  // A CoBRA task names no catalog: one other than synth's is a mistake of the command.
  if (task.cobra)
    for (const auto& d : result.designs)
      for (const auto& m : d.modules)
        if (!task.catalog.find(m))
          throw task::InputError(path + ": design " + std::to_string(d.id) + "'s module '" + m + "' is not in catalog '" +
                                 task.catalog.name + "': give verify the --catalog synth was given");
  const scene::Scene scene(task);
  const pipeline::FolderVerdict verdict = pipeline::checkFolder(task, scene, out_dir, result);
  fmt::print("{}", verdictTables(verdict, static_cast<int>(task.targets.size())));
  return verdict.first_design_solves ? 0 : 3;
}

}  // namespace modsynth::cli
