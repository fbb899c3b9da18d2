// report.md: the paper's Table I and qualitative claims against the twin's measurements. Every
// verdict is computed from runs.csv / aggregate.csv with the rule printed beside it; nothing is
// tuned to agree.
#include "experiment/report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "control/oc2.hpp"
#include "core/error.hpp"
#include "experiment/files.hpp"
#include "experiment/lshape.hpp"
#include "experiment/stats.hpp"

namespace zt::exp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
};

Csv readCsv(const fs::path& file) {
  Csv c;
  std::istringstream in(readTextFile(file));
  std::string line;
  if (std::getline(in, line)) c.header = splitCsvLine(line);
  while (std::getline(in, line)) c.rows.push_back(splitCsvLine(line));
  return c;
}

std::optional<double> number(const std::string& s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string fmt(double v, int decimals = 2) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  // A value that rounds to zero prints without a sign: an interval of all-zero trials has a
  // lower end of -1e-17 after the t quantile's arithmetic, not a negative share.
  if (std::strtod(buf, nullptr) == 0.0) std::snprintf(buf, sizeof buf, "%.*f", decimals, 0.0);
  return buf;
}

struct Study {
  fs::path dir;
  json exp;
  Csv runs;
  Csv aggregate;
};

// Final values of a summary.json metric per value of one grid key, ok runs only, in trial order.
std::map<double, std::vector<double>> finalsByKey(const Study& s, const std::string& key,
                                                  const std::string& metric) {
  std::map<double, std::vector<double>> out;
  const int k = s.runs.col(key), m = s.runs.col(metric), st = s.runs.col("status");
  if (k < 0 || m < 0 || st < 0) return out;
  for (const auto& r : s.runs.rows) {
    if (r.size() != s.runs.header.size() || r[static_cast<std::size_t>(st)] != "ok") continue;
    const auto kv = number(r[static_cast<std::size_t>(k)]);
    const auto mv = number(r[static_cast<std::size_t>(m)]);
    if (kv && mv) out[*kv].push_back(*mv);
  }
  return out;
}

struct Point {
  double t, mean;
};

// The mean curve of an aggregate.csv metric per value of one grid key.
std::map<double, std::vector<Point>> curvesByKey(const Study& s, const std::string& key,
                                                 const std::string& metric) {
  std::map<double, std::vector<Point>> out;
  const int k = s.aggregate.col(key), t = s.aggregate.col("time"),
            m = s.aggregate.col(metric + "_mean");
  if (k < 0 || t < 0 || m < 0) return out;
  for (const auto& r : s.aggregate.rows) {
    if (r.size() != s.aggregate.header.size()) continue;
    const auto kv = number(r[static_cast<std::size_t>(k)]);
    const auto tv = number(r[static_cast<std::size_t>(t)]);
    const auto mv = number(r[static_cast<std::size_t>(m)]);
    if (kv && tv && mv) out[*kv].push_back({*tv, *mv});
  }
  return out;
}

std::optional<double> firstTimeReaching(const std::vector<Point>& c, double level) {
  for (const Point& p : c)
    if (p.mean >= level) return p.t;
  return std::nullopt;
}

std::string interval(const SampleSummary& s, int decimals) {
  if (!s.ci95) return "n = 1, no interval";
  std::string text = "[";  // appended piece by piece: GCC 12 warns (-Wrestrict) on the chained +
  text += fmt(s.ci95->first, decimals);
  text += ", ";
  text += fmt(s.ci95->second, decimals);
  text += "]";
  return text;
}

const char* verdict(bool holds) {
  return holds ? "**holds**" : "**does not hold**";
}

// Paper Table I: pucks within or touching the goal after 4 min, three hardware trials per count.
const std::map<int, std::vector<int>> kPaperTable{
    {1, {39, 36, 31}}, {2, {40, 36, 40}}, {3, {36, 40, 13}}, {4, {6, 40, 39}}};

