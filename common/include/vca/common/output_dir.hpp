#pragma once
// All-or-nothing output (issue 13.6). Files are written into a hidden staging directory and
// appear together on commit():
//   * the target does not exist: the staging directory, a sibling of it, is renamed to it;
//   * the target exists: the files of the target this run does not replace are hard-linked into
//     the staging directory (except those the previous run of the same command wrote, listed in
//     its manifest `.vca-<owner>.files`: stale outputs are dropped), and the two directories are
//     exchanged atomically (renameat2 RENAME_EXCHANGE), then the old one is removed;
//   * the target is a mount point (a container volume: no rename across it) or the file system
//     cannot exchange: the staging directory is made inside the target, each file is renamed into
//     place (atomic per file), the stale files of the same command are removed and the manifest
//     is written last.
// Every commit writes the manifest of its owner (the subcommand: set_default_owner). Without
// commit() (an exception, Ctrl-C handled by the app) the staging directory and every parent
// directory it created are removed and nothing of this run is left behind; a staging directory
// left by a killed run (its process gone) is removed by the next run into the same target.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace vca::common {

class OutputDir {
 public:
  /// @param dir the final output directory (created on commit if missing)
  explicit OutputDir(std::filesystem::path dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// The owner named in the manifest of every OutputDir made after this call (the app sets the
  /// subcommand's name; default "vca").
  static void set_default_owner(const std::string& owner);

  /// Path inside the staging directory for a file called @p name.
  std::filesystem::path staged(const std::string& name) const;
  /// Write @p name with a callback that fills an std::ostream (binary mode).
  void write(const std::string& name, const std::function<void(std::ostream&)>& fill);
  void write_text(const std::string& name, const std::string& text);
  /// Make the staged files the contents of the final directory (see the top of the file).
  void commit();
  /// The relative paths written, sorted (after commit: the manifest's list).
  std::vector<std::string> written() const;
  const std::filesystem::path& final_dir() const { return dir_; }

 private:
  void commit_exchange();
  void commit_in_place();
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  std::string owner_;
  bool in_place_ = false;                          ///< staging inside the target (a mount point)
  std::vector<std::filesystem::path> created_parents_;  ///< made by the constructor, deepest last
  std::vector<std::string> written_;  ///< set by commit()
  bool committed_ = false;
};

/// The checks of an output directory named on the command line (-o), made before any work:
/// not empty, not an existing file, every name component at most 255 bytes, no symlink loop, and
/// the nearest existing ancestor a directory. Throws InputError (key "-o") saying which.
void check_output_target(const std::filesystem::path& dir);

/// Write one file atomically: fill a temporary in the same directory, then rename over @p path.
void write_file_atomic(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& fill);

/// Remove staging directories of every OutputDir still alive (for a signal handler's cleanup).
void remove_all_staging_dirs() noexcept;

}  // namespace vca::common
