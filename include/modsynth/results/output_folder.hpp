#pragma once
// The output folder of a run (docs/RESULT_FORMAT.md, "OUTDIR"): every file's name, and a
// folder that is written whole beside its target and swapped into place only when it is
// complete, so a reader (or a killed run) never sees a half-written or mixed folder.
#include <string>
#include <utility>
#include <vector>

namespace modsynth::results {

constexpr const char* kResultJson = "result.json";
std::string designUrdfName(int k);        ///< design_K.urdf
std::string designTrajectoryName(int k);  ///< design_K_trajectory.csv
std::string designPictureName(int k);     ///< design_K.svg
std::string designHrdfName(int k);        ///< design_K.hrdf
std::string designCobraName(int k);       ///< design_K.cobra.json
std::string designPartsName(int k);       ///< design_K_parts.txt
std::string designMotionName(int k);      ///< design_K_motion.csv
std::string designHtmlName(int k);        ///< design_K.html

/// The list of what a run wrote into OUTDIR (each file's name, size and content hash):
/// a folder is modsynth's to replace only when it holds exactly these files, unchanged.
constexpr const char* kManifest = ".modsynth-files";

/// FNV-1a 64 of `text` as 16 hex digits: tells a file modsynth wrote from one changed since.
std::string contentHash(const std::string& text);

/// Writes `text` to `path` through a temporary file beside it, so no reader sees half a file.
void writeFileAtomically(const std::string& path, const std::string& text);

/// Why `folder` (which exists) is not a folder of one run's files, unchanged: the first
/// file it holds that its manifest does not list as it is, and how; empty when it is.
std::string foreignContent(const std::string& folder);

class OutputFolder {
 public:
  /// Refuses (task::InputError, before anything is written) a `target` that cannot be
  /// replaced whole (`.`, a folder holding the current one, a symbolic link) or that
  /// exists and holds anything but one run's unchanged files; then makes the staging
  /// folder beside it. Staging folders left by killed runs for the same target are removed.
  explicit OutputFolder(std::string target);
  ~OutputFolder();  ///< removes the staging folder unless committed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& target() const { return target_; }
  const std::string& staging() const { return staging_; }
  /// The path of `name` in the staging folder (read back what was written).
  std::string path(const std::string& name) const;
  void write(const std::string& name, const std::string& text);
  /// Writes the manifest and puts the staging folder in place of the target in one step
  /// (the old one, if any, is removed after: only the files its manifest lists). A target
  /// that meanwhile holds something else is left alone and the result is kept beside it
  /// under a new name (task::InputError says which). Throws std::runtime_error when the
  /// file system refuses.
  void commit();

 private:
  void writeStaged(const std::string& name, const std::string& text) const;  ///< not listed in the manifest
  std::string target_;  ///< as the user gave it, for messages
  std::string place_;   ///< the folder's path without a trailing separator
  std::string staging_;
  std::vector<std::pair<std::string, std::string>> manifest_;  ///< name, "size hash"
  bool committed_ = false;
};

}  // namespace modsynth::results