void hardwareSection(std::ostream& out, const Study* s) {
  out << "## Table I: hardware trials (paper) beside the twin\n\n";
  if (s == nullptr) {
    out << "Not measured: no folder of worlds/experiments/hardware.yaml given.\n\n";
    return;
  }
  const auto pucks = finalsByKey(*s, "robots.count", "pucks_in_goal");
  if (pucks.empty()) {
    out << "Not measured: the runs in `" << s->dir.string()
        << "` have no `pucks_in_goal` in summary.json (the goal metric is missing from this "
           "build).\n\n";
    return;
  }
  const auto stuck = finalsByKey(*s, "robots.count", "stuck_events");
  out << "Pucks within or touching the goal at the end of a 240 s trial (paper: 3 hardware trials "
         "per count; "
         "twin: every trial of the study, its first 3 listed as the paper lists its 3).\n\n";
  out << "| Robots | paper (3 trials) | paper mean | twin first 3 | twin mean | twin 95 % interval "
         "| twin min-max | "
         "twin n | stuck events / trial (mean) | paper mean in twin interval |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [count, paper] : kPaperTable) {
    const auto it = pucks.find(count);
    double paper_mean = 0;
    for (int v : paper) paper_mean += v / 3.0;
    out << "| " << count << " | " << paper[0] << ", " << paper[1] << ", " << paper[2] << " | "
        << fmt(paper_mean, 1) << " | ";
    if (it == pucks.end()) {
      out << "not run | | | | | | |\n";
      continue;
    }
    const std::vector<double>& v = it->second;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, v.size()); ++i)
      out << (i ? ", " : "") << fmt(v[i], 0);
    const SampleSummary sum = summarize(v);
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    std::string stuck_text = "not measured";
    if (const auto st = stuck.find(count); st != stuck.end())
      stuck_text = fmt(summarize(st->second).mean, 1);
    const bool inside = sum.ci95 && paper_mean >= sum.ci95->first && paper_mean <= sum.ci95->second;
    out << " | " << fmt(sum.mean, 1) << " | " << interval(sum, 1) << " | " << fmt(*lo, 0) << "-"
        << fmt(*hi, 0) << " | " << sum.n << " | " << stuck_text << " | "
        << (inside ? "yes" : "**no: the twin disagrees**") << " |\n";
  }
  out << "\n";
}

void robotsClaims(std::ostream& out, const Study* s) {
  out << "### Robot count (line shape, 40 pucks)\n\n";
  if (s == nullptr) {
    out << "Not measured: no folder of worlds/experiments/robots.yaml given.\n\n";
    return;
  }
  const auto curves = curvesByKey(*s, "robots.count", "proportion_in_goal");
  if (!curves.count(1) || !curves.count(2) || !curves.count(4) || !curves.count(8) ||
      !curves.count(16)) {
    out << "Not measured: aggregate.csv has no proportion_in_goal curves for 1, 2, 4, 8 and 16 "
           "robots.\n\n";
    return;
  }
  std::map<double, double> final;
  for (const auto& [n, c] : curves) final[n] = c.back().mean;
  double best = 0;
  for (const auto& [n, f] : final) best = std::max(best, f);
  const double level = 0.75 * final[1];
  std::map<double, std::optional<double>> reach;
  for (const auto& [n, c] : curves) reach[n] = firstTimeReaching(c, level);
  const auto t = [&](double n) {
    return reach[n] ? fmt(*reach[n], 0) + " s" : std::string("never");
  };
  const auto faster = [&](double n) { return reach[n] && (!reach[1] || *reach[n] < *reach[1]); };
  // Per-run finals for the intervals: "worse" is judged as the L shape's "incompletely" is, a
  // mean below the other count's 95 % interval, so that noise between two close means is not
  // read as interference.
  std::map<double, SampleSummary> runs;
  for (const auto& [n, v] : finalsByKey(*s, "robots.count", "proportion_in_goal"))
    runs[n] = summarize(v);
  const auto runInterval = [&](double n) {
    return runs.count(n) ? interval(runs[n], 2) : std::string("not measured");
  };
  out << "| Robots | final mean proportion | 95 % interval of the final | time to reach "
      << fmt(level) << " (0.75 x 1 robot's final) |\n|---|---|---|---|\n";
  for (const auto& [n, f] : final)
    out << "| " << fmt(n, 0) << " | " << fmt(f) << " | " << runInterval(n) << " | " << t(n)
        << " |\n";
  out << "\n";
  const auto below4 = [&](double n) {
    return runs.count(4) && runs[4].ci95 && final[n] < runs[4].ci95->first;
  };
  const bool high = final[1] >= 0.9 * best;
  out << "- 1 robot slow but high (final within 90 % of the best count's, and 2 or 4 robots reach "
         "the level sooner): "
      << verdict(high && (faster(2) || faster(4))) << " (1 robot " << fmt(final[1]) << " vs best "
      << fmt(best) << "; reached at " << t(1) << ").\n";
  out << "- 2-4 robots faster (both reach the level before 1 robot): "
      << verdict(faster(2) && faster(4)) << " (2: " << t(2) << ", 4: " << t(4) << ", 1: " << t(1)
      << ").\n";
  out << "- 8-16 robots worse from interference (both final means below 4 robots' 95 % "
         "interval): "
      << verdict(below4(8) && below4(16)) << " (8: " << fmt(final[8]) << ", 16: " << fmt(final[16])
      << ", 4: " << fmt(final[4]) << " " << runInterval(4) << ").\n\n";
}

