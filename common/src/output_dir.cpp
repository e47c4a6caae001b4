#include <vca/common/output_dir.hpp>

#include <vca/common/error.hpp>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <unistd.h>

#include <fmt/format.h>

namespace fs = std::filesystem;

namespace vca::common {

namespace {
std::mutex g_live_mutex;
std::set<std::string>& live_staging() {
  static std::set<std::string> s;
  return s;
}

std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  return fmt::format("{}.{}", static_cast<long>(::getpid()), counter++);
}
}  // namespace

void check_output_target(const fs::path& dir) {
  if (dir.empty()) throw InputError("", "-o", 0, "the output directory is empty: give a directory name");
  for (const auto& part : dir)
    if (part.string().size() > 255)
      throw InputError("", "-o", 0,
                       fmt::format("the name '{}' is {} bytes long, above the file-system limit of 255",
                                   clip(part.string(), 60), part.string().size()));
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError("", "-o", 0, fmt::format("cannot use '{}': {}", clip(dir.string(), 200), ec.message()));
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError("", "-o", 0,
                     fmt::format("'{}' exists and is not a directory: give a directory name", clip(dir.string(), 200)));
  // The nearest ancestor that exists must be a directory (else create_directories fails late).
  for (fs::path a = dir.parent_path(); !a.empty(); a = a.parent_path()) {
    const fs::file_status sa = fs::status(a, ec);
    if (ec && ec != std::errc::no_such_file_or_directory)
      throw InputError("", "-o", 0, fmt::format("cannot use '{}': {}", clip(a.string(), 200), ec.message()));
    if (fs::exists(sa)) {
      if (!fs::is_directory(sa))
        throw InputError("", "-o", 0, fmt::format("'{}' is not a directory", clip(a.string(), 200)));
      break;
    }
    if (a == a.parent_path()) break;
  }
}

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)) {
  check_output_target(dir_);
  const fs::path parent = dir_.has_parent_path() ? dir_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec)
    throw InputError("", "-o", 0,
                     fmt::format("cannot create output directory '{}': {}", parent.string(), ec.message()));
  staging_ = parent / fmt::format(".{}.staging-{}", dir_.filename().string(), unique_suffix());
  fs::create_directories(staging_, ec);
  if (ec)
    throw InputError("", "-o", 0,
                     fmt::format("cannot create '{}': {}", staging_.string(), ec.message()));
  std::lock_guard lock(g_live_mutex);
  live_staging().insert(staging_.string());
}

OutputDir::~OutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  std::lock_guard lock(g_live_mutex);
  live_staging().erase(staging_.string());
}

fs::path OutputDir::staged(const std::string& name) const { return staging_ / name; }

void OutputDir::write(const std::string& name, const std::function<void(std::ostream&)>& fill) {
  const fs::path p = staged(name);
  fs::create_directories(p.parent_path());
  errno = 0;
  std::ofstream out(p, std::ios::binary);
  if (!out) throw InputError("", "-o", 0, fmt::format("cannot write '{}': {}", p.string(), std::strerror(errno)));
  fill(out);
  out.flush();
  // A full disk or a quota: the run's outputs cannot be written; the staging is removed.
  if (!out) throw InputError("", "-o", 0, fmt::format("error while writing '{}': {}", p.string(), std::strerror(errno)));
}

void OutputDir::write_text(const std::string& name, const std::string& text) {
  write(name, [&](std::ostream& o) { o << text; });
}

void OutputDir::commit() {
  if (committed_) return;
  try {
    commit_files();
  } catch (const fs::filesystem_error& e) {
    throw InputError("", "-o", 0, fmt::format("cannot move the outputs into '{}': {}", dir_.string(), e.code().message()));
  }
  committed_ = true;
}

void OutputDir::commit_files() {
  fs::create_directories(dir_);
  // Move files (recursively) into place; each rename is atomic on one filesystem.
  for (auto it = fs::recursive_directory_iterator(staging_); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path rel = fs::relative(it->path(), staging_);
    const fs::path target = dir_ / rel;
    if (it->is_directory()) {
      fs::create_directories(target);
    } else {
      fs::create_directories(target.parent_path());
      fs::rename(it->path(), target);
    }
  }
}

void write_file_atomic(const fs::path& path, const std::function<void(std::ostream&)>& fill) {
  const fs::path tmp = path.parent_path() / fmt::format(".{}.tmp-{}", path.filename().string(), unique_suffix());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(tmp.string(), "", 0, fmt::format("cannot write: {}", std::strerror(errno)));
    fill(out);
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(tmp.string(), "", 0, fmt::format("error while writing: {}", std::strerror(errno)));
    }
  }
  fs::rename(tmp, path);
}

void remove_all_staging_dirs() noexcept {
  // Called from a signal handler path in the app: best effort, no allocation guarantees.
  std::error_code ec;
  for (const auto& s : live_staging()) fs::remove_all(s, ec);
}

}  // namespace vca::common
