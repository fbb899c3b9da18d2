// Conditions, run ids and seeds; the process pool that runs them; resume and shards. Aggregation
// lives in aggregate.cpp.
#include "experiment/runner.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "description/unknowns.hpp"
#include "experiment/files.hpp"
#include "experiment/trial.hpp"

namespace zt::exp {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int digits(int n) {
  int d = 1;
  while (n >= 10) n /= 10, ++d;
  return d;
}

// Shortest text that reads back as the same double.
std::string shortestText(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string shellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-./=:+,@%") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The running binary when it is zumotwin (so the command works without PATH), else "zumotwin".
std::string zumotwinProgram() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return !ec && self.filename() == "zumotwin" ? self.string() : "zumotwin";
}

fs::path runsDir(const fs::path& out) {
  return out / "runs";
}
fs::path finalDir(const fs::path& out, const RunSpec& r) {
  return runsDir(out) / r.id;
}
fs::path partDir(const fs::path& out, const RunSpec& r) {
  return runsDir(out) / (r.id + ".part");
}

bool isComplete(const fs::path& out, const RunSpec& r) {
  return fs::exists(finalDir(out, r) / "summary.json");
}

nlohmann::json experimentJson(const desc::ExperimentDescription& e, int trials) {
  nlohmann::json j;
  j["hash"] = hex(experimentHash(e));
  j["experiment"] = fs::absolute(e.file).string();
  j["name"] = e.name;
  j["report"] = e.report;
  j["world"] = fs::absolute(e.world).string();
  j["base_seed"] = e.seed;
  j["trials"] = trials;
  j["keys"] = nlohmann::json::array();
  for (const desc::GridAxis& a : e.grid) j["keys"].push_back(a.key);
  j["conditions"] = nlohmann::json::array();
  for (const Condition& c : conditions(e)) {
    nlohmann::json values = nlohmann::json::array();
    for (const desc::Override& o : c.values) values.push_back(o.value);
    j["conditions"].push_back(values);
  }
  if (!e.profile.empty()) j["profile"] = fs::absolute(e.profile).string();
  if (e.randomize) {
    j["randomize"] = e.randomize_names.empty() ? nlohmann::json("all")
                                               : nlohmann::json(e.randomize_names);
  }
  j["set"] = nlohmann::json::object();
  for (const desc::Override& o : e.fixed) j["set"][o.key] = o.value;
  if (!e.cross.empty()) {
    j["cross"] = nlohmann::json::object();
    for (const desc::Override& o : e.cross) j["cross"][o.key] = o.value;
  }
  if (e.duration) j["duration"] = *e.duration;
  j["plots"] = e.plots;
  if (e.heatmap)
    j["heatmap"] = {{"x", e.heatmap->x}, {"y", e.heatmap->y}, {"metric", e.heatmap->metric}};
  return j;
}

// Refuses a folder of another experiment; records this one's description.
void claimOutputFolder(const desc::ExperimentDescription& e, const RunnerOptions& o, int trials) {
  const fs::path file = o.out / "experiment.json";
  const std::string hash = hex(experimentHash(e));
  if (fs::exists(file)) {
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(readTextFile(file));
    } catch (const nlohmann::json::exception&) {
      throw InputError(file.string(), "file", "an experiment.json written by zumotwin experiment");
    }
    if (old.value("hash", "") != hash) {
      throw InputError(o.out.string(), "experiment.json",
                       "a folder of this experiment (hash " + hash + "); it holds " +
                           old.value("experiment", std::string("another")) + " (hash " +
                           old.value("hash", std::string("?")) + "): choose another --out");
    }
    if (old.value("trials", 0) >= trials) return;  // keep the larger plan
  } else if (fs::exists(runsDir(o.out))) {
    throw InputError(
        o.out.string(), "experiment.json",
        "a new output folder, or one written by zumotwin experiment (runs/ without it)");
  }
  // experiment.json before runs/, so a shard starting at the same time never sees runs/ alone.
  fs::create_directories(o.out);
  writeFileAtomically(file, experimentJson(e, trials).dump(2) + "\n");
  fs::create_directories(runsDir(o.out));
}

// --- one run in a child process --------------------------------------------------------------

[[noreturn]] void childMain(const desc::ExperimentDescription& e, const RunSpec& r,
                            const fs::path& part, pid_t parent) {
  // A runner killed with SIGKILL takes its runs along: an orphan must not write into a .part
  // folder that --resume is about to redo.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(5);
  const int fd = ::open((part / "log.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
  }
  ::setenv("LP_NUM_THREADS", "1", 1);  // llvmpipe threads would oversubscribe the -j processes
  int code = 1;
  try {
    const desc::WorldDescription world = desc::loadWorld(e.world, r.overrides);
    const TrialResult t = runTrial(world, part);
    code = t.ok ? 0 : 3;
    if (!t.ok) writeFileAtomically(part / "error.txt", t.error + "\n");
  } catch (const std::exception& ex) {
    try {
      writeFileAtomically(part / "error.txt", std::string(ex.what()) + "\n");
    } catch (...) {
    }
    code = 4;
  }
  std::fflush(nullptr);
  ::_exit(code);
}

pid_t startRun(const desc::ExperimentDescription& e, const RunSpec& r, const fs::path& out) {
  const fs::path part = partDir(out, r);
  fs::remove_all(part);
  fs::create_directories(part);
  writeFileAtomically(part / "command", runCommand(e, r, finalDir(out, r)) + "\n");
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) childMain(e, r, part, parent);
  return pid;
}