// The L's form per puck range (experiment/lshape.hpp), beside the proportion in the goal: what
// the claim "the interior of the shape is not well-formed" is judged by.
void lshapeFormTable(std::ostream& out, const std::map<double, std::vector<double>>& interior,
                     const std::map<double, std::vector<double>>& coverage) {
  out << "\n| puck range (m) | interior share, mean | 95 % interval | stroke coverage, mean | "
         "95 % interval | n |\n|---|---|---|---|---|---|\n";
  for (const auto& [r, v] : interior) {
    const SampleSummary in = summarize(v);
    const auto c = coverage.find(r);
    const std::optional<SampleSummary> cov =
        c == coverage.end() ? std::nullopt : std::optional(summarize(c->second));
    out << "| " << fmt(r, 3) << " | " << fmt(in.mean) << " | " << interval(in, 2) << " | "
        << (cov ? fmt(cov->mean) + " | " + interval(*cov, 2) : std::string("- | -")) << " | "
        << in.n << " |\n";
  }
}

// One line: the longest range's mean interior share above the middle range's 95 % interval, or
// why it is not judged (runs.csv written before the trials measured the L).
void interiorClaim(std::ostream& out, const Study& s,
                   const std::map<double, std::vector<double>>& interior, double longest,
                   double middle) {
  out << "- Interior malformed at the longest range";
  if (!interior.count(longest) || !interior.count(middle)) {
    out << ": not judged (runs.csv has no " << kInteriorShareKey
        << " at the longest and the middle range: its trials predate the measure, or their field "
           "is no L; re-run the study to get it: zumotwin experiment "
        << s.exp.value("experiment", std::string("EXPERIMENT.yaml")) << " --out DIR)\n";
    return;
  }
  const SampleSummary at_long = summarize(interior.at(longest)),
                      at_mid = summarize(interior.at(middle));
  out << " (its mean interior share, pucks across the L's concavity and off its stroke, above "
         "the middle range's interval): "
      << verdict(at_mid.ci95 && at_long.mean > at_mid.ci95->second) << " (" << fmt(longest, 3)
      << " m: " << fmt(at_long.mean) << ", " << fmt(middle, 3) << " m: " << fmt(at_mid.mean) << " "
      << interval(at_mid, 2) << ").\n";
}

void lshapeClaims(std::ostream& out, const Study* s) {
  out << "### L shape and puck-sensing range\n\n";
  if (s == nullptr) {
    out << "Not measured: no folder of worlds/experiments/lshape.yaml given.\n\n";
    return;
  }
  const std::string key = "camera.puck_range";
  const auto finals = finalsByKey(*s, key, "proportion_in_goal");
  if (finals.size() < 3) {
    out << "Not measured: runs.csv has no final proportion_in_goal for the three camera.puck_range "
           "values.\n\n";
    return;
  }
  out << "| puck range (m) | final proportion, mean | 95 % interval | n |\n|---|---|---|---|\n";
  for (const auto& [r, v] : finals) {
    const SampleSummary sum = summarize(v);
    out << "| " << fmt(r, 3) << " | " << fmt(sum.mean) << " | " << interval(sum, 2) << " | "
        << sum.n << " |\n";
  }
  const auto interior = finalsByKey(*s, key, kInteriorShareKey);
  if (!interior.empty()) lshapeFormTable(out, interior, finalsByKey(*s, key, kStrokeCoverageKey));
  const double shortest = finals.begin()->first, middle = std::next(finals.begin())->first,
               longest = finals.rbegin()->first;
  const SampleSummary at_short = summarize(finals.begin()->second),
                      at_mid = summarize(std::next(finals.begin())->second);
  out << "\n- Gathered incompletely at the shortest range (its mean final proportion below the "
         "middle range's "
         "interval): "
      << verdict(at_mid.ci95 && at_short.mean < at_mid.ci95->first) << " (" << fmt(shortest, 3)
      << " m: " << fmt(at_short.mean) << ", " << fmt(middle, 3) << " m: " << fmt(at_mid.mean)
      << ").\n";
  interiorClaim(out, *s, interior, longest, middle);
  out << "- Final states: "
      << (fs::is_directory(s->dir / "renders")
              ? "see below."
              : "scripts/render-final.sh " + s->dir.string() + " adds final-state renders.")
      << "\n\n";
}

void perturbationClaims(std::ostream& out, const Study* s) {
  out << "### Recovery after all pucks are repositioned\n\n";
  const std::string key = "trial.reposition_pucks_at";
  if (s == nullptr || !s->exp.contains("set") || !s->exp["set"].contains(key)) {
    out << "Not measured: no folder of worlds/experiments/perturbation.yaml (with " << key
        << ") given.\n\n";
    return;
  }
  const double at = std::stod(s->exp["set"][key].get<std::string>());
  // The study has one condition (its grid is empty): the "condition" column is 0 throughout.
  const auto curves = curvesByKey(*s, "condition", "proportion_in_goal");
  if (curves.size() != 1 || curves.begin()->second.empty()) {
    out << "Not measured: aggregate.csv has no proportion_in_goal curve of one condition.\n\n";
    return;
  }
  const std::vector<Point>& c = curves.begin()->second;
  double before = 0, after = 1, end = c.back().mean;
  for (const Point& p : c) {
    if (p.t < at) before = p.mean;
    if (p.t >= at && p.t < at + 2.0) after = std::min(after, p.mean);
  }
  out << "Mean proportion in the goal just before the repositioning at " << fmt(at, 0)
      << " s: " << fmt(before) << "; lowest in the 2 s after: " << fmt(after) << "; at the end ("
      << fmt(c.back().t, 0) << " s): " << fmt(end)
      << ".\n\n- The curve recovers (drops at the repositioning, then ends at >= 90 % of its level "
         "before): "
      << verdict(after < before && end >= 0.9 * before) << ".\n\n";
}

