// A deterministic mutation fuzzer for what modsynth reads: task files (through the task
// reader and the scene), mesh files (through the mesh loader), catalogs and Timor module
// sets (corpus/catalogs, through the catalog reader and a task that uses them), batch
// task lists (*.txt), and result folders as `verify` reads them (one synth result, one
// of its files mutated).
// Each input is a corpus file (tests/fuzz/corpus) mutated by a seeded stream, so a run
// is repeatable and any finding is reproduced by its iteration number. Meant to run
// under ASan/UBSan:
//   fuzz_driver CORPUS WORKDIR [--tasks N] [--meshes N] [--catalogs N] [--lists N]
//               [--verify N] [--synth N] [--seed S] [--from I]
// A finding is a crash or sanitizer report (the process dies; WORKDIR/current.* holds
// the input), an exception other than task::InputError or geometry::MeshError (a
// library bug: exit 2 in the CLI), a hang (more than 20 s on one input), or a synth run
// that overruns its time limit by more than 2 s. Exit status: 0 nothing found, 1 findings.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "modsynth/batch/batch_runner.hpp"
#include "modsynth/geometry/triangle_mesh.hpp"
#include "modsynth/pipeline/folder_check.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/task/catalog_reader.hpp"
#include "modsynth/task/text_file.hpp"
#include "modsynth/pipeline/pipeline.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/task_reader.hpp"

namespace fs = std::filesystem;
using namespace modsynth;

namespace {

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
}

// Values that break parsers and arithmetic.
const std::vector<std::string> kNumbers = {"1e308", "-1e308", "1e-320", "nan", ".nan", ".inf", "-.inf", "0", "-0",
                                           "-1", "4294967296", "9223372036854775808", "18446744073709551616",
                                           "1000000000", "0x10", "1_000", "'1'", "!!str 5", "~", "1e6"};
const std::vector<std::string> kTokens = {"[", "]", "{", "}", ": ", "- ", "\n", "'", "\"", "!!str ", "&a ", "*a",
                                          "~", "null", ",", "#", "\t", "\\0", "type: mesh, file: meshes/cube.stl",
                                          "type: box, center: [0, 0, 0], size: [1, 1, 1]", "---\n", "? "};

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}
  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

  std::string text(std::string s) {
    const int rounds = 1 + static_cast<int>(below(4));
    for (int r = 0; r < rounds; ++r) {
      switch (below(7)) {
        case 0:  // flip a bit
          if (!s.empty()) s[below(s.size())] ^= static_cast<char>(1 << below(8));
          break;
        case 1: {  // delete a range
          const std::size_t at = below(s.size()), len = below(16);
          s.erase(at, len);
          break;
        }
        case 2: {  // a number becomes an extreme value
          static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?(e-?[0-9]+)?)");
          std::vector<std::pair<std::size_t, std::size_t>> spans;
          for (auto it = std::sregex_iterator(s.begin(), s.end(), number); it != std::sregex_iterator(); ++it)
            spans.emplace_back(it->position(), it->length());
          if (spans.empty()) break;
          const auto [at, len] = spans[below(spans.size())];
          s.replace(at, len, kNumbers[below(kNumbers.size())]);
          break;
        }
        case 3:  // insert a token
          s.insert(below(s.size() + 1), kTokens[below(kTokens.size())]);
          break;
        case 4: {  // duplicate or drop a line
          std::vector<std::string> lines;
          std::istringstream in(s);
          for (std::string l; std::getline(in, l);) lines.push_back(l);
          if (lines.empty()) break;
          const std::size_t i = below(lines.size());
          if (below(2)) lines.insert(lines.begin() + i, lines[i]);
          else lines.erase(lines.begin() + i);
          s.clear();
          for (const auto& l : lines) s += l + "\n";
          break;
        }
        case 5:  // truncate
          s.resize(below(s.size() + 1));
          break;
        default: {  // repeat a chunk (large lists, deep nesting)
          const std::size_t at = below(s.size()), len = 1 + below(40);
          const std::string chunk = s.substr(at, len);
          const std::size_t times = 1 + below(200);
          std::string rep;
          for (std::size_t k = 0; k < times; ++k) rep += chunk;
          s.insert(at, rep);
        }
      }
    }
    return s;
  }

  std::string bytes(std::string s) {
    const int rounds = 1 + static_cast<int>(below(8));
    for (int r = 0; r < rounds && !s.empty(); ++r) {
      const std::size_t at = below(s.size());
      switch (below(4)) {
        case 0: s[at] = static_cast<char>(below(256)); break;
        case 1: s.resize(at); break;
        case 2: s[at] ^= static_cast<char>(0x80); break;
        default: {  // a float field becomes NaN, infinity or huge
          const float values[] = {NAN, INFINITY, 3e38f, -3e38f};
          const float v = values[below(4)];
          if (at + 4 <= s.size()) std::memcpy(&s[at], &v, 4);
        }
      }
    }
    return s;
  }

 private:
  std::mt19937_64 rng_;
};

