#include "modsynth/batch/batch_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "modsynth/batch/summary_log.hpp"
#include "modsynth/geometry/triangle_mesh.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/task_reader.hpp"
#include "modsynth/task/text_file.hpp"

namespace modsynth::batch {
namespace fs = std::filesystem;

bool BatchOptions::IsValid(std::string* why) const {
  if (out_root.empty()) return *why = "no output root", false;
  if (shards < 1 || shard < 0 || shard >= shards) return *why = "the shard must be I/N with 0 <= I < N", false;
  if (jobs < 1) return *why = "jobs must be >= 1", false;
  return true;
}

std::vector<std::string> readTaskList(const std::string& list_file) {
  std::istringstream in(task::readTextFile(list_file, "task list", task::FileLimits::task_list));
  const fs::path dir = fs::path(list_file).parent_path();
  std::vector<std::string> out;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    line = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
    out.push_back(fs::path(line).is_absolute() ? line : (dir / line).string());
  }
  if (out.empty()) throw task::InputError(list_file + ": no task files listed");
  return out;
}

std::pair<int, int> shardOf(const std::string& option) {
  auto parse = [](const std::string& text, const std::string& what) {
    std::size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || v < 0) throw task::InputError(what + ": expected a whole number >= 0, got '" + text + "'");
    return v;
  };
  int shard = 0, shards = 1;
  if (!option.empty()) {
    const auto slash = option.find('/');
    if (slash == std::string::npos) throw task::InputError("--shard: expected I/N, got '" + option + "'");
    shard = parse(option.substr(0, slash), "--shard");
    shards = parse(option.substr(slash + 1), "--shard");
  } else if (const char* id = std::getenv("SLURM_ARRAY_TASK_ID")) {
    const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
    if (count == nullptr) throw task::InputError("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    shard = parse(id, "SLURM_ARRAY_TASK_ID") - (min ? parse(min, "SLURM_ARRAY_TASK_MIN") : 0);
    shards = parse(count, "SLURM_ARRAY_TASK_COUNT");
  }
  if (shards < 1 || shard >= shards)
    throw task::InputError("shard " + std::to_string(shard) + "/" + std::to_string(shards) + ": expected 0 <= I < N");
  return {shard, shards};
}

std::string folderNameError(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name == "." || name == "..") return "is '" + name + "', which names no new folder";
  if (name.find('/') != std::string::npos) return "holds '/': a task's folder is one name inside OUTROOT";
  if (name.front() == '.') return "starts with '.' (hidden, and the form of modsynth's own staging folders)";
  if (name.size() > 200) return "is longer than 200 bytes";
  for (const unsigned char c : name)
    if (c < 0x20 || c == 0x7f) return "holds a control character";
  return "";
}

