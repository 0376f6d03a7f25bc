#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/synth/partial_task_generator.hpp"
#include "modsynth/task/input_error.hpp"

namespace modsynth::cli {

int runGenTasks(synth::GeneratorOptions options, int count, const std::string& dir, int infeasible, bool two_region,
                bool hebi) {
  if (hebi && (two_region || infeasible > 0 || options.spheres > 0))
    throw task::InputError("gen-tasks: --catalog hebi-x makes feasible tasks without spheres only");
  if (options.alphabet && !hebi) throw task::InputError("gen-tasks: --alphabet needs --catalog hebi-x");
  if (options.brackets && !options.alphabet) throw task::InputError("gen-tasks: --brackets needs --alphabet");
  if (options.base_grid && !options.alphabet) throw task::InputError("gen-tasks: --base-grid needs --alphabet");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw task::InputError(dir + ": cannot create directory: " + ec.message());
  const std::uint64_t first = options.seed;
  for (int i = 0; i < count; ++i) {
    options.seed = first + static_cast<std::uint64_t>(i);
    std::string name = options.spheres > 0
                           ? fmt::format("gen-{}dof-{}pt-{}sph-r{:g}", options.dof, options.points, options.spheres,
                                         options.sphere_radius)
                           : fmt::format("gen-{}dof-{}pt", options.dof, options.points);
    if (hebi)
      name = fmt::format("gen-hebi-{}{}{}dof-{}pt", options.alphabet ? (options.brackets ? "alphab-" : "alpha-") : "",
                         options.base_grid ? "grid-" : "", options.dof, options.points);
    if (two_region) name += "-2region";
    else if (infeasible > 0) name += fmt::format("-{}inf", infeasible);
    name += fmt::format("-s{}", options.seed);
    const std::filesystem::path base = std::filesystem::path(dir) / name;
    if (two_region || infeasible > 0) {
      const auto t = synth::generatePartialTask({options, infeasible, two_region}, name);
      results::writeFileAtomically(base.string() + ".yaml", t.yaml);
      results::writeFileAtomically(base.string() + ".truth.json", t.truth);
    } else {
      const auto t = hebi ? synth::generateHebiTask(options, name) : synth::generateDhTask(options, name);
      results::writeFileAtomically(base.string() + ".yaml", t.yaml);
    }
    fmt::print("{}.yaml\n", base.string());
  }
  return 0;
}

}  // namespace modsynth::cli
