// The standing hostile-input corpus of issue 13: a seeded generator of mutants of the bundled
// cases, each run through the `vca` executable under a timeout and checked against the rules
//   1. the exit code is 0, 2 or 3 (4 = internal error, anything else = a signal or a crash);
//   2. the run ends before the timeout (no hang);
//   3. a run that exits non-zero leaves nothing: no output directory, no staging directory;
//   4. a run that exits 0 writes no NaN or inf into any CSV or JSON output, and no null but for
//      the keys that are null by contract when the quantity does not exist (may_be_null below).
// Mutants are made from the case text, line by line (docs/validation.md, "Hostile-input corpus"):
// delete a line, duplicate it, misspell its key, replace its value by a hostile one (nan, inf, 0,
// -1, 1e308, 1e-300, a string, an empty array, ...), scale a number by 1e-6 ... 1e6, truncate the
// file, insert garbage or a hostile [mesh] section, or give a hostile --x on the command line.
// Beside them --designs random valid [cvca] designs, which must solve (exit 0) by the same rules.
//
//   corpus_check --vca PATH --cases DIR --work DIR [--count N] [--designs D] [--seed S] [--jobs J] [--timeout T]
//                [--keep] [--list]
// Exit 0 if every mutant obeys the rules, 1 otherwise (each violation printed with the mutant's
// case file kept under --work for replay, and the command line to rerun it).
//
// The random source is std::mt19937_64 used through its raw output only (no std::*_distribution,
// whose results differ between standard libraries), so a seed names the same corpus everywhere.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Options {
  std::string vca, cases, work;
  int count = 200;
  int designs = 24;  ///< random valid [cvca] designs beside the mutants
  unsigned long long seed = 13;
  int jobs = 2;
  double timeout_s = 60;
  bool keep = false, list = false;
};

class Rng {
 public:
  explicit Rng(unsigned long long seed) : g_(seed) {}
  /// Uniform in [0, n) (n small: the modulo bias is below 1e-15).
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(g_() % n); }
  bool chance(unsigned percent) { return below(100) < percent; }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[below(v.size())]; }

 private:
  std::mt19937_64 g_;
};

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string join_lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& l : v) s += l + "\n";
  return s;
}

/// Index of '=' of a "key = value" line (not a comment, not a table header), or npos.
std::size_t assignment(const std::string& line) {
  const auto b = line.find_first_not_of(" \t");
  if (b == std::string::npos || line[b] == '#' || line[b] == '[') return std::string::npos;
  return line.find('=');
}

/// The value part of a "key = value # comment" line, without the comment.
std::string value_of(const std::string& line, std::size_t eq) {
  std::string v = line.substr(eq + 1);
  if (v.find('"') == std::string::npos) {
    const auto h = v.find('#');
    if (h != std::string::npos) v = v.substr(0, h);
  }
  return v;
}

const std::vector<std::string> hostile_values = {
    "nan", "inf", "-inf", "0", "-1", "1e308", "-1e308", "1e-300", "1e-15", "1e15", "1000000000000000",
    "\"text\"", "[]", "[1, 2]", "[nan]", "true", "{}", "1.0000001", "\"\"", "\"\xc3\xa9\xe2\x82\xac\"",
    "0.001", "1e6", "1e-6", "66", "-1e-13"};
// No 0.1: a tenth of a mesh size is an accepted mesh 100 times larger (5e5 triangles for the
// solenoid), a minute-long solve that is bounded (max_elements) but not what a corpus should pay.
const std::vector<double> scales = {1e-6, 1e-3, 0.5, 0.999999, 2, 10, 1e3, 1e6};
const std::vector<std::string> hostile_mesh = {
    "size_mm = 1e-300", "size_mm = 1e-3", "size_mm = 1e-6", "size_mm = 1e308", "max_segment_deg = 0.001",
    "max_segment_deg = 0", "grading = 1e-9", "grading = 1e9", "max_size_mm = 1e-4", "order = 3",
    "min_angle_deg = 40", "max_elements = 10", "max_elements = 1e-300"};