int g_findings = 0;
void finding(const std::string& what, const std::string& kind, long iteration) {
  ++g_findings;
  std::fprintf(stderr, "FINDING %s (iteration %ld): %s\n", kind.c_str(), iteration, what.c_str());
}

extern "C" void onHang(int) {
  const char msg[] = "FINDING hang: one input took more than 20 s (WORKDIR/current.txt says which)\n";
  (void)!write(2, msg, sizeof msg - 1);
  _exit(1);
}

// Everything `check` does with a task, and the cheap parts of `synth` before searching.
// A mesh's distance field costs a second or so under ASan, so the whole scene is built
// only when `full` (and always without meshes); otherwise each mesh is loaded as the
// scene would load it.
void exerciseTask(const task::TaskSpec& task, bool full) {
  bool meshes = false;
  for (const auto& o : task.obstacles) meshes = meshes || o.type == task::ObstacleType::Mesh;
  if (!meshes || full) {
    const scene::Scene scene(task);
  } else {
    for (const auto& o : task.obstacles)
      if (o.type == task::ObstacleType::Mesh) {
        try {
          const geometry::MeshGeometry mesh(geometry::loadTriangleMesh(o.file, {o.scale, Eigen::Matrix3d::Identity(), o.center}));
        } catch (const geometry::MeshError& e) {
          throw task::InputError(o.where + ": " + e.what());
        }
      }
  }
  // As the search lists them: a level too large to race is left to the genetic search.
  for (const int dof : synth::candidateLevels(task))
    (void)synth::levelCandidates(task, dof, task::SolverSettings::kRaceLimit);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_driver CORPUS WORKDIR [--tasks N] [--meshes N] [--synth N] [--seed S] [--from I]\n");
    return 2;
  }
  const fs::path corpus = argv[1], work = argv[2];
  long tasks = 2000, meshes = 1000, catalogs = 0, lists = 0, verifies = 0, synths = 0, from = 0;
  std::uint64_t seed = 1;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const long v = std::stol(argv[i + 1]);
    if (k == "--tasks") tasks = v;
    else if (k == "--meshes") meshes = v;
    else if (k == "--synth") synths = v;
    else if (k == "--catalogs") catalogs = v;
    else if (k == "--lists") lists = v;
    else if (k == "--verify") verifies = v;
    else if (k == "--seed") seed = static_cast<std::uint64_t>(v);
    else if (k == "--from") from = v;
  }
  std::vector<fs::path> task_files, mesh_files, catalog_files, list_files;
  for (const auto& e : fs::recursive_directory_iterator(corpus)) {
    if (!e.is_regular_file()) continue;
    if (e.path().parent_path().filename() == "catalogs") catalog_files.push_back(e.path());
    else if (e.path().extension() == ".txt") list_files.push_back(e.path());
    else (e.path().extension() == ".yaml" || e.path().extension() == ".json" ? task_files : mesh_files).push_back(e.path());
  }
  for (auto* files : {&task_files, &mesh_files, &catalog_files, &list_files}) std::sort(files->begin(), files->end());
  fs::remove_all(work);
  fs::create_directories(work);
  // The tasks find their meshes beside them, as in the corpus.
  for (const auto& m : mesh_files) writeBytes(work / fs::relative(m, corpus), readBytes(m));
  // ... and a task list finds the corpus tasks beside it.
  for (const auto& t : task_files) writeBytes(work / fs::relative(t, corpus), readBytes(t));
  std::signal(SIGALRM, onHang);

  long refused = 0, accepted = 0, mesh_refused = 0, mesh_accepted = 0, synth_runs = 0;
  std::vector<std::string> accepted_tasks;
  for (long i = from; i < tasks; ++i) {
    Mutator mut(seed * 1000003ull + static_cast<std::uint64_t>(i));
    const fs::path& base = task_files[mut.below(task_files.size())];
    const std::string text = mut.text(readBytes(base));
    const fs::path file = work / "current.yaml";
    writeBytes(file, text);
    writeBytes(work / "current.txt", "task " + std::to_string(i) + " from " + base.string() + "\n");
    alarm(20);
    try {
      const task::TaskSpec t = task::readTaskFile(file.string());
      exerciseTask(t, i % 10 == 0);
      ++accepted;
      if (static_cast<long>(accepted_tasks.size()) < synths) accepted_tasks.push_back(text);
    } catch (const task::InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      finding(e.what(), "exception", i);
      writeBytes(work / ("finding_task_" + std::to_string(i) + ".yaml"), text);
    }
    alarm(0);
  }
  for (long i = 0; i < meshes; ++i) {
    Mutator mut(seed * 7000003ull + static_cast<std::uint64_t>(i));
    const fs::path& base = mesh_files[mut.below(mesh_files.size())];
    const std::string bytes = mut.bytes(readBytes(base));
    const fs::path file = work / ("current" + base.extension().string());
    writeBytes(file, bytes);
    writeBytes(work / "current.txt", "mesh " + std::to_string(i) + " from " + base.string() + "\n");
    alarm(20);
    try {
      geometry::MeshLimits limits;
      limits.max_read_seconds = 0.5;  // assimp loops forever on some PLY files: a refusal
      const geometry::MeshGeometry mesh(geometry::loadTriangleMesh(file.string(), 1.0, limits));
      (void)mesh.pointDistance(Eigen::Vector3d(0.05, 0.05, 0.05));
      ++mesh_accepted;
    } catch (const geometry::MeshError&) {
      ++mesh_refused;
    } catch (const std::exception& e) {
      finding(e.what(), "mesh exception", i);
      writeBytes(work / ("finding_mesh_" + std::to_string(i) + base.extension().string()), bytes);
    }
    alarm(0);
  }
  long catalog_accepted = 0;
  for (long i = 0; i < catalogs && !catalog_files.empty(); ++i) {
    Mutator mut(seed * 5000011ull + static_cast<std::uint64_t>(i));
    const fs::path& base = catalog_files[mut.below(catalog_files.size())];
    const std::string text = mut.text(readBytes(base));
    writeBytes(work / "current_catalog.yaml", text);
    writeBytes(work / "current.txt", "catalog " + std::to_string(i) + " from " + base.string() + "\n");
    alarm(20);
    try {
      (void)task::loadCatalogFile((work / "current_catalog.yaml").string());
      ++catalog_accepted;
      // The catalog in use: a task of its first module's kind, read and listed.
      const bool plain = base.filename() == "dh.yaml" || base.extension() == ".json";  // dh, or a Timor module set
      const std::string task_text = plain
                                        ? "format: 1\ncatalog: current_catalog.yaml\nrobot:\n  dof: {min: 1, max: 3}\n"
                                          "targets:\n  - position: [0.3, 0.1, 0.2]\n"
                                        : "format: 1\ncatalog: current_catalog.yaml\nrobot:\n  dof: {min: 1, max: 2}\n"
                                          "  alphabet: [X8-9, X5-4, X5-9]\ntargets:\n  - position: [0.3, 0.1, 0.2]\n";
      writeBytes(work / "catalog_task.yaml", task_text);
      exerciseTask(task::readTaskFile((work / "catalog_task.yaml").string()), false);
    } catch (const task::InputError&) {
    } catch (const std::exception& e) {
      finding(e.what(), "catalog exception", i);
      writeBytes(work / ("finding_catalog_" + std::to_string(i) + ".yaml"), text);
    }
    alarm(0);
  }
  long lists_accepted = 0;
  for (long i = 0; i < lists && !list_files.empty(); ++i) {
    Mutator mut(seed * 3000017ull + static_cast<std::uint64_t>(i));
    const fs::path& base = list_files[mut.below(list_files.size())];
    const std::string text = mut.text(readBytes(base));
    // Beside the corpus tasks, so that the names it keeps resolve.
    const fs::path file = work / "current_list.txt";
    writeBytes(file, text);
    writeBytes(work / "current.txt", "list " + std::to_string(i) + " from " + base.string() + "\n");
    alarm(20);
    try {
      const auto listed = batch::readTaskList(file.string());
      ++lists_accepted;
      for (std::size_t k = 0; k < std::min<std::size_t>(listed.size(), 3); ++k) {
        try {
          (void)batch::folderNameError(task::readTaskFile(listed[k]).name);
        } catch (const task::InputError&) {
        }
      }
    } catch (const task::InputError&) {
    } catch (const std::exception& e) {
      finding(e.what(), "list exception", i);
      writeBytes(work / ("finding_list_" + std::to_string(i) + ".txt"), text);
    }
    alarm(0);
  }
  // Result folders as `verify` reads them: one synth result of a corpus task, then one
  // of its files mutated (or replaced by a link, a folder, a FIFO) per input.
  long verify_refused = 0, verify_checked = 0;
  if (verifies > 0) {
    const fs::path task_file = work / "campos-dh-3pt.yaml";
    const fs::path good = work / "verify_base";
    const task::TaskSpec t = task::readTaskFile(task_file.string());
    pipeline::Options o = pipeline::optionsFromTask(t);
    o.out_dir = good.string();
    o.synth.threads = 1;
    pipeline::run(t, o, {}, run::Termination(5.0));
    const scene::Scene scene(t);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(good))
      if (e.path().filename() != results::kManifest) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    for (long i = 0; i < verifies; ++i) {
      Mutator mut(seed * 9000049ull + static_cast<std::uint64_t>(i));
      const fs::path folder = work / "verify_current";
      fs::remove_all(folder);
      fs::copy(good, folder);
      const std::string name = names[mut.below(names.size())];
      const fs::path target = folder / name;
      switch (mut.below(8)) {
        case 0: fs::remove(target), fs::create_symlink("/etc/passwd", target); break;
        case 1: fs::remove(target), fs::create_directory(target); break;
        case 2: fs::remove(target), ::mkfifo(target.c_str(), 0644); break;
        default: writeBytes(target, mut.text(readBytes(good / name)));
      }
      writeBytes(work / "current.txt", "verify " + std::to_string(i) + ": " + name + "\n");
      alarm(20);
      try {
        const results::Result r = results::parseResultJson(
            task::readFolderFile(folder.string(), results::kResultJson, "result", task::FileLimits::result),
            (folder / results::kResultJson).string());
        (void)pipeline::checkFolder(t, scene, folder.string(), r);
        ++verify_checked;
      } catch (const task::InputError&) {
        ++verify_refused;
      } catch (const std::exception& e) {
        finding(e.what(), "verify exception", i);
      }
      alarm(0);
    }
  }
  // A few accepted tasks through the whole pipeline with a 1 s limit: no crash, no
  // overrun beyond the limit + 2 s. After the stop the best design is still written and
  // checked (its motion timed and its torques checked at every row), which takes up to
  // about 0.8 s for a 4-joint design under the sanitizers, beside other tests.
  for (std::size_t i = 0; i < accepted_tasks.size(); ++i) {
    const fs::path file = work / "current_synth.yaml";
    writeBytes(file, accepted_tasks[i]);
    writeBytes(work / "current.txt", "synth " + std::to_string(i) + "\n");
    alarm(60);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const task::TaskSpec t = task::readTaskFile(file.string());
      pipeline::Options o = pipeline::optionsFromTask(t);
      o.out_dir = (work / "synth_out").string();
      o.synth.threads = 1;
      pipeline::run(t, o, {}, run::Termination(1.0));
      ++synth_runs;
    } catch (const task::InputError&) {
      ++synth_runs;
    } catch (const std::exception& e) {
      finding(e.what(), "synth exception", static_cast<long>(i));
      writeBytes(work / ("finding_synth_" + std::to_string(i) + ".yaml"), accepted_tasks[i]);
    }
    alarm(0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > 3.0) {
      finding("took " + std::to_string(s) + " s at a 1 s limit", "synth overrun", static_cast<long>(i));
      writeBytes(work / ("finding_overrun_" + std::to_string(i) + ".yaml"), accepted_tasks[i]);
    }
  }
  std::printf("fuzz: %ld task inputs (%ld accepted, %ld refused), %ld mesh inputs (%ld accepted, %ld refused), "
              "%ld catalogs (%ld accepted), %ld task lists (%ld accepted), %ld result folders (%ld checked, %ld "
              "refused), %ld synth runs, %d findings\n",
              tasks - from, accepted, refused, meshes, mesh_accepted, mesh_refused, catalogs, catalog_accepted, lists,
              lists_accepted, verifies, verify_checked, verify_refused, synth_runs, g_findings);
  return g_findings == 0 ? 0 : 1;
}