using MaskCell = std::pair<int, int>;  // (puck mask, align mask)
using MaskCells = std::map<MaskCell, std::vector<double>>;
const MaskCell kPapersMasks{13, 18};
enum class MaskAxis { kPuck, kAlign };
int maskOf(const MaskCell& c, MaskAxis axis) {
  return axis == MaskAxis::kPuck ? c.first : c.second;
}
// On the cross through `centre`, the cells along which the `axis` mask varies.
bool onArm(const MaskCell& c, MaskAxis axis, const MaskCell& centre) {
  return axis == MaskAxis::kPuck ? c.second == centre.second : c.first == centre.first;
}

// The cell the experiment's `cross:` goes through (experiment.json keeps its values as text), none
// for a grid; a mask it does not name as a number is taken from the paper's pair.
std::optional<MaskCell> crossCentre(const nlohmann::json& exp) {
  if (!exp.contains("cross")) return std::nullopt;
  const nlohmann::json& cross = exp["cross"];
  const auto mask = [&](const char* key, int fallback) {
    const auto v = cross.contains(key) && cross[key].is_string()
                       ? number(cross[key].get<std::string>())
                       : std::nullopt;
    return v ? static_cast<int>(*v) : fallback;
  };
  return MaskCell{mask("robots.controller.puck_mask", kPapersMasks.first),
                  mask("robots.controller.align_mask", kPapersMasks.second)};
}

// Final proportion_in_goal of every ok run, per cell; empty when runs.csv lacks a column.
MaskCells maskCells(const Study& s) {
  MaskCells cells;
  const int p = s.runs.col("robots.controller.puck_mask"),
            a = s.runs.col("robots.controller.align_mask");
  const int m = s.runs.col("proportion_in_goal"), st = s.runs.col("status");
  if (p < 0 || a < 0 || m < 0 || st < 0) return cells;
  for (const auto& r : s.runs.rows) {
    if (r.size() != s.runs.header.size() || r[static_cast<std::size_t>(st)] != "ok") continue;
    const auto v = number(r[static_cast<std::size_t>(m)]);
    if (v)
      cells[{std::stoi(r[static_cast<std::size_t>(p)]), std::stoi(r[static_cast<std::size_t>(a)])}]
          .push_back(*v);
  }
  return cells;
}

std::map<MaskCell, double> cellMeans(const MaskCells& cells) {
  std::map<MaskCell, double> means;
  for (const auto& [cell, v] : cells) means[cell] = summarize(v).mean;
  return means;
}

// A rank that does not depend on the order of tied cells: 1 + the cells strictly better. Final
// proportions come in steps of 1/40, so ties are common at one trial per cell.
struct Rank {
  std::size_t rank = 0, tied = 0, of = 0;
};
template <typename Keep>
Rank rankOf(const std::map<MaskCell, double>& means, const MaskCell& cell, Keep keep) {
  Rank r;
  const double m = means.at(cell);
  for (const auto& [c, v] : means) {
    if (!keep(c)) continue;
    ++r.of;
    if (v > m) ++r.rank;
    if (v == m && c != cell) ++r.tied;
  }
  ++r.rank;
  return r;
}

std::string trialsPerCell(const MaskCells& cells) {
  std::size_t lo = SIZE_MAX, hi = 0;
  for (const auto& [cell, v] : cells) lo = std::min(lo, v.size()), hi = std::max(hi, v.size());
  if (lo == hi) return std::to_string(lo) + (lo == 1 ? " trial" : " trials") + " each";
  return std::to_string(lo) + "-" + std::to_string(hi) + " trials each";
}

// How far one trial of a cell is from another: the pooled standard deviation over the cells with
// two or more trials, so a reader can tell what a rank made from one trial per cell is worth.
void trialScatter(std::ostream& out, const MaskCells& cells,
                  const std::map<MaskCell, double>& means) {
  double squares = 0.0;
  std::size_t dof = 0, pooled = 0;
  for (const auto& [cell, v] : cells) {
    if (v.size() < 2) continue;
    const double mean = means.at(cell);
    for (const double x : v) squares += (x - mean) * (x - mean);
    dof += v.size() - 1;
    ++pooled;
  }
  if (pooled == 0) return;
  out << "Trials of one cell scatter with a pooled standard deviation of "
      << fmt(std::sqrt(squares / static_cast<double>(dof))) << " (" << pooled
      << " cells with 2 or more trials); a cell's mean over n trials is uncertain by about that "
         "over sqrt(n).\n\n";
}

