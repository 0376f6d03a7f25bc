#pragma once
// The output folder of a run (docs/RESULT_FORMAT.md, "OUTDIR"): every file's name, and a
// folder that is written whole beside its target and swapped into place only when it is
// complete, so a reader (or a killed run) never sees a half-written or mixed folder.
#include <string>

namespace modsynth::results {

constexpr const char* kResultJson = "result.json";
std::string designUrdfName(int k);        ///< design_K.urdf
std::string designTrajectoryName(int k);  ///< design_K_trajectory.csv
std::string designPictureName(int k);     ///< design_K.svg
std::string designHrdfName(int k);        ///< design_K.hrdf
std::string designPartsName(int k);       ///< design_K_parts.txt
std::string designMotionName(int k);      ///< design_K_motion.csv
std::string designHtmlName(int k);        ///< design_K.html

/// Whether `name` is a file a run writes into OUTDIR.
bool isResultFileName(const std::string& name);

/// Writes `text` to `path` through a temporary file beside it, so no reader sees half a file.
void writeFileAtomically(const std::string& path, const std::string& text);

class OutputFolder {
 public:
  /// Refuses (task::InputError, before anything is written) a `target` that exists and
  /// is not a folder of modsynth's own files, then makes the staging folder beside it.
  /// Staging folders left by killed runs for the same target are removed.
  explicit OutputFolder(std::string target);
  ~OutputFolder();  ///< removes the staging folder unless committed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& target() const { return target_; }
  const std::string& staging() const { return staging_; }
  /// The path of `name` in the staging folder (read back what was written).
  std::string path(const std::string& name) const;
  void write(const std::string& name, const std::string& text);
  /// Puts the staging folder in place of the target in one step (the old one, if any,
  /// is removed after). Throws std::runtime_error when the file system refuses.
  void commit();

 private:
  std::string target_, staging_;
  bool committed_ = false;
};

}  // namespace modsynth::results
