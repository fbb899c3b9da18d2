// runs.csv and aggregate.csv from an experiment folder, then plots. Reads only what the runner
// left on disk (experiment.json, runs/*), so shards run elsewhere merge the same way.
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "experiment/files.hpp"
#include "experiment/runner.hpp"
#include "experiment/stats.hpp"

namespace zt::exp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Summary values that runs.csv already holds in its own columns, or that are not one number.
const std::set<std::string> kSummarySkipped{"world", "status", "error", "seed", "trial_index"};

struct RunRow {
  std::string id;
  int condition = 0;
  int trial = 0;
  bool ok = false;
  std::string error;
  double wall = 0.0;  // s, child process start to exit
  json summary;       // empty for a failed run
  fs::path dir;
};

std::optional<std::pair<int, int>> parseRunId(const std::string& name) {
  int c = 0, t = 0;
  char tail = 0;
  if (std::sscanf(name.c_str(), "c%d-t%d%c", &c, &t, &tail) != 2) return std::nullopt;
  return std::pair{c, t};
}

json readJson(const fs::path& file) {
  try {
    return json::parse(readTextFile(file));
  } catch (const json::exception&) {
    return json();
  }
}

// Complete runs (runs/<id>/) and failed ones (runs/<id>.part/ with run.json); a .part without
// run.json is in progress or was killed with its runner, and is not listed.
std::vector<RunRow> finishedRuns(const fs::path& dir) {
  std::vector<RunRow> rows;
  if (!fs::exists(dir / "runs")) return rows;
  for (const fs::directory_entry& d : fs::directory_iterator(dir / "runs")) {
    if (!d.is_directory()) continue;
    std::string name = d.path().filename().string();
    const bool part = name.ends_with(".part");
    if (part) name.resize(name.size() - 5);
    const auto ids = parseRunId(name);
    if (!ids) continue;
    const json run = readJson(d.path() / "run.json");
    if (!run.is_object()) continue;
    RunRow r{name,   ids->first, ids->second, false, "", run.value("run_wall_time_s", 0.0),
             json(), d.path()};
    if (!part) {
      r.summary = readJson(d.path() / "summary.json");
      r.ok = r.summary.is_object();
      if (!r.ok) r.error = "unreadable summary.json";
    } else {
      r.error = run.value("error", std::string("failed"));
    }
    rows.push_back(std::move(r));
  }
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) { return a.id < b.id; });
  return rows;
}

std::string scalarText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  return v.dump();  // numbers: shortest round-trip text; booleans: true/false
}

void writeRunsCsv(const fs::path& dir, const json& exp, const std::vector<RunRow>& rows) {
  std::set<std::string> summary_keys;
  for (const RunRow& r : rows) {
    for (auto it = r.summary.begin(); r.ok && it != r.summary.end(); ++it) {
      if (it->is_primitive() && !it->is_null() && !kSummarySkipped.count(it.key()))
        summary_keys.insert(it.key());
    }
  }
  std::ostringstream out;
  out << "run_id,condition";
  for (const json& k : exp["keys"]) out << "," << csvField(k.get<std::string>());
  out << ",trial,seed,status,error,run_wall_time_s";
  for (const std::string& k : summary_keys) out << "," << csvField(k);
  out << "\n";
  const auto base_seed = exp.value("base_seed", std::uint64_t{1});
  for (const RunRow& r : rows) {
    out << r.id << "," << r.condition;
    const json& values = exp["conditions"].at(static_cast<std::size_t>(r.condition));
    for (const json& v : values) out << "," << csvField(v.get<std::string>());
    out << "," << r.trial << "," << runSeed(base_seed, r.condition, r.trial) << ","
        << (r.ok ? "ok" : "failed") << "," << csvField(r.error) << "," << json(r.wall).dump();
    for (const std::string& k : summary_keys) {
      out << ",";
      if (r.ok && r.summary.contains(k)) out << csvField(scalarText(r.summary[k]));
    }
    out << "\n";
  }
  writeFileAtomically(dir / "runs.csv", out.str());
}

std::optional<double> number(const std::string& s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// One metrics.csv: its numeric columns (other than time) by time.
struct Metrics {
  std::vector<std::string> columns;
  std::map<double, std::vector<std::optional<double>>> rows;
};

std::optional<Metrics> readMetrics(const fs::path& file) {
  std::istringstream in(readTextFile(file));
  std::string line;
  if (!std::getline(in, line)) return std::nullopt;
  const std::vector<std::string> header = splitCsvLine(line);
  const auto time_it = std::find(header.begin(), header.end(), "time");
  if (time_it == header.end()) return std::nullopt;
  const std::size_t time_col = static_cast<std::size_t>(time_it - header.begin());
  Metrics m;
  std::vector<std::size_t> cols;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i != time_col) m.columns.push_back(header[i]), cols.push_back(i);
  }
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsvLine(line);
    if (f.size() != header.size()) continue;
    const auto t = number(f[time_col]);
    if (!t) continue;
    std::vector<std::optional<double>> values;
    for (std::size_t c : cols) values.push_back(number(f[c]));
    m.rows[*t] = std::move(values);
  }
  return m;
}

