#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/task/input_error.hpp"

namespace modsynth::cli {

int runGenTasks(synth::GeneratorOptions options, int count, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw task::InputError(dir + ": cannot create directory: " + ec.message());
  const std::uint64_t first = options.seed;
  for (int i = 0; i < count; ++i) {
    options.seed = first + static_cast<std::uint64_t>(i);
    const std::string name = options.spheres > 0
                                 ? fmt::format("gen-{}dof-{}pt-{}sph-r{:g}-s{}", options.dof, options.points,
                                               options.spheres, options.sphere_radius, options.seed)
                                 : fmt::format("gen-{}dof-{}pt-s{}", options.dof, options.points, options.seed);
    const auto t = synth::generateDhTask(options, name);
    const std::string path = (std::filesystem::path(dir) / (name + ".yaml")).string();
    results::writeFileAtomically(path, t.yaml);
    fmt::print("{}\n", path);
  }
  return 0;
}

}  // namespace modsynth::cli
