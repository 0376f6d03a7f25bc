// The output folder is replaced whole only when it holds one run's unchanged files: the
// manifest, not the file names, decides; every path form either works or is refused
// before anything is written.
#include "modsynth/results/output_folder.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "modsynth/task/input_error.hpp"

namespace modsynth::results {
namespace {
namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("modsynth_outfolder_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  static void writeRun(const std::string& target, const std::string& text) {
    OutputFolder f(target);
    f.write("result.json", text);
    f.write("design_1.urdf", "<robot/>");
    f.commit();
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  fs::path root_;
};

TEST_F(OutputFolderTest, ATrailingSlashWritesTheNamedFolder) {
  writeRun((root_ / "out/").string(), "one");
  EXPECT_EQ(read(root_ / "out" / "result.json"), "one");
  writeRun((root_ / "out/").string(), "two");  // replaces its own earlier result
  EXPECT_EQ(read(root_ / "out" / "result.json"), "two");
  for (const auto& e : fs::directory_iterator(root_)) EXPECT_EQ(e.path().filename(), "out");  // no staging left
}

TEST_F(OutputFolderTest, TheCurrentFolderAndItsParentsAreRefusedBeforeAnyWrite) {
  const fs::path cwd = fs::current_path();
  fs::create_directories(root_ / "here");
  fs::current_path(root_ / "here");
  const std::vector<std::string> refused = {".", "./", "..", "../", (root_ / "here").string(), root_.string(), "/", "a/.."};
  for (const std::string& t : refused)
    EXPECT_THROW(OutputFolder{t}, task::InputError) << t;
  fs::current_path(cwd);
  EXPECT_TRUE(fs::is_empty(root_ / "here"));
}

TEST_F(OutputFolderTest, AUsersFileIsRefusedWhateverItsName) {
  const fs::path out = root_ / "out";
  fs::create_directories(out);
  std::ofstream(out / "result.json") << "mine";  // a result-like name, but not modsynth's
  EXPECT_THROW(OutputFolder{out.string()}, task::InputError);
  EXPECT_EQ(read(out / "result.json"), "mine");
}

TEST_F(OutputFolderTest, AChangedOrAddedFileIsRefused) {
  const fs::path out = root_ / "out";
  writeRun(out.string(), "one");
  std::ofstream(out / "design_7_notes.txt") << "notes";
  EXPECT_THROW(OutputFolder{out.string()}, task::InputError);
  fs::remove(out / "design_7_notes.txt");
  OutputFolder ok(out.string());  // as written: accepted again
  std::ofstream(out / "result.json") << "edited";
  EXPECT_THROW(OutputFolder{out.string()}, task::InputError);
}

TEST_F(OutputFolderTest, AFileAddedDuringTheRunIsKeptAndSoIsTheResult) {
  const fs::path out = root_ / "out";
  writeRun(out.string(), "one");
  OutputFolder f(out.string());
  f.write("result.json", "two");
  std::ofstream(out / "notes.txt") << "added while it ran";
  EXPECT_THROW(f.commit(), task::InputError);
  EXPECT_EQ(read(out / "notes.txt"), "added while it ran");
  EXPECT_EQ(read(out / "result.json"), "one");
  EXPECT_EQ(read(out.string() + ".result-" + std::to_string(::getpid()) + "/result.json"), "two");
}

TEST_F(OutputFolderTest, TwoRunsIntoOneNewFolderEndWithOneWholeResult) {
  const fs::path out = root_ / "new";
  OutputFolder a(out.string()), b(out.string());  // both find it missing
  a.write("result.json", "a");
  b.write("result.json", "b");
  a.commit();
  b.commit();  // finds a's result in place, and replaces it
  EXPECT_EQ(read(out / "result.json"), "b");
  EXPECT_EQ(foreignContent(out.string()), "");
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 1);  // no staging left
}

TEST_F(OutputFolderTest, ASymbolicLinkIsNoOutputFolder) {
  fs::create_directories(root_ / "real");
  fs::create_directory_symlink(root_ / "real", root_ / "link");
  EXPECT_THROW(OutputFolder{(root_ / "link").string()}, task::InputError);
}

}  // namespace
}  // namespace modsynth::results
