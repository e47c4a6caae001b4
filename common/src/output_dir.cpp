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
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <csignal>
#include <fcntl.h>
#include <sys/stat.h>
#include <vector>
#include <utility>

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

namespace {
std::string& default_owner() {
  static std::string o = "vca";
  return o;
}

std::string manifest_name(const std::string& owner) { return ".vca-" + owner + ".files"; }

/// The relative paths listed in a manifest (one per line); empty if there is none.
std::set<std::string> read_manifest(const fs::path& file) {
  std::set<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.insert(line);
  return out;
}

/// Every regular file under @p root, relative, skipping the entries named in @p skip at the top.
std::vector<std::string> files_under(const fs::path& root, const std::set<std::string>& skip_top = {}) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return out;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::path rel = fs::relative(it->path(), root);
    if (it.depth() == 0 && skip_top.count(rel.string())) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() || it->is_symlink()) out.push_back(rel.generic_string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// A staging directory "<prefix><pid>.<n>" whose process no longer runs.
bool orphaned(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return false;
  const std::string rest = name.substr(prefix.size());
  const std::string digits = rest.substr(0, rest.find('.'));
  char* end = nullptr;
  const long pid = std::strtol(digits.c_str(), &end, 10);
  if (pid <= 0 || end == nullptr || *end != '\0') return false;
  if (pid == static_cast<long>(::getpid())) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}
}  // namespace

void OutputDir::set_default_owner(const std::string& owner) { default_owner() = owner; }

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)), owner_(default_owner()) {
  check_output_target(dir_);
  // "out/" names the directory "out" (a trailing separator leaves an empty file name).
  dir_ = dir_.lexically_normal();
  if (dir_.filename().empty() && dir_.has_parent_path()) dir_ = dir_.parent_path();
  const fs::path parent = dir_.has_parent_path() ? dir_.parent_path() : fs::path(".");
  std::error_code ec;
  // The parents that do not exist yet are created now and removed again if the run fails.
  {
    std::vector<fs::path> missing;
    for (fs::path a = parent; !a.empty() && !fs::exists(a, ec); a = a.parent_path()) {
      missing.push_back(a);
      if (a == a.parent_path()) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      fs::create_directory(*it, ec);
      if (ec)
        throw InputError("", "-o", 0, fmt::format("cannot create output directory '{}': {}", it->string(), ec.message()));
      created_parents_.push_back(*it);
    }
  }
  const std::string name = dir_.filename().string();
  const std::string sibling_prefix = fmt::format(".{}.staging-", name), inner_prefix = ".vca-staging-";
  // Staging directories of killed runs into the same target.
  for (const auto& [where, prefix] : {std::pair{parent, sibling_prefix}, std::pair{dir_, inner_prefix}})
    if (fs::is_directory(where, ec))
      for (const auto& e : fs::directory_iterator(where, ec))
        if (e.is_directory(ec) && orphaned(e.path().filename().string(), prefix)) fs::remove_all(e.path(), ec);
  // A target on another file system than its parent (a mount point) cannot be exchanged:
  // stage inside it.
  struct stat st_dir {}, st_parent {};
  in_place_ = ::stat(dir_.c_str(), &st_dir) == 0 && ::stat(parent.c_str(), &st_parent) == 0 &&
              st_dir.st_dev != st_parent.st_dev;
  // The current directory or one of its ancestors ("-o ."): never swapped away under the shell.
  if (!in_place_ && fs::exists(dir_, ec)) {
    const fs::path target = fs::canonical(dir_, ec);
    for (fs::path c = fs::current_path(ec); !ec && !c.empty(); c = c.parent_path()) {
      if (c == target) in_place_ = true;
      if (c == c.parent_path()) break;
    }
  }
  staging_ = in_place_ ? dir_ / fmt::format("{}{}", inner_prefix, unique_suffix())
                       : parent / fmt::format("{}{}", sibling_prefix, unique_suffix());
  fs::create_directories(staging_, ec);
  if (ec) throw InputError("", "-o", 0, fmt::format("cannot create '{}': {}", staging_.string(), ec.message()));
  std::lock_guard lock(g_live_mutex);
  live_staging().insert(staging_.string());
}

OutputDir::~OutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!committed_)
    for (auto it = created_parents_.rbegin(); it != created_parents_.rend(); ++it) fs::remove(*it, ec);  // if empty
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

std::vector<std::string> OutputDir::written() const {
  if (committed_) return written_;
  std::vector<std::string> w = files_under(staging_);
  w.erase(std::remove(w.begin(), w.end(), manifest_name(owner_)), w.end());
  return w;
}

void OutputDir::commit() {
  if (committed_) return;
  try {
    // The manifest of this run, written into the staging directory with the outputs.
    const std::vector<std::string> files = written();
    written_ = files;
    std::string list;
    for (const auto& f : files) list += f + "\n";
    write_text(manifest_name(owner_), list);
    if (in_place_) commit_in_place();
    else commit_exchange();
  } catch (const fs::filesystem_error& e) {
    throw InputError("", "-o", 0, fmt::format("cannot move the outputs into '{}': {}", dir_.string(), e.code().message()));
  }
  committed_ = true;
}

// The target does not exist: one rename. It exists: carry over what this run neither replaces
// nor drops as stale, then exchange the two directories in one step.
void OutputDir::commit_exchange() {
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    fs::rename(staging_, dir_);
    return;
  }
  const std::set<std::string> stale = read_manifest(dir_ / manifest_name(owner_));
  const std::set<std::string> replaced(written_.begin(), written_.end());
  for (const auto& rel : files_under(dir_)) {
    if (replaced.count(rel) || stale.count(rel) || rel == manifest_name(owner_)) continue;
    const fs::path from = dir_ / rel, to = staging_ / rel;
    fs::create_directories(to.parent_path());
    fs::create_hard_link(from, to, ec);
    if (ec) fs::copy(from, to, fs::copy_options::copy_symlinks, ec);
    if (ec) throw InputError("", "-o", 0, fmt::format("cannot keep '{}' in the new outputs: {}", from.string(), ec.message()));
  }
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging_, ec);  // now the old contents
    return;
  }
  // No exchange on this file system: the old directory aside, the new one in, the old removed
  // (a crash in between leaves the old outputs beside the target as a hidden directory).
  const fs::path old = dir_.parent_path() / fmt::format(".{}.old-{}", dir_.filename().string(), unique_suffix());
  fs::rename(dir_, old);
  fs::rename(staging_, dir_);
  fs::remove_all(old, ec);
}

// Inside a mount point: every file renamed into place (atomic each), the stale files of the
// previous run of the same command removed, the manifest last.
void OutputDir::commit_in_place() {
  std::error_code ec;
  const std::set<std::string> stale = read_manifest(dir_ / manifest_name(owner_));
  for (const auto& rel : written_) {
    const fs::path target = dir_ / rel;
    fs::create_directories(target.parent_path());
    fs::rename(staging_ / rel, target);
  }
  const std::set<std::string> now(written_.begin(), written_.end());
  for (const auto& rel : stale)
    if (!now.count(rel)) fs::remove(dir_ / rel, ec);
  fs::rename(staging_ / manifest_name(owner_), dir_ / manifest_name(owner_));
  fs::remove_all(staging_, ec);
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
