// `zumotwin experiment`, `aggregate` and `report` SIGKILLed at random moments, as a node failure or
// an impatient user would: each kill leaves no process of the killed command behind (nothing
// writes afterwards), every file a kill leaves is either absent or complete, and resuming gives
// the same runs.csv (state hashes included) as an uninterrupted run.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <set>
#include <thread>

#include "experiment/files.hpp"
#include "test_experiment.hpp"

namespace zt::exp {
namespace {

namespace fs = std::filesystem;
using test::scratch;
using test::slurp;

// The command in a process group of its own, so the group shows whether anything outlived it.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(ZUMOTWIN_EXE));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(ZUMOTWIN_EXE, argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also from the parent: the kill may come before the child's own call
  return pid;
}

// Whether a live process of the group is left. Zombies do not count: a child killed with its
// parent is a zombie until init reaps it, which on a busy machine takes a while, but it is dead
// and writes nothing.
bool groupAlive(pid_t pgid) {
  if (::kill(-pgid, 0) != 0) return false;
  for (const auto& d : fs::directory_iterator("/proc")) {
    const std::string stat = slurp(d.path() / "stat");  // "pid (comm) S ppid pgrp ..."
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 1));
    char state = 0;
    long ppid = 0, pgrp = 0;
    if (rest >> state >> ppid >> pgrp && pgrp == pgid && state != 'Z' && state != 'X') return true;
  }
  return false;
}