// The rank of (13, 18) along each arm of the cross that holds it: among the puck masks at the
// centre's align mask, and among the align masks at the centre's puck mask.
void crossArms(std::ostream& out, const std::map<MaskCell, double>& means, const MaskCell& centre) {
  const auto arm = [&](MaskAxis axis) {
    const bool puck = axis == MaskAxis::kPuck;
    const std::string mine = puck ? "PUCK_MASK" : "ALIGN_MASK",
                      other = puck ? "ALIGN_MASK" : "PUCK_MASK";
    const int at = puck ? centre.second : centre.first;
    const std::string masks =
        (puck ? " puck masks at " : " align masks at ") + other + " " + std::to_string(at);
    if (!onArm(kPapersMasks, axis, centre)) return "(13, 18) is not among the" + masks;
    const Rank r =
        rankOf(means, kPapersMasks, [&](const MaskCell& c) { return onArm(c, axis, centre); });
    return mine + " " + std::to_string(maskOf(kPapersMasks, axis)) + " ranks " +
           std::to_string(r.rank) + " of " + std::to_string(r.of) + masks;
  };
  out << "The cells are the cross through (" << centre.first << ", " << centre.second
      << ") (`cross:`), not the whole grid: " << arm(MaskAxis::kPuck) << "; "
      << arm(MaskAxis::kAlign) << ". A pair far from both is not measured.\n\n";
}

// Mean of the cell means with and without `bit` in the `axis` mask (NaN for none).
std::pair<double, double> bitMarginal(const std::map<MaskCell, double>& means, MaskAxis axis,
                                      int bit, const std::optional<MaskCell>& cross) {
  std::vector<double> with, without;
  for (const auto& [c, v] : means) {
    if (cross && !onArm(c, axis, *cross)) continue;
    ((maskOf(c, axis) >> bit) & 1 ? with : without).push_back(v);
  }
  const auto mean = [](const std::vector<double>& x) {
    return x.empty() ? std::nan("") : summarize(x).mean;
  };
  return {mean(with), mean(without)};
}

// Which orderings matter: a bit whose cells do much better with it than without is one the
// controller should act on. On a cross each mask is taken along its own arm (the other fixed).
void orderBitTable(std::ostream& out, const std::map<MaskCell, double>& means,
                   const std::optional<MaskCell>& cross) {
  out << "Mean final proportion of the cells with and without each order bit ("
      << (cross ? "each mask along its own arm" : "all cells") << "):\n\n"
      << "| bit value | order (lines 5-16) | PUCK_MASK with | without | ALIGN_MASK with | "
         "without |\n"
      << "|---|---|---|---|---|---|\n";
  const auto meanText = [](double v) { return std::isnan(v) ? std::string("-") : fmt(v); };
  for (int bit = 0; bit < 6; ++bit) {
    const auto [pw, po] = bitMarginal(means, MaskAxis::kPuck, bit, cross);
    const auto [aw, ao] = bitMarginal(means, MaskAxis::kAlign, bit, cross);
    out << "| " << (1 << bit) << " | " << ctl::oc2OrderName(static_cast<std::uint8_t>(1 << bit))
        << " | " << meanText(pw) << " | " << meanText(po) << " | " << meanText(aw) << " | "
        << meanText(ao) << " |\n";
  }
  out << "\n";
}

void bestCells(std::ostream& out, const std::map<MaskCell, double>& means, const MaskCells& cells) {
  std::vector<std::pair<double, MaskCell>> ranked;
  for (const auto& [c, v] : means) ranked.push_back({v, c});
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  out << "Best cells (PUCK_MASK, ALIGN_MASK): ";
  for (std::size_t i = 0; i < std::min<std::size_t>(10, ranked.size()); ++i) {
    const MaskCell& c = ranked[i].second;
    out << (i ? ", " : "") << "(" << c.first << ", " << c.second << ") " << fmt(ranked[i].first)
        << " (n " << cells.at(c).size() << ")";
  }
  out << ".\n\n";
}

// Each `axis` mask's mean over every cell it is in: on a full grid a mask is averaged over all
// 64 of the other, so its rank is steadier than a cell's.
std::map<int, double> maskMeans(const std::map<MaskCell, double>& means, MaskAxis axis) {
  std::map<int, std::vector<double>> by_mask;
  for (const auto& [c, v] : means) by_mask[maskOf(c, axis)].push_back(v);
  std::map<int, double> out;
  for (const auto& [mask, v] : by_mask) out[mask] = summarize(v).mean;
  return out;
}