const std::vector<std::string> garbage = {
    "\x01\x02\x03", "= 3", "[[", "key = ", "\xef\xbb\xbf", "x = 1\nx = 2", "[case]", "[[region]]",
    "\"\xff\xfe\" = 1", std::string(300, 'a') + " = 1", "a = \"" + std::string(5000, 'b') + "\""};
const std::vector<std::string> hostile_x = {"nan", "inf", "-1", "66", "1000", "1e6", "1e-13", "0", "-0", "1e308", "abc", ""};

struct Mutant {
  std::string base;  ///< bundled case it comes from (relative path)
  std::string text;
  std::string command;  ///< mesh | solve
  std::vector<std::string> extra_args;
  std::string what;  ///< the mutations, in words
  bool must_solve = false;  ///< a random valid design: exit 0 required
};

std::string mutate_once(Rng& rng, std::vector<std::string>& lines, std::vector<std::string>& extra) {
  std::vector<std::size_t> assigns;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (assignment(lines[i]) != std::string::npos) assigns.push_back(i);
  const std::size_t op = rng.below(100);
  if (assigns.empty() || op < 8) {  // hostile [mesh] section (a second [mesh] is a TOML error: also fine)
    const std::string m = rng.pick(hostile_mesh);
    lines.push_back("[mesh]");
    lines.push_back(m);
    return "[mesh] " + m;
  }
  const std::size_t i = rng.pick(assigns);
  const std::size_t eq = assignment(lines[i]);
  std::string key = lines[i].substr(0, eq);
  key.erase(key.find_last_not_of(" \t") + 1);
  key.erase(0, key.find_first_not_of(" \t"));
  if (op < 18) {
    const std::string l = lines[i];
    lines.erase(lines.begin() + static_cast<long>(i));
    return "delete '" + l + "'";
  }
  if (op < 24) {
    lines.insert(lines.begin() + static_cast<long>(i), lines[i]);
    return "duplicate '" + key + "'";
  }
  if (op < 32) {  // misspell: drop or swap a character of the key
    std::string k = key;
    if (k.size() > 1) {
      const std::size_t p = rng.below(k.size() - 1);
      if (rng.chance(50)) k.erase(p, 1);
      else std::swap(k[p], k[p + 1]);
    }
    lines[i] = k + " =" + lines[i].substr(eq + 1);
    return "misspell '" + key + "' -> '" + k + "'";
  }
  if (op < 62) {
    const std::string v = rng.pick(hostile_values);
    lines[i] = key + " = " + v;
    return key + " = " + v;
  }
  if (op < 80) {  // scale a number (or every number of an array)
    const std::string v = value_of(lines[i], eq);
    const double f = rng.pick(scales);
    std::string out;
    bool any = false;
    for (std::size_t p = 0; p < v.size();) {
      char* end = nullptr;
      const bool starts = std::isdigit(static_cast<unsigned char>(v[p])) ||
                          ((v[p] == '-' || v[p] == '.') && p + 1 < v.size() && std::isdigit(static_cast<unsigned char>(v[p + 1])));
      if (starts && (p == 0 || !std::isalnum(static_cast<unsigned char>(v[p - 1])))) {
        const double d = std::strtod(v.c_str() + p, &end);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", d * f);
        out += buf;
        p = static_cast<std::size_t>(end - v.c_str());
        any = true;
      } else {
        out += v[p++];
      }
    }
    if (!any) {
      lines[i] = key + " = -" + v;
      return key + " negated";
    }
    lines[i] = key + " = " + out;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", f);
    return key + " x " + buf;
  }
  if (op < 86) {
    const std::string g = rng.pick(garbage);
    lines.insert(lines.begin() + static_cast<long>(rng.below(lines.size() + 1)), g);
    return "insert garbage";
  }
  if (op < 90) {  // truncate (possibly mid-line)
    std::string all = join_lines(lines);
    all.resize(rng.below(all.size() + 1));
    lines = split_lines(all);
    return "truncate";
  }
  const std::string x = rng.pick(hostile_x);
  extra = {"--x", x};
  return "--x '" + x + "'";
}