// Waits for the process group to empty; false when something in it still runs after `limit`. A
// run's child dies with its runner (PR_SET_PDEATHSIG), within milliseconds; one that outlived it
// would go on for the rest of its run, a second or so.
bool groupEnds(pid_t pgid, std::chrono::milliseconds limit = std::chrono::milliseconds(500)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (groupAlive(pgid)) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

int runToEnd(const std::vector<std::string>& args) {
  const pid_t pid = spawn(args);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every file under `dir` with its size and modification time.
std::string snapshot(const fs::path& dir) {
  std::string out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const auto size = it->file_size(ec);
    const auto time = it->last_write_time(ec).time_since_epoch().count();
    out += it->path().string() + " " + std::to_string(size) + " " + std::to_string(time) + "\n";
  }
  return out;
}

// Starts the command and SIGKILLs it after `delay`; true when the kill found it still running.
// The command's process group must be empty soon after, and nothing under `watched` may change
// after the kill: no orphan left writing (into a .part folder --resume is about to redo).
bool killAfter(const std::vector<std::string>& args, std::chrono::microseconds delay,
               const fs::path& watched) {
  const pid_t pid = spawn(args);
  std::this_thread::sleep_for(delay);
  int status = 0;
  const bool alive = ::waitpid(pid, &status, WNOHANG) == 0;
  if (alive) ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  const std::string before = snapshot(watched);
  EXPECT_TRUE(groupEnds(pid)) << "a process of the killed command still runs";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(snapshot(watched), before) << "files changed after the kill";
  ::kill(-pid, SIGKILL);  // never leave one behind, even when the expectation failed
  return alive && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// runs.csv without the wall-clock columns (and the real-time factor derived from them).
std::string runsCsvWithoutTimes(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsvLine(line);
    if (keep.empty())
      for (const std::string& name : f)
        keep.push_back(name.find("wall") == std::string::npos && name != "real_time_factor");
    for (std::size_t i = 0; i < f.size() && i < keep.size(); ++i)
      if (keep[i]) out += f[i] + ",";
    out += "\n";
  }
  return out;
}

std::set<std::string> runFolders(const fs::path& out) {
  std::set<std::string> names;
  for (const auto& d : fs::directory_iterator(out / "runs"))
    names.insert(d.path().filename().string());
  return names;
}

// A PNG that ends in its IEND chunk: written to the end.
bool completePng(const fs::path& file) {
  const std::string bytes = slurp(file);
  return bytes.size() > 12 && bytes.compare(bytes.size() - 8, 4, "IEND") == 0;
}

// 2 conditions x 5 trials of 1 s of one OC2 robot on the line field (so runs have metrics.csv,
// aggregate.csv has rows and aggregate draws plots); the uninterrupted reference is run first.
struct Fixture {
  fs::path dir = scratch("crash");
  fs::path exp;
  fs::path clean = dir / "clean";
  Fixture() {
    test::writeFile(dir / "world.yaml", R"(arena: {tv: urdf/lg_75uk6190.urdf, field: worlds/fields/line/field.png, eval: worlds/fields/line/eval.png}
robots: {count: 1, urdf: urdf/zumo32u4.urdf, controller: {type: oc2}}
pucks: {count: 3, urdf: urdf/lego_4x4_brick.urdf}
trial: {duration: 1, seed: 1, record_rate: 0, metric_rate: 2}
)");
    exp = test::writeFile(dir / "exp.yaml",
                          "world: world.yaml\ngrid:\n  pucks.count: [2, 3]\ntrials: 5\nseed: 7\n");
    EXPECT_EQ(runToEnd({"experiment", exp.string(), "--out", clean.string(), "-j", "2", "-q"}), 0);
  }
};

TEST(CrashSafety, AnExperimentKilledTwentyTimesAndResumedEqualsAnUninterruptedRun) {
  Fixture f;
  const fs::path out = f.dir / "killed";
  const std::vector<std::string> args{"experiment", f.exp.string(), "--out", out.string(),
                                      "-j",         "2",            "--resume", "-q"};
  // Fixed seed: the same plan of delays every time (the moments still fall where timing puts
  // them). A run takes about 1 s to load and 1 s to simulate, so most kills land inside runs,
  // some at a run's start or its rename, and the longer ones let a few runs finish in between.
  std::mt19937 rng(20261223);
  std::uniform_int_distribution<int> delay_us(50'000, 2'500'000);
  int kills = 0, attempts = 0;
  while (kills < 20 && attempts < 100) {
    ++attempts;
    if (killAfter(args, std::chrono::microseconds(delay_us(rng)), out)) ++kills;
  }
  ASSERT_GE(kills, 20) << "the experiment finished before 20 kills hit it";
  ASSERT_EQ(runToEnd(args), 0);
  EXPECT_EQ(runsCsvWithoutTimes(out / "runs.csv"), runsCsvWithoutTimes(f.clean / "runs.csv"));
  EXPECT_EQ(slurp(out / "aggregate.csv"), slurp(f.clean / "aggregate.csv"));
  EXPECT_EQ(runFolders(out), runFolders(f.clean));  // no .part left, none lost, none twice
  std::printf("kills survived: %d (of %d attempts)\n", kills, attempts);
}

TEST(CrashSafety, AggregateAndReportKilledLeaveTheirOutputsWholeOrAbsent) {
  Fixture f;
  const fs::path runs_csv = f.clean / "runs.csv", aggregate_csv = f.clean / "aggregate.csv";
  const std::string runs = slurp(runs_csv), aggregate = slurp(aggregate_csv);
  const fs::path report = f.clean / "report.md";
  ASSERT_EQ(runToEnd({"report", f.clean.string(), "--out", report.string()}), 0);
  const std::string report_text = slurp(report);
  ASSERT_FALSE(report_text.empty());

  std::mt19937 rng(7);
  std::uniform_int_distribution<int> delay_us(5'000, 1'500'000);
  int kills = 0;
  for (int i = 0; i < 6; ++i) {
    fs::remove(runs_csv), fs::remove(aggregate_csv), fs::remove(report);
    fs::remove_all(f.clean / "plots");
    kills += killAfter({"aggregate", f.clean.string()}, std::chrono::microseconds(delay_us(rng)),
                       f.clean);
    if (fs::exists(runs_csv)) {
      EXPECT_EQ(slurp(runs_csv), runs);
    }
    if (fs::exists(aggregate_csv)) {
      EXPECT_EQ(slurp(aggregate_csv), aggregate);
    }
    if (fs::exists(f.clean / "plots")) {
      for (const auto& p : fs::directory_iterator(f.clean / "plots"))
        if (p.path().extension() == ".png") {
          EXPECT_TRUE(completePng(p.path())) << p.path();
        }
    }
    ASSERT_EQ(runToEnd({"aggregate", f.clean.string()}), 0);
    kills += killAfter({"report", f.clean.string(), "--out", report.string()},
                       std::chrono::microseconds(delay_us(rng) / 20), f.clean);
    if (fs::exists(report)) {
      EXPECT_EQ(slurp(report), report_text);
    }
  }
  EXPECT_GE(kills, 6) << "too few kills hit a running aggregate or report";
  std::printf("aggregate/report kills that hit a running process: %d\n", kills);
}

}  // namespace
}  // namespace zt::exp