std::string maskRankText(const std::map<int, double>& by_mask, int mask) {
  const auto own = by_mask.find(mask);
  if (own == by_mask.end()) return "not measured";
  std::size_t rank = 1;
  auto best = by_mask.begin();
  for (auto it = by_mask.begin(); it != by_mask.end(); ++it) {
    if (it->second > own->second) ++rank;
    if (it->second > best->second) best = it;
  }
  return "ranks " + std::to_string(rank) + " of " + std::to_string(by_mask.size()) + " (" +
         fmt(own->second) + "; best " + std::to_string(best->first) + " at " + fmt(best->second) +
         ")";
}

void maskMarginalRanks(std::ostream& out, const std::map<MaskCell, double>& means) {
  out << "Averaged over every ALIGN_MASK, PUCK_MASK 13 "
      << maskRankText(maskMeans(means, MaskAxis::kPuck), kPapersMasks.first)
      << "; averaged over every PUCK_MASK, ALIGN_MASK 18 "
      << maskRankText(maskMeans(means, MaskAxis::kAlign), kPapersMasks.second) << ".\n\n";
}

void maskStudy(std::ostream& out, const Study& s) {
  const MaskCells cells = maskCells(s);
  if (cells.empty()) {
    out << "Not measured (`" << s.dir.string()
        << "`): runs.csv lacks the mask columns or proportion_in_goal.\n\n";
    return;
  }
  const std::map<MaskCell, double> means = cellMeans(cells);
  const std::optional<MaskCell> cross = crossCentre(s.exp);
  out << "`" << s.dir.string() << "` (" << s.exp.value("name", std::string())
      << "): cells finished " << cells.size();
  if (s.exp.contains("conditions")) out << " of " << s.exp["conditions"].size();
  out << ", " << trialsPerCell(cells) << ". ";
  if (!means.contains(kPapersMasks)) {
    out << "(13, 18) is not among them: not measured.\n\n";
    return;
  }
  const Rank r = rankOf(means, kPapersMasks, [](const MaskCell&) { return true; });
  out << "(13, 18): rank " << r.rank << " of " << r.of << " at " << fmt(means.at(kPapersMasks))
      << "; " << r.rank - 1 << " higher, " << r.tied << " tied.\n\n";
  bestCells(out, means, cells);
  trialScatter(out, cells, means);
  if (cross)
    crossArms(out, means, *cross);
  else
    maskMarginalRanks(out, means);
  orderBitTable(out, means, cross);
  out << "- 13/18 among the best masks (rank within the top 5 % of cells): "
      << verdict(r.rank <= std::max<std::size_t>(1, means.size() / 20)) << ".\n\n";
}

void masksClaims(std::ostream& out, const std::vector<const Study*>& studies) {
  out << "### PUCK_MASK x ALIGN_MASK\n\n";
  if (studies.empty()) out << "Not measured: no folder of worlds/experiments/masks.yaml given.\n\n";
  for (const Study* s : studies) maskStudy(out, *s);
}

// "key = value, ..." of the grid values a run of the study was made with (runs.csv's columns
// between "condition" and "trial"); "" when runs.csv does not list the run.
std::string conditionLabel(const Study& s, const std::string& run_id) {
  const int id = s.runs.col("run_id"), first = s.runs.col("condition") + 1,
            end = s.runs.col("trial");
  if (id < 0 || first < 1 || end < first) return "";
  for (const auto& r : s.runs.rows) {
    if (r.size() != s.runs.header.size() || r[static_cast<std::size_t>(id)] != run_id) continue;
    std::string label;
    for (int c = first; c < end; ++c) {
      if (!label.empty()) label += ", ";
      label += s.runs.header[static_cast<std::size_t>(c)] + " = " + r[static_cast<std::size_t>(c)];
    }
    return label;
  }
  return "";
}

// Final-state overhead renders made by scripts/render-final.sh (DIR/renders/<run-id>/*.png).
void rendersSection(std::ostream& out, const std::vector<Study>& studies,
                    const fs::path& report_dir) {
  bool heading = false;
  for (const Study& s : studies) {
    if (!fs::is_directory(s.dir / "renders")) continue;
    std::vector<fs::path> pngs;
    for (const auto& run : fs::directory_iterator(s.dir / "renders")) {
      if (!run.is_directory() || run.path().filename().string().starts_with(".")) continue;
      for (const auto& f : fs::directory_iterator(run.path()))
        if (f.path().extension() == ".png") pngs.push_back(f.path());
    }
    std::sort(pngs.begin(), pngs.end());
    for (const fs::path& png : pngs) {
      if (!heading) {
        out << "## Final states\n\nOverhead renders (scripts/render-final.sh: each run's own "
               "command re-run to its last time).\n\n";
        heading = true;
      }
      const std::string run = png.parent_path().filename().string();
      const std::string cond = conditionLabel(s, run);
      out << "![" << run << "](" << fs::relative(png, report_dir).string() << ")\n\n*"
          << s.exp.value("name", std::string()) << ", run " << run
          << (cond.empty() ? "" : ", " + cond) << ", " << png.stem().string() << "*\n\n";
    }
  }
}