std::vector<Mutant> generate(const Options& o, const std::vector<std::pair<std::string, std::string>>& bases) {
  Rng rng(o.seed);
  std::vector<Mutant> out;
  for (int k = 0; k < o.count; ++k) {
    const auto& [name, text] = bases[static_cast<std::size_t>(k) % bases.size()];
    Mutant m;
    m.base = name;
    std::vector<std::string> lines = split_lines(text);
    const int n = 1 + static_cast<int>(rng.below(100) < 25);
    for (int j = 0; j < n; ++j) {
      const std::string w = mutate_once(rng, lines, m.extra_args);
      m.what += (m.what.empty() ? "" : "; ") + w;
    }
    m.text = join_lines(lines);
    // Most mutants are refused in milliseconds; those that are not cost a mesh or a solve.
    m.command = rng.chance(40) ? "mesh" : "solve";
    out.push_back(std::move(m));
  }
  return out;
}

/// A uniform number in [lo, hi] rounded to 0.01 (from the raw generator: portable).
double uniform(Rng& rng, double lo, double hi) {
  return std::round((lo + (hi - lo) * static_cast<double>(rng.below(1000001)) / 1e6) * 100) / 100;
}

/// @p n random valid [cvca] designs (issue 13: the campaign's 220 random designs, standing): every
/// parameter in a range of real voice-coil actuators, the constraints of CvcaParams::validate
/// met by construction (r_m <= r, g > c, s <= x3 + l_m), so each must solve (exit 0).
std::vector<Mutant> random_designs(Rng& rng, int n) {
  std::vector<Mutant> out;
  for (int k = 0; k < n; ++k) {
    const double r = uniform(rng, 3, 30), g = uniform(rng, 2.5, 15), l_m = uniform(rng, 8, 90), l = uniform(rng, 1, 12);
    const double r_m = rng.chance(50) ? r : uniform(rng, 0.5 * r, r);
    const double x1 = uniform(rng, 1.5, 10), x2 = uniform(rng, 1.5, 10), x3 = uniform(rng, 1.5, 10);
    const double s = std::max(0.5, std::floor(uniform(rng, 0.2, 0.95) * (x3 + l_m) * 100) / 100);
    const double J = uniform(rng, 0.5, 8);
    const int N = 100 + static_cast<int>(rng.below(900));
    Mutant m;
    m.base = "random design";
    m.command = "solve";
    m.must_solve = true;
    m.text = "[case]\nname = \"random_design\"\n\n[cvca]\n";
    for (const auto& [key, v] : std::vector<std::pair<std::string, double>>{
             {"r_mm", r}, {"g_mm", g}, {"r_m_mm", r_m}, {"l_m_mm", l_m}, {"l_mm", l}, {"c_mm", 2}, {"s_mm", s},
             {"J_A_per_mm2", J}, {"x1_mm", x1}, {"x2_mm", x2}, {"x3_mm", x3}, {"x_mm", 0}}) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s = %.2f\n", key.c_str(), v);
      m.text += buf;
    }
    m.text += "N = " + std::to_string(N) + "\ncore_material = \"steel_1010\"\nmagnet_material = \"ndfeb_n42\"\n"
              "coil_material = \"copper\"\nmagnetisation = \"" + std::string(rng.chance(50) ? "-z" : "+z") + "\"\n";
    char what[160];
    std::snprintf(what, sizeof what, "random design r %.2f g %.2f r_m %.2f l_m %.2f l %.2f s %.2f", r, g, r_m, l_m, l, s);
    m.what = what;
    out.push_back(std::move(m));
  }
  return out;
}

struct Outcome {
  int exit_code = -1;  ///< -1: killed by a signal
  int signal = 0;
  bool timed_out = false;
  double seconds = 0;
  std::vector<std::string> violations;
};