std::string readFirstLine(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::vector<std::string> metricColumns(const std::vector<RunRow>& rows) {
  std::vector<std::string> columns;  // first-seen order over runs in id order
  for (const RunRow& r : rows) {
    if (!r.ok) continue;
    std::istringstream in(readFirstLine(r.dir / "metrics.csv"));
    std::string line;
    if (!std::getline(in, line)) continue;
    for (const std::string& c : splitCsvLine(line)) {
      if (c != "time" && std::find(columns.begin(), columns.end(), c) == columns.end())
        columns.push_back(c);
    }
  }
  return columns;
}

// One condition's runs at a time (runs are sorted by id, so a condition's are adjacent): memory
// stays one condition's metrics even for a 4096-condition sweep.
void writeAggregateCsv(const fs::path& dir, const json& exp, const std::vector<RunRow>& rows) {
  const std::vector<std::string> columns = metricColumns(rows);
  const fs::path file = dir / "aggregate.csv";
  const fs::path part = file.string() + "." + std::to_string(::getpid()) + ".part";
  std::ofstream out(part, std::ios::binary);
  out << "condition";
  for (const json& k : exp["keys"]) out << "," << csvField(k.get<std::string>());
  out << ",time,n";
  for (const std::string& c : columns)
    out << "," << c << "_mean," << c << "_ci_low," << c << "_ci_high";
  out << "\n";
  for (std::size_t begin = 0; begin < rows.size();) {
    const int cond = rows[begin].condition;
    std::size_t end = begin;
    // time -> metric column -> sample over runs, and how many runs reached that time
    std::map<double, std::map<std::string, std::vector<double>>> samples;
    std::map<double, int> runs_at;
    for (; end < rows.size() && rows[end].condition == cond; ++end) {
      if (!rows[end].ok) continue;
      const std::optional<Metrics> m = readMetrics(rows[end].dir / "metrics.csv");
      if (!m) continue;
      for (const auto& [t, values] : m->rows) {
        ++runs_at[t];
        for (std::size_t i = 0; i < values.size(); ++i) {
          if (values[i]) samples[t][m->columns[i]].push_back(*values[i]);
        }
      }
    }
    begin = end;
    for (const auto& [t, by_column] : samples) {
      out << cond;
      for (const json& v : exp["conditions"].at(static_cast<std::size_t>(cond)))
        out << "," << csvField(v.get<std::string>());
      out << "," << num(t) << "," << runs_at[t];
      for (const std::string& c : columns) {
        const auto it = by_column.find(c);
        const SampleSummary s =
            summarize(it == by_column.end() ? std::vector<double>{} : it->second);
        out << "," << (s.n > 0 ? num(s.mean) : "");
        out << "," << (s.ci95 ? num(s.ci95->first) : "") << ","
            << (s.ci95 ? num(s.ci95->second) : "");
      }
      out << "\n";
    }
  }
  out.close();
  if (!out) throw std::runtime_error("cannot write " + part.string());
  fs::rename(part, file);
}

void plot(const fs::path& dir, const fs::path& plotter) {
  if (plotter.empty()) return;
  if (!fs::exists(plotter)) {
    std::fprintf(stderr, "zumotwin: warning: %s not found: no plots\n", plotter.c_str());
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + plotter.string() + "' '" + dir.string() + "'";
  // fork + exec, not std::system: the plotter must die with a killed aggregate, not go on
  // writing plots/ after it (PR_SET_PDEATHSIG), and no shell parses the folder name.
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::execl("/usr/bin/python3", "python3", plotter.c_str(), dir.c_str(), nullptr);
    ::_exit(127);
  }
  int status = 0;
  while (pid > 0 && ::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (pid < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    std::fprintf(stderr, "zumotwin: warning: plotting failed (%s): no plots\n", cmd.c_str());
}

}  // namespace

void aggregateExperiment(const fs::path& dir, const fs::path& plotter) {
  const json exp = readJson(dir / "experiment.json");
  if (!exp.is_object() || !exp.contains("conditions")) {
    throw InputError(dir.string(), "experiment.json",
                     "an experiment folder (written by zumotwin experiment)");
  }
  const std::vector<RunRow> rows = finishedRuns(dir);
  writeRunsCsv(dir, exp, rows);
  writeAggregateCsv(dir, exp, rows);
  plot(dir, plotter);
}

}  // namespace zt::exp