void plotsSection(std::ostream& out, const std::vector<Study>& studies,
                  const fs::path& report_dir) {
  out << "## Plots\n\n";
  bool any = false;
  for (const Study& s : studies) {
    if (!fs::exists(s.dir / "plots")) continue;
    std::vector<fs::path> pngs;
    for (const auto& f : fs::directory_iterator(s.dir / "plots"))
      if (f.path().extension() == ".png") pngs.push_back(f.path());
    std::sort(pngs.begin(), pngs.end());
    for (const fs::path& png : pngs) {
      out << "![" << s.exp.value("name", std::string()) << ": " << png.stem().string() << "]("
          << fs::relative(png, report_dir).string() << ")\n\n";
      any = true;
    }
  }
  if (!any)
    out << "None: no plots/ in the folders given (aggregate with python3-matplotlib "
           "installed).\n\n";
  rendersSection(out, studies, report_dir);
}

// A hardware study's name in the comparison: randomised (which unknowns) or a point, and its
// profile.
std::string studyLabel(const Study& s) {
  std::string label = "point";
  if (const auto it = s.exp.find("randomize"); it != s.exp.end()) {
    std::string names;
    if (it->is_string()) names = it->get<std::string>();
    for (const auto& n : it->is_array() ? *it : json::array())
      names += (names.empty() ? "" : ", ") + n.get<std::string>();
    label = "randomised (" + names + ")";
  }
  const std::string profile = s.exp.value("profile", std::string());
  return label + ", " + (profile.empty() ? "defaults" : fs::path(profile).filename().string());
}

// The q-quantile of a sample (linear between order statistics, as numpy's default).
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Welch's 95 % interval of mean(b) - mean(a) (Welch-Satterthwaite degrees of freedom, rounded
// down to the integer the t quantile takes); none below 2 trials a side.
std::optional<std::pair<double, double>> welch95(const std::vector<double>& a,
                                                 const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) return std::nullopt;
  const auto moments = [](const std::vector<double>& v) {
    double m = 0, ss = 0;
    for (double x : v) m += x / static_cast<double>(v.size());
    for (double x : v) ss += (x - m) * (x - m);
    return std::pair{m, ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size())};
  };
  const auto [ma, va] = moments(a);
  const auto [mb, vb] = moments(b);
  const double se2 = va + vb;
  const double dof = se2 * se2 / (va * va / static_cast<double>(a.size() - 1) +
                                  vb * vb / static_cast<double>(b.size() - 1));
  const double t = se2 > 0 ? studentTQuantileTwoSided(
                                 0.95, std::max(1, static_cast<int>(std::floor(dof))))
                           : 0.0;
  const double half = t * std::sqrt(se2);
  return std::pair{mb - ma - half, mb - ma + half};
}

// One study's cells of a robot count: mean [95 %], the 5-95 % range of its trials, how many of
// the paper's trials that range holds, and (with_difference) the difference to the first study's
// trials with Welch's interval ("-" when the first study has none).
void studyCells(std::ostream& out, const std::vector<double>& v, const std::vector<int>& paper,
                bool with_difference, const std::vector<double>* first) {
  const double lo = quantile(v, 0.05), hi = quantile(v, 0.95);
  int inside = 0;
  for (int p : paper) inside += (p >= lo && p <= hi) ? 1 : 0;
  out << " " << fmt(summarize(v).mean, 1) << " " << interval(summarize(v), 1) << " | "
      << fmt(lo, 0) << "-" << fmt(hi, 0) << " | " << inside << " of 3 |";
  if (!with_difference) return;
  if (const auto d = first ? welch95(*first, v) : std::nullopt) {
    out << " " << fmt(0.5 * (d->first + d->second), 1) << " [" << fmt(d->first, 1) << ", "
        << fmt(d->second, 1) << "] |";
  } else {
    out << " - |";
  }
}

