// case_check: run one case file through the vca executable and compare scalars of its output JSON
// with the case's expected.json (docs/case-format.md, "Case tests"; docs/validation.md, "Case tests").
//
//   case_check --vca EXE --case CASE.toml --expected CASE.expected.json --out DIR
//       runs `EXE <command> CASE -o DIR <args...>` (command and args from the expected file), then
//       compares DIR/<output> (solve.json or sweep.json) with the expected values;
//   case_check --expected CASE.expected.json --json OUTPUT.json
//       compares an existing output only;
//   case_check --missing-expected CASE.toml
//       reports a case file without an expected file (always fails).
//
// Prints, per quantity: the JSON pointer, expected, got, relative error, tolerance, PASS/FAIL.
// Exit codes: 0 all within tolerance; 1 a mismatch or a missing key; 2 bad usage or a bad expected
// file; 3 vca failed (its exit code is printed).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Quantity {
  std::string key;  ///< JSON pointer into the output, e.g. /coils/1/psi_Wb
  double expected = 0;
  double rel_tol = 0, abs_tol = 0;
  std::string basis, reference;
};

struct Expected {
  std::string command = "solve";
  std::vector<std::string> args;
  std::string output;
  std::vector<Quantity> quantities;
};

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw BadInput("cannot open " + p.string());
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw BadInput(p.string() + ": " + e.what());
  }
}

void only_keys(const json& j, const std::set<std::string>& allowed, const std::string& where) {
  for (const auto& [k, v] : j.items())
    if (!allowed.count(k)) throw BadInput(where + ": unknown key '" + k + "'");
}

Expected parse_expected(const fs::path& file) {
  const json j = read_json(file);
  const std::string f = file.string();
  if (!j.is_object()) throw BadInput(f + ": not a JSON object");
  only_keys(j, {"description", "command", "args", "output", "quantities"}, f);
  Expected e;
  if (j.contains("command")) e.command = j.at("command").get<std::string>();
  if (e.command != "solve" && e.command != "sweep")
    throw BadInput(f + ": command must be \"solve\" or \"sweep\", not \"" + e.command + "\"");
  if (j.contains("args")) e.args = j.at("args").get<std::vector<std::string>>();
  e.output = j.value("output", e.command + ".json");
  if (!j.contains("quantities") || !j.at("quantities").is_array() || j.at("quantities").empty())
    throw BadInput(f + ": 'quantities' must be a non-empty array");
  for (const json& q : j.at("quantities")) {
    const std::string where = f + ": quantity " + q.value("key", std::string("?"));
    only_keys(q, {"key", "expected", "rel_tol", "abs_tol", "tolerance_basis", "reference", "note"}, where);
    Quantity x;
    try {
      x.key = q.at("key").get<std::string>();
      x.expected = q.at("expected").get<double>();
      x.rel_tol = q.value("rel_tol", 0.0);
      x.abs_tol = q.value("abs_tol", 0.0);
      x.basis = q.at("tolerance_basis").get<std::string>();
      x.reference = q.value("reference", std::string());
    } catch (const json::exception& ex) {
      throw BadInput(where + ": " + ex.what());
    }
    if (!(x.rel_tol > 0 || x.abs_tol > 0) || x.rel_tol < 0 || x.abs_tol < 0)
      throw BadInput(where + ": needs rel_tol > 0 or abs_tol > 0");
    if (x.basis.empty()) throw BadInput(where + ": tolerance_basis is empty (say where the tolerance comes from)");
    e.quantities.push_back(x);
  }
  return e;
}

