#include "core/post/Table5.h"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "core/InputError.h"

namespace rotorsim {
namespace {

const SensorAnalysis& sensorOf(const RunUpAnalysis& a, const std::string& name) {
  for (const auto& s : a.sensors)
    if (s.name == name) return s;
  std::string all;
  for (const auto& s : a.sensors) all += (all.empty() ? "" : ", ") + s.name;
  throw InputError(fmt::format("Table 5: the analysis has no sensor '{}' (sensors: {})", name, all));
}

const char* const kJournal = "journal in ring";

std::vector<SpeedRange> rangesOf(const SensorAnalysis& s) {
  std::vector<SpeedRange> out;
  for (const auto& r : s.whip.ranges) out.push_back({r.from, r.to, false, r.meanFrequency, r.meanRatioToShaft, r.strongestIn});
  return out;
}

// The row candidates: the journal's branches, or all when none is labelled so.
std::vector<SpeedRange> journalBranches(const std::vector<SpeedRange>& all) {
  std::vector<SpeedRange> j;
  for (const auto& r : all)
    if (r.strongestIn == kJournal) j.push_back(r);
  return j.empty() ? all : j;
}

std::string branchList(const std::vector<SpeedRange>& ranges) {
  std::string out;
  for (const auto& r : ranges) {
    out += fmt::format("{}{}", out.empty() ? "" : ", ", fmt::format("{:.0f}–{:.0f}", r.from, r.to));
    if (std::isfinite(r.frequency))
      out += fmt::format(" ({:.0f} Hz, {:.2f}X{}{})", r.frequency, r.ratioToShaft, r.strongestIn.empty() ? "" : ", ",
                         r.strongestIn);
  }
  return out;
}

// The widest of the ranges for which `keep` holds; not found if none.
template <class Keep>
SpeedRange widest(const std::vector<SpeedRange>& ranges, Keep keep) {
  SpeedRange best;
  for (const auto& r : ranges)
    if (keep(r) && (!best.found() || r.to - r.from > best.to - best.from)) best = r;
  return best;
}

std::string range(const SpeedRange& r) {
  if (!r.found()) return "–";
  if (r.openEnd) return fmt::format("from ≈ {:.0f}", r.from);
  return fmt::format("{:.0f}–{:.0f}", r.from, r.to);
}

std::string value(double v, const char* format) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "–";
}

nlohmann::json rangeJson(const SpeedRange& r) {
  if (!r.found()) return nullptr;
  if (r.openEnd) return {{"from_Hz", r.from}, {"to_Hz", nullptr}};
  return {{"from_Hz", r.from}, {"to_Hz", r.to}};
}

nlohmann::json numberJson(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

OilWhips oilWhips(const std::vector<SpeedRange>& diskBranches, double resonanceHz,
                  const std::vector<SpeedRange>& bearingBranches) {
  OilWhips w;
  const std::vector<SpeedRange> disk = journalBranches(diskBranches);
  w.first = widest(disk, [resonanceHz](const SpeedRange& r) { return r.from < resonanceHz; });
  w.second = widest(disk, [resonanceHz](const SpeedRange& r) { return r.from >= resonanceHz; });
  const std::vector<SpeedRange> plane = journalBranches(bearingBranches);  // sorted by start
  // The bearing plane sees the 2nd whip too, as its candidate starting nearest the disk's
  // 2nd: the 3rd starts later than that one, it is not the 2nd again a few Hz later.
  if (!plane.empty() && w.second.found()) {
    const SpeedRange* planeSecond = &plane.front();
    for (const SpeedRange& r : plane)
      if (std::abs(r.from - w.second.from) < std::abs(planeSecond->from - w.second.from)) planeSecond = &r;
    if (plane.back().from > w.second.from && plane.back().from > planeSecond->from) w.third = plane.back();
  }
  return w;
}

std::vector<Table5Column> paperTable5Columns() {
  // Seed paper, Sect. 3, Table 5 (docs/model.md#what-the-study-reports repeats it); the 1X resonance of the
  // measurement also in the text to Fig. 10a. The third oil whip at the bearing plane:
  // Sect. 3, text to Figs. 11-12 ("from f ~ 2500 Hz", both models, not measured there).
  // F_min: Sect. 3, text to Fig. 13 (two-phase model, F_i = 0.85, F_a = 0.92 at 2415 Hz).
  Table5Column measured;
  measured.name = "Measurement (paper)";
  measured.source = "seed paper Sect. 3, Table 5 (100 s run-up, probe at S2)";
  measured.whip1 = {333, 1033};
  measured.whip2 = {1383, 2633};
  measured.resonance = 1133;
  measured.note = "bearing plane and lubricant fraction not measured";
  Table5Column hs;
  hs.name = "Half-Sommerfeld (paper)";
  hs.source = "seed paper Sect. 3, Table 5; 3rd oil whip: text to Figs. 11-12";
  hs.whip1 = {658, 1038};
  hs.whip2 = {1329, 2368};
  hs.whip3 = {2500, NAN, true};
  hs.resonance = 1126;
  hs.note = "F_min not reported: no cavitation model";
  Table5Column tp;
  tp.name = "Two-phase (paper)";
  tp.source = "seed paper Sect. 3, Table 5; 3rd oil whip: text to Figs. 11-12; F_min: text to Fig. 13";
  tp.whip1 = {670, 1070};
  tp.whip2 = {1303, 2511};
  tp.whip3 = {2500, NAN, true};
  tp.resonance = 1115;
  tp.fMinInner = 0.85;
  tp.fMinOuter = 0.92;
  tp.fMinInnerSpeed = tp.fMinOuterSpeed = 2415;
  return {measured, hs, tp};
}

Table5Column table5Column(const RunUpAnalysis& a, const std::string& name, const std::string& source,
                          const std::string& diskSensor, const std::string& bearingSensor) {
  Table5Column c;
  c.name = name;
  c.source = source;
  const SensorAnalysis& disk = sensorOf(a, diskSensor);
  c.resonance = disk.whip.resonance.rotorSpeed;
  c.resonanceAtEdge = disk.whip.resonance.atEdge;
  c.diskBranches = rangesOf(disk);
  c.bearingBranches = rangesOf(sensorOf(a, bearingSensor));
  const OilWhips w = oilWhips(c.diskBranches, c.resonance, c.bearingBranches);
  c.whip1 = w.first;
  c.whip2 = w.second;
  c.whip3 = w.third;
  // F_min per film kind: film names end in ".inner" / ".outer" (core/runup/RunUpSimulation.cpp).
  auto endsWith = [](const std::string& s, const std::string& t) {
    return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
  };
  for (const auto& f : a.films) {
    if (!f.minFraction.found) continue;
    const bool inner = endsWith(f.name, ".inner"), outer = endsWith(f.name, ".outer");
    double& v = inner ? c.fMinInner : c.fMinOuter;
    double& at = inner ? c.fMinInnerSpeed : c.fMinOuterSpeed;
    if (!inner && !outer) continue;
    if (!std::isfinite(v) || f.minFraction.value < v) v = f.minFraction.value, at = f.minFraction.rotorSpeed;
    double& patch = inner ? c.fMinPatchInner : c.fMinPatchOuter;
    if (f.minPatchFraction.found && (!std::isfinite(patch) || f.minPatchFraction.value < patch))
      patch = f.minPatchFraction.value;
  }
  return c;
}

Table5 buildTable5(const RunUpAnalysis& hs, const std::string& hsSource, const RunUpAnalysis& tp,
                   const std::string& tpSource, const std::string& diskSensor, const std::string& bearingSensor) {
  Table5 t;
  t.diskSensor = diskSensor;
  t.bearingSensor = bearingSensor;
  t.columns = paperTable5Columns();
  t.columns.push_back(table5Column(hs, "Half-Sommerfeld (rotorsim)", hsSource, diskSensor, bearingSensor));
  // Half-Sommerfeld has no lubricant fraction (F = 1 by definition): no F_min, as in the paper.
  Table5Column& h = t.columns.back();
  h.fMinInner = h.fMinOuter = h.fMinInnerSpeed = h.fMinOuterSpeed = std::numeric_limits<double>::quiet_NaN();
  h.fMinPatchInner = h.fMinPatchOuter = std::numeric_limits<double>::quiet_NaN();
  t.columns.push_back(table5Column(tp, "Two-phase (rotorsim)", tpSource, diskSensor, bearingSensor));
  const auto& w = sensorOf(tp, diskSensor).waterfall.window;
  const auto& p = tp.params.whip;
  t.detection = fmt::format(
      "Hann window {:.1f} ms ({} rule), bin width {:.1f} Hz, {:.1f} Hz of rotor speed per window, 75 % overlap; "
      "branch: in-band peak ({:.2g}-{:.2g} X) above {:.2g} um and {:.3g} x the slice median, gaps < {:.0f} Hz "
      "merged, >= {} slices",
      w.duration * 1e3, w.rule, w.binWidth, w.speedChangePerWindow, p.bandLowOrder, p.bandHighOrder,
      p.absoluteThreshold, p.relativeThreshold, p.mergeGap, p.minSlices);
  return t;
}

std::string table5Markdown(const Table5& t) {
  std::string s = fmt::format("Rotor response at the centre disk ({}) and the bearing plane ({}), rotor speed in Hz.\n\n",
                              t.diskSensor, t.bearingSensor);
  s += "| |";
  for (const auto& c : t.columns) s += fmt::format(" {} |", c.name);
  s += "\n|---|";
  for (std::size_t k = 0; k < t.columns.size(); ++k) s += "---|";
  s += "\n";
  auto row = [&](const std::string& label, auto cell) {
    s += fmt::format("| {} |", label);
    for (const auto& c : t.columns) s += fmt::format(" {} |", cell(c));
    s += "\n";
  };
  row("1st oil whip [Hz]", [](const Table5Column& c) { return range(c.whip1); });
  row("2nd oil whip [Hz]", [](const Table5Column& c) { return range(c.whip2); });
  row("Synchr. resonance [Hz]", [](const Table5Column& c) {
    return fmt::format("{}{}", value(c.resonance, "{:.0f}"), c.resonanceAtEdge ? " (at the record's edge)" : "");
  });
  row(fmt::format("3rd oil whip, bearing plane {} [Hz]", t.bearingSensor),
      [](const Table5Column& c) { return range(c.whip3); });
  row("F_min inner / outer film [-]", [](const Table5Column& c) {
    if (!std::isfinite(c.fMinInner) && !std::isfinite(c.fMinOuter)) return std::string("–");
    return fmt::format("{} / {}", value(c.fMinInner, "{:.3f}"), value(c.fMinOuter, "{:.3f}"));
  });
  row("F_min at rotor speed [Hz]", [](const Table5Column& c) {
    if (!std::isfinite(c.fMinInnerSpeed)) return std::string("–");
    return fmt::format("{} / {}", value(c.fMinInnerSpeed, "{:.0f}"), value(c.fMinOuterSpeed, "{:.0f}"));
  });
  // The patch means' F_min (what converges with the grid) only where a column has it.
  bool anyPatch = false;
  for (const Table5Column& c : t.columns) anyPatch = anyPatch || std::isfinite(c.fMinPatchInner);
  if (anyPatch)
    row("F_min over 22.5° x L/4 patches [-]", [](const Table5Column& c) {
      if (!std::isfinite(c.fMinPatchInner) && !std::isfinite(c.fMinPatchOuter)) return std::string("–");
      return fmt::format("{} / {}", value(c.fMinPatchInner, "{:.3f}"), value(c.fMinPatchOuter, "{:.3f}"));
    });
  row(fmt::format("All branches found at {} [Hz]", t.diskSensor), [](const Table5Column& c) {
    if (c.diskBranches.empty()) return std::string(c.source.rfind("seed paper", 0) == 0 ? "" : "none");
    return branchList(c.diskBranches);
  });
  row(fmt::format("All branches found at {} [Hz]", t.bearingSensor), [](const Table5Column& c) {
    if (c.bearingBranches.empty()) return std::string(c.source.rfind("seed paper", 0) == 0 ? "" : "none");
    return branchList(c.bearingBranches);
  });
  s += "\nSources:\n\n";
  for (const auto& c : t.columns)
    s += fmt::format("- {}: {}{}\n", c.name, c.source, c.note.empty() ? std::string() : fmt::format(" ({})", c.note));
  if (!t.detection.empty()) s += fmt::format("\nDetection (rotorsim columns, the same for both models): {}.\n", t.detection);
  s += "\nRow rules (rotorsim columns): the candidates are the journal's whip branches (strongest in the "
       "journal-in-ring spectrum; all branches of a sensor where none is); 1st oil whip = the widest candidate "
       "at the disk starting below the synchronous resonance, 2nd = the widest starting at or above it; 3rd = "
       "the latest candidate at the bearing plane if it starts after the 2nd began; F_min = the lowest over the "
       "bearings' inner / outer films. Branches: speed range (mean frequency, whirl ratio to the shaft, where "
       "strongest).\n";
  return s;
}

nlohmann::json table5Json(const Table5& t) {
  nlohmann::json cols = nlohmann::json::array();
  for (const auto& c : t.columns) {
    nlohmann::json disk = nlohmann::json::array(), plane = nlohmann::json::array();
    nlohmann::json diskDetail = nlohmann::json::array(), planeDetail = nlohmann::json::array();
    auto detail = [](const SpeedRange& r) {
      return nlohmann::json{{"from_Hz", r.from},
                            {"to_Hz", r.to},
                            {"mean_frequency_Hz", numberJson(r.frequency)},
                            {"whirl_ratio_to_shaft", numberJson(r.ratioToShaft)},
                            {"strongest_in", r.strongestIn.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.strongestIn)}};
    };
    for (const auto& r : c.diskBranches) disk.push_back({r.from, r.to}), diskDetail.push_back(detail(r));
    for (const auto& r : c.bearingBranches) plane.push_back({r.from, r.to}), planeDetail.push_back(detail(r));
    cols.push_back({{"name", c.name},
                    {"source", c.source},
                    {"note", c.note},
                    {"oil_whip_1_Hz", rangeJson(c.whip1)},
                    {"oil_whip_2_Hz", rangeJson(c.whip2)},
                    {"oil_whip_3_bearing_plane_Hz", rangeJson(c.whip3)},
                    {"synchronous_resonance_Hz", numberJson(c.resonance)},
                    {"synchronous_resonance_at_edge", c.resonanceAtEdge},
                    {"lubricant_fraction_min_inner", numberJson(c.fMinInner)},
                    {"lubricant_fraction_min_outer", numberJson(c.fMinOuter)},
                    {"lubricant_fraction_min_inner_at_speed_Hz", numberJson(c.fMinInnerSpeed)},
                    {"lubricant_fraction_min_outer_at_speed_Hz", numberJson(c.fMinOuterSpeed)},
                    {"lubricant_fraction_min_patch_inner", numberJson(c.fMinPatchInner)},
                    {"lubricant_fraction_min_patch_outer", numberJson(c.fMinPatchOuter)},
                    {"disk_branches_Hz", disk},
                    {"bearing_plane_branches_Hz", plane},
                    {"disk_branches", diskDetail},
                    {"bearing_plane_branches", planeDetail}});
  }
  return {{"disk_sensor", t.diskSensor}, {"bearing_sensor", t.bearingSensor}, {"detection", t.detection},
          {"columns", cols}};
}

}  // namespace rotorsim