/// Run @p argv with stdout/stderr to @p log; kill the process group after @p timeout_s.
Outcome run(const std::vector<std::string>& argv, const fs::path& log, double timeout_s) {
  Outcome r;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    ::setenv("VCA_THREADS", "1", 1);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    ::execv(a[0], a.data());
    ::_exit(127);
  }
  int status = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.seconds > timeout_s) {
      r.timed_out = true;
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

/// JSON keys whose value is null by contract when the quantity does not exist (docs/theory.md:
/// a single solve has no F_virtual; a case without iron has no iron maximum or worst region).
const std::set<std::string> may_be_null = {"F_virtual_N", "B_avg_max_iron_T", "B_max_iron_T_pointwise",
                                           "worst_fraction", "worst_region"};

/// A token that is NaN or inf, or null outside the keys above, outside a quoted string; "" if none.
std::string non_finite_token(const std::string& text) {
  static const std::set<std::string> bad = {"nan", "-nan", "+nan", "inf", "-inf", "+inf", "infinity", "-infinity", "null"};
  bool quoted = false;
  std::string tok, str, last_key;
  auto flush = [&]() -> bool {
    std::string t = tok;
    tok.clear();
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!bad.count(t)) return false;
    return !(t == "null" && may_be_null.count(last_key));
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' && (i == 0 || text[i - 1] != '\\')) {
      if (quoted) {  // a string that ends: a key if ':' follows
        std::size_t k = i + 1;
        while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
        if (k < text.size() && text[k] == ':') last_key = str;
      }
      quoted = !quoted;
      str.clear();
      tok.clear();
      continue;
    }
    if (quoted) {
      str += c;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ':' || c == '[' || c == ']' || c == '{' ||
        c == '}') {
      const std::string t = tok;
      if (flush()) return last_key.empty() ? t : t + " (key '" + last_key + "')";
    } else {
      tok += c;
    }
  }
  const std::string t = tok;
  return flush() ? t : "";
}

void check(const Mutant& m, const fs::path& dir, const fs::path& out, Outcome& r) {
  if (r.timed_out) r.violations.push_back("hang: killed after the timeout");
  else if (r.signal) r.violations.push_back("signal " + std::to_string(r.signal) + " (" + strsignal(r.signal) + ")");
  else if (r.exit_code != 0 && r.exit_code != 2 && r.exit_code != 3)
    r.violations.push_back("exit code " + std::to_string(r.exit_code));
  if (r.timed_out || r.signal) return;
  if (m.must_solve && r.exit_code != 0) r.violations.push_back("a valid design did not solve: exit " + std::to_string(r.exit_code));
  if (r.exit_code != 0) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n != "case.toml" && n != "log.txt") r.violations.push_back("left '" + n + "' after exit " + std::to_string(r.exit_code));
    }
    return;
  }
  if (!fs::is_directory(out)) {
    r.violations.push_back("exit 0 without an output directory");
    return;
  }
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const auto ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".csv" && ext != ".json")) continue;
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::string t = non_finite_token(text);
    if (!t.empty()) r.violations.push_back("'" + t + "' in " + e.path().filename().string() + " on exit 0");
  }
}