/// fork + execv (no shell: paths with spaces are fine); returns the exit code, -1 on a signal.
int run(const std::vector<std::string>& argv) {
  std::cout << "$";
  for (const auto& a : argv) std::cout << " " << a;
  std::cout << std::endl;
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    execv(cargv[0], cargv.data());
    std::perror("execv");
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) throw std::runtime_error("waitpid failed");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Compare; prints the table and returns the number of failures (mismatch or missing key).
int compare(const Expected& e, const json& out, const std::string& out_name) {
  int failures = 0;
  std::printf("%-28s %16s %16s %10s %10s  %s\n", "quantity", "expected", "got", "rel.err", "tol", "");
  for (const Quantity& q : e.quantities) {
    const double tol = q.rel_tol * std::abs(q.expected) + q.abs_tol;
    const char* tol_kind = q.abs_tol > 0 ? "abs" : "rel";
    const double tol_shown = q.abs_tol > 0 ? q.abs_tol : q.rel_tol;
    json::json_pointer ptr;
    try {
      ptr = json::json_pointer(q.key);
    } catch (const json::exception& ex) {
      std::printf("%-28s bad JSON pointer: %s\n", q.key.c_str(), ex.what());
      ++failures;
      continue;
    }
    if (!out.contains(ptr) || !out.at(ptr).is_number()) {
      std::printf("%-28s %16.9g %16s %10s %10.2e  FAIL: %s in %s\n", q.key.c_str(), q.expected, "-", "-", tol_shown,
                  out.contains(ptr) ? "not a number" : "missing key", out_name.c_str());
      ++failures;
      continue;
    }
    const double got = out.at(ptr).get<double>();
    const double diff = std::abs(got - q.expected);
    const double rel = q.expected != 0 ? diff / std::abs(q.expected) : diff;
    const bool ok = std::isfinite(got) && diff <= tol;
    std::printf("%-28s %16.9g %16.9g %10.2e %6s %.1e  %s\n", q.key.c_str(), q.expected, got, rel, tol_kind, tol_shown,
                ok ? "ok" : "FAIL");
    std::printf("    tolerance: %s\n", q.basis.c_str());
    if (!q.reference.empty()) std::printf("    reference: %s\n", q.reference.c_str());
    if (!ok) ++failures;
  }
  return failures;
}

int usage() {
  std::cerr << "usage: case_check --vca EXE --case CASE.toml --expected EXPECTED.json --out DIR\n"
               "       case_check --expected EXPECTED.json --json OUTPUT.json\n"
               "       case_check --missing-expected CASE.toml\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(), 0;
    if (a.rfind("--", 0) != 0 || i + 1 >= argc) return usage();
    opt[a.substr(2)] = argv[++i];
  }
  try {
    if (opt.count("missing-expected")) {
      const fs::path c = opt["missing-expected"];
      std::cerr << "case_check: " << c.string() << " has no expected file "
                << (c.parent_path() / (c.stem().string() + ".expected.json")).string()
                << ": every case file is a test (docs/case-format.md, \"Case tests\")\n";
      return 1;
    }
    if (!opt.count("expected")) return usage();
    const Expected e = parse_expected(opt["expected"]);
    fs::path out_file;
    if (opt.count("json")) {
      out_file = opt["json"];
    } else {
      if (!opt.count("vca") || !opt.count("case") || !opt.count("out")) return usage();
      const fs::path dir = opt["out"];
      fs::remove_all(dir);
      fs::create_directories(dir.parent_path());
      std::vector<std::string> cmd = {opt["vca"], e.command, opt["case"], "-o", dir.string()};
      cmd.insert(cmd.end(), e.args.begin(), e.args.end());
      const auto t0 = std::chrono::steady_clock::now();
      const int code = run(cmd);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("vca %s: exit code %d, %.2f s wall\n", e.command.c_str(), code, wall);
      if (code != 0) return 3;
      out_file = dir / e.output;
    }
    const json out = read_json(out_file);
    const int failures = compare(e, out, out_file.string());
    std::printf("%s: %zu quantities, %d failed\n", out_file.string().c_str(), e.quantities.size(), failures);
    return failures == 0 ? 0 : 1;
  } catch (const BadInput& ex) {
    std::cerr << "case_check: " << ex.what() << "\n";
    return 2;
  } catch (const std::exception& ex) {
    std::cerr << "case_check: " << ex.what() << "\n";
    return 2;
  }
}