std::string failureText(const fs::path& part, int status) {
  std::string error = readTextFile(part / "error.txt");
  while (!error.empty() && (error.back() == '\n' || error.back() == '\r')) error.pop_back();
  if (!error.empty()) return error;
  if (WIFSIGNALED(status)) {
    return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "no summary.json written";
  return "exit code " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
}

// Returns true when the run is complete (renamed to its final name).
bool finishRun(const RunSpec& r, const fs::path& out, int status, double wall) {
  const fs::path part = partDir(out, r);
  const bool ok =
      WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(part / "summary.json");
  nlohmann::json j{{"run_wall_time_s", wall}, {"status", ok ? "ok" : "failed"}};
  if (!ok) j["error"] = failureText(part, status);
  writeFileAtomically(part / "run.json", j.dump(2) + "\n");
  if (!ok) return false;
  fs::remove_all(finalDir(out, r));
  fs::rename(part, finalDir(out, r));
  return true;
}

// --- progress -------------------------------------------------------------------------------

class Progress {
 public:
  Progress(bool enabled, int total)
      : enabled_(enabled), tty_(::isatty(STDERR_FILENO)), total_(total) {}

  void show(int done, int running, int failed, double mean_wall, int jobs) {
    if (!enabled_) return;
    const int finished = done + failed;
    const int remaining = total_ - finished;
    const double eta = finished > 0 ? mean_wall * remaining / std::max(1, jobs) : 0.0;
    const int width = 30;
    const int filled = total_ > 0 ? width * finished / total_ : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    const long s = std::lround(eta);
    std::fprintf(stderr,
                 "%szumotwin: [%s] %d/%d done, %d running, %d failed, ETA %ld:%02ld:%02ld%s",
                 tty_ ? "\r" : "", bar.c_str(), done, total_, running, failed, s / 3600,
                 (s / 60) % 60, s % 60, tty_ ? "" : "\n");
    std::fflush(stderr);
  }
  void end() {
    if (enabled_ && tty_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  bool tty_;
  int total_;
};

std::vector<Condition> cartesianConditions(const std::vector<desc::GridAxis>& grid) {
  std::size_t count = 1;
  for (const desc::GridAxis& a : grid) count *= a.values.size();
  std::vector<Condition> out;
  out.reserve(count);
  for (std::size_t c = 0; c < count; ++c) {
    Condition cond{static_cast<int>(c), {}};
    std::size_t rest = c;
    std::vector<desc::Override> reversed;
    for (auto a = grid.rbegin(); a != grid.rend(); ++a) {  // last key fastest
      reversed.push_back({a->key, a->values[rest % a->values.size()]});
      rest /= a->values.size();
    }
    cond.values.assign(reversed.rbegin(), reversed.rend());
    out.push_back(std::move(cond));
  }
  return out;
}

// The centre first, then each key's sweep in grid order, the centre not repeated.
std::vector<Condition> crossConditions(const std::vector<desc::GridAxis>& grid,
                                       const std::vector<desc::Override>& centre) {
  std::vector<Condition> out{{0, centre}};
  for (std::size_t k = 0; k < grid.size(); ++k) {
    for (const std::string& v : grid[k].values) {
      if (v == centre[k].value) continue;
      Condition cond{static_cast<int>(out.size()), centre};
      cond.values[k].value = v;
      out.push_back(std::move(cond));
    }
  }
  return out;
}

}  // namespace

std::vector<Condition> conditions(const desc::ExperimentDescription& e) {
  return e.cross.empty() ? cartesianConditions(e.grid) : crossConditions(e.grid, e.cross);
}

std::string runId(int condition, int trial, int condition_count, int trial_count) {
  const int cw = std::max(3, digits(std::max(0, condition_count - 1)));
  const int tw = std::max(2, digits(std::max(0, trial_count - 1)));
  char buf[64];
  std::snprintf(buf, sizeof buf, "c%0*d-t%0*d", cw, condition, tw, trial);
  return buf;
}

std::uint64_t runSeed(std::uint64_t base_seed, int condition, int trial) {
  return deriveSeed(base_seed, static_cast<std::uint64_t>(condition), trial, "trial");
}

namespace {

// The register's unknowns an experiment randomises: those it names, less the keys it sets or
// varies itself.
std::vector<desc::Unknown> randomizedUnknowns(const desc::ExperimentDescription& e) {
  if (!e.randomize) return {};
  std::vector<desc::Unknown> picked = desc::selectUnknowns(
      desc::loadUnknowns(desc::defaultUnknownsFile()), e.randomize_names, e.file);
  std::erase_if(picked, [&](const desc::Unknown& u) {
    const auto named = [&](const std::string& k) { return k == u.key || k == u.mirror; };
    return std::any_of(e.fixed.begin(), e.fixed.end(),
                       [&](const desc::Override& o) { return named(o.key); }) ||
           std::any_of(e.grid.begin(), e.grid.end(),
                       [&](const desc::GridAxis& a) { return named(a.key); });
  });
  return picked;
}

}  // namespace

std::vector<RunSpec> plannedRuns(const desc::ExperimentDescription& e, int trials) {
  const int n = trials > 0 ? trials : e.trials;
  const std::vector<Condition> conds = conditions(e);
  const std::vector<desc::Unknown> randomized = randomizedUnknowns(e);
  std::vector<RunSpec> runs;
  for (const Condition& c : conds) {
    for (int t = 0; t < n; ++t) {
      RunSpec r;
      r.id = runId(c.index, t, static_cast<int>(conds.size()), n);
      r.condition = c.index;
      r.trial = t;
      r.seed = runSeed(e.seed, c.index, t);
      r.overrides = e.profile_keys;
      const std::vector<desc::Override> drawn =
          desc::randomizedOverrides(randomized, r.seed, static_cast<std::uint64_t>(t));
      r.overrides.insert(r.overrides.end(), drawn.begin(), drawn.end());
      r.overrides.insert(r.overrides.end(), e.fixed.begin(), e.fixed.end());
      if (e.duration) r.overrides.push_back({"trial.duration", shortestText(*e.duration)});
      r.overrides.insert(r.overrides.end(), c.values.begin(), c.values.end());
      r.overrides.push_back({"trial.seed", std::to_string(r.seed)});
      r.overrides.push_back({"trial.index", std::to_string(t)});
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

std::string runCommand(const desc::ExperimentDescription& e, const RunSpec& run,
                       const fs::path& run_dir) {
  std::string cmd =
      shellQuote(zumotwinProgram()) + " run " + shellQuote(fs::absolute(e.world).string());
  if (!e.profile.empty()) cmd += " --profile " + shellQuote(fs::absolute(e.profile).string());
  for (const desc::Override& o : run.overrides)
    if (o.source == "--set") cmd += " --set " + shellQuote(o.key + "=" + o.value);
  return cmd + " --out " + shellQuote(fs::absolute(run_dir).string());
}

Shard parseShard(const std::string& text) {
  const auto bad = [&] { return InputError("--shard", text, "I/N with integers 0 <= I < N"); };
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw bad();
  const auto number = [&](const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9)
      throw bad();
    return std::stoi(s);
  };
  const Shard s{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (s.count < 1 || s.index >= s.count) throw bad();
  return s;
}

std::uint64_t experimentHash(const desc::ExperimentDescription& e) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  h = fnv1a(h, readTextFile(e.file));
  h = fnv1a(h, std::string(1, '\0'));
  return fnv1a(h, readTextFile(e.world));
}

ExperimentResult runExperiment(const desc::ExperimentDescription& e, const RunnerOptions& o) {
  const std::vector<RunSpec> all = plannedRuns(e, o.trials);
  std::vector<const RunSpec*> mine;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(o.shard.count)) == o.shard.index)
      mine.push_back(&all[i]);
  }
  claimOutputFolder(e, o, o.trials > 0 ? o.trials : e.trials);

  ExperimentResult result;
  result.planned = static_cast<int>(mine.size());
  std::vector<const RunSpec*> todo;
  for (const RunSpec* r : mine) {
    if (!isComplete(o.out, *r)) {
      todo.push_back(r);
    } else if (!o.resume) {
      throw InputError(o.out.string(), "runs/" + r->id,
                       "no complete runs of this experiment yet, or --resume to continue it");
    } else {
      ++result.skipped;
    }
  }

  const int jobs =
      o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  struct Running {
    const RunSpec* run;
    Clock::time_point start;
  };
  std::map<pid_t, Running> running;
  Progress progress(o.progress, static_cast<int>(todo.size()));
  double wall_sum = 0.0;
  std::size_t next = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const RunSpec* r = todo[next++];
      const pid_t pid = startRun(e, *r, o.out);
      running[pid] = {r, Clock::now()};
      result.ran.push_back(r->id);
      if (o.on_start) o.on_start(*r, pid);
    }
    const int finished = result.complete + result.failed;
    progress.show(result.complete, static_cast<int>(running.size()), result.failed,
                  finished > 0 ? wall_sum / finished : 0.0, jobs);
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const double wall = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    wall_sum += wall;
    (finishRun(*it->second.run, o.out, status, wall) ? result.complete : result.failed) += 1;
    running.erase(it);
  }
  progress.show(result.complete, 0, result.failed, 0.0, jobs);
  progress.end();
  if (o.shard.count == 1) aggregateExperiment(o.out, o.plotter);
  return result;
}

}  // namespace zt::exp