// Several Table I studies (a randomised one beside the point profile, or two profiles): per robot
// count each study's mean and the 5-95 % range of its trials, where one hardware trial falls if
// the twin is right; randomising the unknowns widens that range by what the register leaves open.
void hardwareComparison(std::ostream& out, const std::vector<const Study*>& studies) {
  if (studies.size() < 2) return;
  out << "## Table I: the studies side by side\n\n"
      << "Per study and robot count: the mean of its trials with the mean's 95 % interval, and "
         "the 5-95 % range of the trials themselves (where a single hardware trial would fall "
         "if the twin were right). A randomised study draws the named unknowns of the register "
         "per trial from their ranges (docs/unknowns.md), so its range holds what the unknowns "
         "leave open as well as the trial noise. Difference: each study's mean minus the first's, "
         "Welch's 95 % interval. Paper inside: how many of the paper's 3 trials lie in the "
         "study's 5-95 % range.\n\n";
  out << "| Robots | paper trials |";
  for (std::size_t i = 0; i < studies.size(); ++i)
    out << " " << i + 1 << ": " << studyLabel(*studies[i])
        << " mean [95 %] | 5-95 % | paper inside |" << (i ? " difference to 1 [95 %] |" : "");
  out << "\n|---|---|";
  for (std::size_t i = 0; i < studies.size(); ++i) out << (i ? "---|---|---|---|" : "---|---|---|");
  out << "\n";
  std::vector<std::map<double, std::vector<double>>> pucks;
  for (const Study* s : studies) pucks.push_back(finalsByKey(*s, "robots.count", "pucks_in_goal"));
  for (const auto& [count, paper] : kPaperTable) {
    out << "| " << count << " | " << paper[0] << ", " << paper[1] << ", " << paper[2] << " |";
    for (std::size_t i = 0; i < studies.size(); ++i) {
      const auto it = pucks[i].find(count);
      if (it == pucks[i].end() || it->second.empty()) {
        out << " not run | | |" << (i ? " |" : "");
        continue;
      }
      const auto first = pucks[0].find(count);
      studyCells(out, it->second, paper, i > 0,
                 first == pucks[0].end() ? nullptr : &first->second);
    }
    out << "\n";
  }
  out << "\n";
}

// The physics.fidelity values of a study's runs ("full" for runs.csv written before the column).
std::string fidelitiesOf(const Csv& runs) {
  const int c = runs.col("physics_fidelity");
  if (c < 0) return "full";
  std::set<std::string> seen;
  for (const auto& row : runs.rows)
    if (c < static_cast<int>(row.size())) seen.insert(row[static_cast<std::size_t>(c)]);
  std::string out;
  for (const std::string& f : seen) out += (out.empty() ? "" : " and ") + f;
  return out.empty() ? "full" : out;
}

}  // namespace

void writeReport(const std::vector<fs::path>& dirs, const fs::path& out_file) {
  std::vector<Study> studies;
  for (const fs::path& d : dirs) {
    Study s{d, json(), readCsv(d / "runs.csv"), Csv{}};
    try {
      s.exp = json::parse(readTextFile(d / "experiment.json"));
    } catch (const json::exception&) {
      throw InputError(d.string(), "experiment.json",
                       "an experiment folder (written by zumotwin experiment)");
    }
    // Only the studies judged by their curves need aggregate.csv (a mask sweep's is large).
    const std::string kind = s.exp.value("report", std::string());
    if (kind == "robots" || kind == "perturbation") s.aggregate = readCsv(d / "aggregate.csv");
    if (s.runs.header.empty())
      throw InputError(d.string(), "runs.csv", "an aggregated folder (zumotwin aggregate DIR)");
    studies.push_back(std::move(s));
  }
  const auto find = [&](const std::string& report) -> const Study* {
    for (const Study& s : studies)
      if (s.exp.value("report", std::string()) == report) return &s;
    return nullptr;
  };
  const fs::path file = out_file.empty() ? dirs.at(0) / "report.md" : out_file;
  std::ostringstream out;
  out << "# Validation report: the twin against the paper\n\n"
      << "A measurement, not a target: every number below comes from the folders listed, every "
         "verdict from the "
         "rule printed beside it. Where the twin disagrees with the hardware or the paper's "
         "simulator, it says so.\n\n"
      << "Folders:\n";
  for (const Study& s : studies) {
    out << "- `" << s.dir.string() << "`: " << s.exp.value("name", std::string()) << " ("
        << s.exp.value("experiment", std::string()) << "), " << s.runs.rows.size()
        << " finished runs, physics.fidelity " << fidelitiesOf(s.runs) << "\n";
  }
  out << "\n";
  hardwareSection(out, find("hardware"));
  std::vector<const Study*> hardware;
  for (const Study& s : studies)
    if (s.exp.value("report", std::string()) == "hardware") hardware.push_back(&s);
  hardwareComparison(out, hardware);
  out << "## The paper's qualitative claims\n\n";
  robotsClaims(out, find("robots"));
  lshapeClaims(out, find("lshape"));
  perturbationClaims(out, find("perturbation"));
  std::vector<const Study*> masks;
  for (const Study& s : studies)
    if (s.exp.value("report", std::string()) == "masks") masks.push_back(&s);
  masksClaims(out, masks);
  plotsSection(out, studies, fs::absolute(file).parent_path());
  writeFileAtomically(file, out.str());
}

}  // namespace zt::exp