namespace {

// A task's lock, held while a process of any batch runs it (flock: released when the
// last process holding it ends, however it ends). -1: another batch has it.
int lockTask(const std::string& out_root, const std::string& name) {
  const std::string path = (fs::path(out_root) / ("." + name + ".lock")).string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot create the task's lock: " + std::strerror(errno));
  // A batch killed a moment ago still has children that its death is killing: wait for them.
  for (int attempt = 0; attempt < 40; ++attempt) {
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return fd;
    if (errno != EWOULDBLOCK && errno != EINTR) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ::close(fd);
  return -1;
}

// A folder is complete when its result.json reads and no signal cut the run short.
std::optional<results::Result> completeResult(const std::string& folder) {
  const std::string file = (fs::path(folder) / results::kResultJson).string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  try {
    results::Result r = results::parseResultJson(task::readTextFile(file, "result", task::FileLimits::result), file);
    if (r.cancelled) return std::nullopt;
    return r;
  } catch (const task::InputError&) {
    return std::nullopt;
  }
}

// The child: the task through the pipeline, its summary line, and the exit status of
// `synth` (0 solved, 3 not, 1 bad input, 2 internal error).
[[noreturn]] void runChild(const std::string& file, const std::string& folder, const BatchOptions& options,
                           const std::atomic<bool>& stop, const std::string& summary, pid_t parent) {
  // Dies with the batch (kill -9 included), at once if it is already gone.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(128 + SIGKILL);
  int code = 2;
  try {
    const task::TaskSpec task = task::readTaskFile(file, options.read);
    pipeline::Options o = pipeline::optionsFromTask(task);
    o.out_dir = folder;
    if (options.adjust) options.adjust(o);
    const double limit = options.time_limit ? options.time_limit(task) : task.solver.time_limit;
    const pipeline::Report report = pipeline::run(task, o, {}, run::Termination(limit, &stop));
    if (!report.result.cancelled) appendSummaryLine(summary, summaryLine(file, task.name, report.result));
    code = report.solved() ? 0 : 3;
  } catch (const task::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    code = 1;
  } catch (const geometry::MeshReadStopped&) {
    code = 128 + SIGUSR1;  // stopped before it began: --resume runs it again
  } catch (const std::exception& e) {
    std::fprintf(stderr, "modsynth batch: %s: internal error: %s\n", file.c_str(), e.what());
    code = 2;
  }
  std::fflush(nullptr);
  ::_exit(code);
}

}  // namespace

std::vector<TaskOutcome> runBatch(const std::vector<std::string>& task_files, const BatchOptions& options,
                                  const std::atomic<bool>& stop,
                                  const std::function<void(const BatchProgress&)>& progress) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("BatchOptions: " + why);
  const std::string summary = (fs::path(options.out_root) / "summary.jsonl").string();
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  // Every task's name, read once (each shard reads them all, so that two tasks of any
  // shards never share a result folder); a bad file is reported by its own shard.
  std::vector<std::string> names(task_files.size());
  std::vector<std::string> errors(task_files.size());
  std::map<std::string, std::vector<std::string>> files_of;
  for (std::size_t i = 0; i < task_files.size(); ++i) {
    try {
      const task::TaskSpec task = task::readTaskFile(task_files[i], options.read);
      if (const std::string name_error = folderNameError(task.name); !name_error.empty())
        throw task::InputError(task.name_where + ": the task's name " + name_error +
                               " (batch writes each task into OUTROOT/<name>/)");
      names[i] = task.name;
      files_of[names[i]].push_back(task_files[i]);
    } catch (const task::InputError& e) {
      errors[i] = e.what();
    }
  }
  std::string clashes;
  int clashing = 0;
  for (const auto& [name, files] : files_of) {
    if (files.size() < 2) continue;
    if (++clashing <= 3) {
      clashes += (clashes.empty() ? "" : "; ") + ("'" + name + "': ");
      for (std::size_t k = 0; k < files.size(); ++k) clashes += (k ? ", " : "") + files[k];
    }
  }
  if (clashing > 0)
    throw task::InputError("batch: " + std::to_string(clashing) + " task name" + (clashing > 1 ? "s are" : " is") +
                           " shared by several task files, whose results would share a folder: " + clashes +
                           (clashing > 3 ? "; and " + std::to_string(clashing - 3) + " more" : ""));
  std::error_code ec;
  fs::create_directories(options.out_root, ec);
  if (ec) throw task::InputError(options.out_root + ": cannot create: " + ec.message());