int usage(const char* why) {
  std::fprintf(stderr, "corpus_check: %s\nusage: corpus_check --vca PATH --cases DIR --work DIR [--count N] [--seed S] "
                       "[--jobs J] [--timeout SECONDS] [--keep] [--list]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--vca") o.vca = next();
    else if (a == "--cases") o.cases = next();
    else if (a == "--work") o.work = next();
    else if (a == "--count") o.count = std::atoi(next().c_str());
    else if (a == "--designs") o.designs = std::atoi(next().c_str());
    else if (a == "--seed") o.seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--jobs") o.jobs = std::max(1, std::atoi(next().c_str()));
    else if (a == "--timeout") o.timeout_s = std::atof(next().c_str());
    else if (a == "--keep") o.keep = true;
    else if (a == "--list") o.list = true;
    else return usage(("unknown argument " + a).c_str());
  }
  // The size knob: VCA_CORPUS_SIZE overrides --count (e.g. 3000 for a long campaign, 20 to smoke).
  if (const char* env = std::getenv("VCA_CORPUS_SIZE")) o.count = std::atoi(env);
  if (o.vca.empty() || o.cases.empty() || o.work.empty()) return usage("--vca, --cases and --work are required");

  std::vector<std::pair<std::string, std::string>> bases;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(o.cases))
    if (e.path().extension() == ".toml" && e.path().parent_path().filename() != "materials") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    bases.emplace_back(fs::relative(f, o.cases).string(), std::string((std::istreambuf_iterator<char>(in)), {}));
  }
  if (bases.empty()) return usage("no case files under --cases");
  std::vector<Mutant> mutants = generate(o, bases);
  {
    Rng rng(o.seed + 1);
    for (auto& d : random_designs(rng, o.designs)) mutants.push_back(std::move(d));
  }
  if (o.list) {
    for (std::size_t k = 0; k < mutants.size(); ++k)
      std::printf("%4zu %-28s %-5s %s\n", k, mutants[k].base.c_str(), mutants[k].command.c_str(), mutants[k].what.c_str());
    return 0;
  }

  fs::remove_all(o.work);
  fs::create_directories(o.work);
  std::vector<Outcome> outcomes(mutants.size());
  // A small pool: J workers take mutants in order; results are kept by index (deterministic report).
  std::vector<std::thread> pool;
  std::atomic_size_t cursor{0};
  for (int j = 0; j < o.jobs; ++j)
    pool.emplace_back([&] {
      for (std::size_t k; (k = cursor++) < mutants.size();) {
        const Mutant& m = mutants[k];
        const fs::path dir = fs::path(o.work) / ("m" + std::to_string(k));
        fs::create_directories(dir);
        std::ofstream(dir / "case.toml") << m.text;
        const fs::path out = dir / "out";
        std::vector<std::string> args = {o.vca, "-q", m.command, (dir / "case.toml").string(), "-o", out.string()};
        args.insert(args.end(), m.extra_args.begin(), m.extra_args.end());
        outcomes[k] = run(args, dir / "log.txt", o.timeout_s);
        check(m, dir, out, outcomes[k]);
        if (outcomes[k].violations.empty() && !o.keep) fs::remove_all(dir);
      }
    });
  for (auto& t : pool) t.join();

  std::map<int, int> by_code;
  int failures = 0, signals = 0, hangs = 0;
  double total = 0, slowest = 0;
  std::size_t slowest_k = 0;
  for (std::size_t k = 0; k < mutants.size(); ++k) {
    const Outcome& r = outcomes[k];
    total += r.seconds;
    if (r.seconds > slowest) slowest = r.seconds, slowest_k = k;
    if (r.timed_out) ++hangs;
    else if (r.signal) ++signals;
    else ++by_code[r.exit_code];
    if (r.violations.empty()) continue;
    ++failures;
    for (const auto& v : r.violations)
      std::printf("FAIL m%zu (%s, %s: %s): %s\n  rerun: %s %s %s/m%zu/case.toml -o /tmp/out%s\n", k, mutants[k].base.c_str(),
                  mutants[k].command.c_str(), mutants[k].what.c_str(), v.c_str(), o.vca.c_str(), mutants[k].command.c_str(),
                  o.work.c_str(), k,
                  mutants[k].extra_args.empty() ? "" : (" " + mutants[k].extra_args[0] + " '" + mutants[k].extra_args[1] + "'").c_str());
  }
  std::printf("corpus: %zu mutants of %zu cases (seed %llu): exit 0: %d, exit 2: %d, exit 3: %d, other exits: %d, "
              "signals: %d, hangs: %d; %d violate the rules; run time %.1f s in total, slowest %.2f s (m%zu)\n",
              mutants.size(), bases.size(), o.seed, by_code[0], by_code[2], by_code[3],
              static_cast<int>(mutants.size()) - by_code[0] - by_code[2] - by_code[3] - signals - hangs, signals, hangs,
              failures, total, slowest, slowest_k);
  return failures == 0 ? 0 : 1;
}
