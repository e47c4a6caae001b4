#include "document.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <vca/common/error.hpp>

#include "html.hpp"

namespace vca::report {

namespace fs = std::filesystem;

namespace {
std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The folder of @p rel ("" or "stage/"), "-" when not found.
std::string folder_of(const std::string& rel) {
  if (rel.empty()) return "-";
  const auto slash = rel.rfind('/');
  return slash == std::string::npos ? "" : rel.substr(0, slash + 1);
}
}  // namespace

Document::Document(fs::path dir) : dir_(std::move(dir)) {
  if (!fs::is_directory(dir_)) throw common::InputError(dir_.string(), "", 0, "not a directory (vca report DIR)");
  run = load_json(locate({""}, "run.json"));
  mesh = load_json(locate({"mesh/", ""}, "mesh.json"));
  solve = load_json(locate({"solve/", ""}, "solve.json"));
  const std::string rj = locate({"render/", ""}, "render.json");
  render = load_json(rj);
  render_dir = folder_of(rj);
  const std::string sj = locate({"sweep/", ""}, "sweep.json");
  sweep = load_json(sj);
  sweep_dir = folder_of(sj);
  if (!sj.empty()) table = load_csv(locate({sweep_dir}, "table.csv"));
  const std::string mj = locate({"simulate/", ""}, "sim.json");
  sim = load_json(mj);
  sim_dir = folder_of(mj);
  const std::string oj = locate({"optimize/", ""}, "optimize.json");
  optimize = load_json(oj);
  optimize_dir = folder_of(oj);
  const std::string vj = locate({"verify/", ""}, "verify.json");
  verify = load_json(vj);
  verify_dir = folder_of(vj);
  verify_case = load_json(locate({"verify_case/"}, "verify.json"));
  rec_sweep = load_json(locate({"recommended/sweep/"}, "sweep.json"));
  rec_sim = load_json(locate({"recommended/simulate/"}, "sim.json"));
  if (found_.empty())
    throw common::InputError(dir_.string(), "", 0,
                             "no vca output found (run.json, sweep/sweep.json or sweep.json, verify.json, sim.json, "
                             "optimize.json, solve.json, render.json, mesh.json)");
}

std::string Document::locate(const std::vector<std::string>& folders, const std::string& file) {
  for (const auto& f : folders) {
    const std::string rel = f + file;
    if (fs::is_regular_file(dir_ / rel)) {
      if (std::find(found_.begin(), found_.end(), rel) == found_.end()) found_.push_back(rel);
      return rel;
    }
  }
  return "";
}

bool Document::exists(const std::string& rel) const { return !rel.empty() && fs::is_regular_file(dir_ / rel); }

nlohmann::json Document::load_json(const std::string& rel) {
  if (rel.empty()) return nullptr;
  try {
    return nlohmann::json::parse(read_bytes(dir_ / rel));
  } catch (const std::exception& e) {
    notes_.push_back(fmt::format("{}: not readable as JSON ({})", rel, e.what()));
    return nullptr;
  }
}

std::optional<common::CsvTable> Document::load_csv(const std::string& rel) {
  if (rel.empty()) return std::nullopt;
  try {
    return common::read_csv(dir_ / rel, common::CsvNan::Allow);  // NaN marks failed rows: gaps in charts
  } catch (const std::exception& e) {
    notes_.push_back(fmt::format("{}: not readable as CSV ({})", rel, e.what()));
    return std::nullopt;
  }
}

std::string Document::figure(const std::string& rel, const std::string& caption, const std::string& css_class) {
  if (!exists(rel)) return "";
  const std::string bytes = read_bytes(dir_ / rel);
  const auto size = html::png_size(bytes);
  if (!size) {
    notes_.push_back(fmt::format("{}: not a PNG file, left out", rel));
    return "";
  }
  images_.push_back(rel);
  if (std::find(found_.begin(), found_.end(), rel) == found_.end()) found_.push_back(rel);
  return fmt::format("<figure{}><img src=\"data:image/png;base64,{}\" width=\"{}\" height=\"{}\" data-src=\"{}\" "
                     "alt=\"{}\"><figcaption>{} <span class=\"file\">({})</span></figcaption></figure>\n",
                     css_class.empty() ? "" : fmt::format(" class=\"{}\"", css_class), html::base64(bytes),
                     size->width, size->height, html::esc(rel), html::esc(caption), html::esc(caption), html::esc(rel));
}

}  // namespace vca::report