  // This shard's tasks (a bad file is reported and skipped).
  std::vector<TaskOutcome> out;
  for (std::size_t i = 0; i < task_files.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(options.shards)) != options.shard) continue;
    TaskOutcome t;
    t.file = task_files[i];
    try {
      if (!errors[i].empty()) throw task::InputError(errors[i]);
      t.name = names[i];
      t.folder = (fs::path(options.out_root) / t.name).string();
    } catch (const task::InputError& e) {
      t.kind = TaskOutcome::Kind::BadInput;
      t.error = e.what();
      std::fprintf(stderr, "%s\n", e.what());
    }
    out.push_back(std::move(t));
  }

  BatchProgress p;
  p.total = static_cast<int>(out.size());
  auto finish = [&](TaskOutcome& t) {
    ++p.done;
    p.bad += t.kind == TaskOutcome::Kind::BadInput;
    p.not_solved += !t.solved() && t.kind != TaskOutcome::Kind::BadInput;
    p.elapsed = elapsed();
    p.eta = p.done > 0 ? p.elapsed / p.done * (p.total - p.done) : 0.0;
    if (progress) progress(p);
  };
  std::set<std::string> summarized = options.resume ? summarizedTasks(summary) : std::set<std::string>{};
  struct Running {
    std::size_t index;  // into `out`
    int lock;           // the task's lock, released when it is reaped
  };
  std::map<pid_t, Running> running;
  bool forwarded = false;
  std::size_t next = 0;
  for (;;) {
    // Launch while there is room: a task resumed from a complete folder costs nothing.
    while (!stop.load() && running.size() < static_cast<std::size_t>(options.jobs) && next < out.size()) {
      TaskOutcome& t = out[next++];
      if (t.kind == TaskOutcome::Kind::BadInput) {
        finish(t);
        continue;
      }
      const int lock = lockTask(options.out_root, t.name);
      if (lock < 0) {
        t.kind = TaskOutcome::Kind::NotRun;
        t.error = "another batch is running it";
        std::fprintf(stderr, "modsynth batch: %s: another batch is running it; not run here\n", t.name.c_str());
        finish(t);
        continue;
      }
      if (options.resume) {
        if (auto done = completeResult(t.folder)) {
          ::close(lock);
          t.kind = TaskOutcome::Kind::Resumed;
          t.result = std::move(*done);
          // Another batch may have finished it while this one waited for its lock: read
          // the summary again before adding the line a crash may have cost.
          if (!summarized.count(t.name)) summarized = summarizedTasks(summary);
          if (!summarized.count(t.name)) appendSummaryLine(summary, summaryLine(t.file, t.name, t.result));
          finish(t);
          continue;
        }
      }
      std::fflush(nullptr);
      const pid_t parent = ::getpid();
      const pid_t pid = ::fork();
      if (pid < 0) {
        ::close(lock);
        t.kind = TaskOutcome::Kind::Failed;
        t.error = "cannot start a process for it";
        finish(t);
        continue;
      }
      if (pid == 0) {
        for (const auto& [other, r] : running) ::close(r.lock);  // the other tasks' locks end with their processes
        runChild(t.file, t.folder, options, stop, summary, parent);
      }
      running[pid] = {next - 1, lock};
    }
    if (running.empty() && (next >= out.size() || stop.load())) break;
    // A stop reaches the children once, as SIGUSR1: one that has its own SIGINT or
    // SIGTERM too (a terminal, Slurm) must not count two signals and leave at once.
    if (stop.load() && !forwarded) {
      for (const auto& [pid, r] : running) ::kill(pid, SIGUSR1);
      forwarded = true;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    TaskOutcome& t = out[it->second.index];
    ::close(it->second.lock);
    running.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code == 1) {
      t.kind = TaskOutcome::Kind::BadInput;
      t.error = "bad input (the message is above)";
    } else if (auto r = completeResult(t.folder); r && (code == 0 || code == 3)) {
      t.result = std::move(*r);
    } else if (const std::string file = (fs::path(t.folder) / results::kResultJson).string(); fs::exists(file, ec)) {
      t.kind = TaskOutcome::Kind::Ran;  // written, but cut short by a signal: not finished
      t.result = results::parseResultJson(task::readTextFile(file, "result", task::FileLimits::result), file);
    } else {
      t.kind = TaskOutcome::Kind::Failed;
      t.error = code >= 128 ? "killed by signal " + std::to_string(code - 128) : "internal error (exit " + std::to_string(code) + ")";
    }
    finish(t);
  }
  for (std::size_t i = next; i < out.size(); ++i)
    if (out[i].kind != TaskOutcome::Kind::BadInput) out[i].kind = TaskOutcome::Kind::NotRun;
  return out;
}

}  // namespace modsynth::batch
