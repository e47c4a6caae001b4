#pragma once
// All-or-nothing output. Files are written into a hidden staging directory next to the target
// directory and moved into place by commit(); if the object is destroyed without commit() (an
// exception, Ctrl-C handled by the app), the staging directory is removed and nothing of this run
// is left behind. Single files can also be written atomically (temporary + rename).
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace vca::common {

class OutputDir {
 public:
  /// @param dir the final output directory (created on commit if missing)
  explicit OutputDir(std::filesystem::path dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path inside the staging directory for a file called @p name.
  std::filesystem::path staged(const std::string& name) const;
  /// Write @p name with a callback that fills an std::ostream (binary mode).
  void write(const std::string& name, const std::function<void(std::ostream&)>& fill);
  void write_text(const std::string& name, const std::string& text);
  /// Move every staged file into the final directory (each by rename, overwriting).
  void commit();
  const std::filesystem::path& final_dir() const { return dir_; }

 private:
  void commit_files();
  std::filesystem::path dir_;
  std::filesystem::path staging_;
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
