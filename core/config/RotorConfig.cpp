#include "core/config/RotorConfig.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/InputError.h"
#include "core/dynamics/TimeIntegrator.h"
#include "core/rotor/PaperRotorAsset.h"

namespace rotorsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
  double lo = -kInf, hi = kInf;
  bool loOpen = false, hiOpen = false;  // strict bounds
  std::string text() const {
    if (lo == -kInf && hi == kInf) return "a finite number";
    if (hi == kInf) return fmt::format("{} {:g}", loOpen ? ">" : ">=", lo);
    if (lo == -kInf) return fmt::format("{} {:g}", hiOpen ? "<" : "<=", hi);
    return fmt::format("in {}{:g}, {:g}{}", loOpen ? "(" : "[", lo, hi, hiOpen ? ")" : "]");
  }
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (loOpen ? !(v > lo) : !(v >= lo)) return false;
    if (hiOpen ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
};
const Range kPositive{0.0, kInf, true, false};
const Range kNonNegative{0.0, kInf, false, false};
const Range kAny{};
Range closed(double lo, double hi) { return {lo, hi, false, false}; }
// A run-up's simulated time and its recording intervals: up to 1e6 s (11.6 days), far beyond
// any run that can be computed, but small enough that the sample counts fit a long.
const Range kRunUpTime{0.0, kMaxRunUpDuration, true, false};
constexpr double kMaxShaftElements = 1000;
const Range kRunUpInterval{0.0, kMaxRunUpDuration * 1e3, true, false};  // [ms]

// Reads one TOML table, remembering which keys were read, so that any other key is an error.
class TableReader {
 public:
  TableReader(const std::string& file, const toml::table& t, std::string path, RotorConfig& cfg)
      : file_(file), t_(t), path_(std::move(path)), cfg_(cfg) {}

  std::string where(const toml::node* n) const {
    const auto& src = (n ? n->source() : t_.source());
    return src.begin.line > 0 ? fmt::format("{}:{}", file_, src.begin.line) : file_;
  }
  std::string key(std::string_view k) const { return path_.empty() ? std::string(k) : path_ + "." + std::string(k); }
  bool has(std::string_view k) const { return t_.contains(k); }
  std::string whereKey(std::string_view k) const { return where(t_.get(k)); }

  // A number in `unit`; `scale` converts it to SI. Without a default the key is required.
  // `origin` says where a value left out comes from in the report of defaults: "default"
  // (built in) or e.g. "from [material]" (inherited).
  double number(std::string_view k, const char* unit, Range r, std::optional<double> def = {},
                double scale = 1.0, const char* origin = "default") {
    read_.insert(std::string(k));
    const toml::node* n = t_.get(k);
    if (!n) {
      if (!def)
        throw InputError(fmt::format("{}: {}: missing value, must be {} [{}]", where(nullptr), key(k), r.text(), unit));
      cfg_.defaultsUsed.push_back(fmt::format("{} = {:g} [{}] ({})", key(k), *def, unit, origin));
      return *def * scale;
    }
    std::optional<double> v = n->value<double>();
    if (!v || n->is_boolean())
      throw InputError(fmt::format("{}: {} = {}: must be a number, {} [{}]", where(n), key(k), show(n), r.text(), unit));
    if (!r.contains(*v))
      throw InputError(fmt::format("{}: {} = {:g}: must be {} [{}]", where(n), key(k), *v, r.text(), unit));
    // The range is stated in the file's unit; the value must also survive the conversion to SI
    // (1e308 GPa is in "> 0" but is inf in Pa).
    if (!std::isfinite(*v * scale))
      throw InputError(fmt::format("{}: {} = {:g}: too large (not finite in SI units) [{}]", where(n), key(k), *v, unit));
    return *v * scale;
  }
  int integer(std::string_view k, int lo, int hi, std::optional<int> def = {}) {
    read_.insert(std::string(k));
    const toml::node* n = t_.get(k);
    if (!n) {
      if (!def)
        throw InputError(fmt::format("{}: {}: missing value, must be an integer in [{}, {}]", where(nullptr), key(k), lo, hi));
      cfg_.defaultsUsed.push_back(fmt::format("{} = {} (default)", key(k), *def));
      return *def;
    }
    std::optional<int64_t> v = n->is_integer() ? n->value<int64_t>() : std::nullopt;
    if (!v || *v < lo || *v > hi)
      throw InputError(fmt::format("{}: {} = {}: must be an integer in [{}, {}]", where(n), key(k), show(n), lo, hi));
    return static_cast<int>(*v);
  }
  std::string string(std::string_view k, const std::vector<std::string>& allowed, std::optional<std::string> def = {}) {
    read_.insert(std::string(k));
    const toml::node* n = t_.get(k);
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    if (!n) {
      if (!def) throw InputError(fmt::format("{}: {}: missing value, must be one of {}", where(nullptr), key(k), list));
      cfg_.defaultsUsed.push_back(fmt::format("{} = \"{}\" (default)", key(k), *def));
      return *def;
    }
    std::optional<std::string> v = n->value<std::string>();
    if (!v) throw InputError(fmt::format("{}: {} = {}: must be a string", where(n), key(k), show(n)));
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *v) == allowed.end())
      throw InputError(fmt::format("{}: {} = \"{}\": must be one of {}", where(n), key(k), *v, list));
    return *v;
  }
  std::string name(std::string_view k, const std::string& def) {
    read_.insert(std::string(k));
    const toml::node* n = t_.get(k);
    if (!n) return def;
    std::optional<std::string> v = n->value<std::string>();
    if (!v || v->empty()) throw InputError(fmt::format("{}: {} = {}: must be a non-empty string", where(n), key(k), show(n)));
    return *v;
  }
  // The name of a disk, sensor or bearing: it becomes part of column and HDF5 group names
  // ("B1.inner", "S2.x"), so letters, digits, '_' and '-' only, and unique among all names
  // in `taken` (which it joins).
  std::string identifier(std::string_view k, const std::string& def, std::set<std::string>& taken) {
    const std::string v = name(k, def);
    const toml::node* n = t_.get(k);
    const bool ok = v.size() <= 64 && std::all_of(v.begin(), v.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
    if (!ok)
      throw InputError(fmt::format("{}: {} = \"{}\": must be at most 64 letters, digits, '_' or '-' (it names "
                                   "columns and groups of the run file)",
                                   where(n), key(k), v));
    if (!taken.insert(v).second)
      throw InputError(fmt::format("{}: {} = \"{}\": the name is already used by another disk, sensor or bearing",
                                   where(n), key(k), v));
    return v;
  }
  // Marks a sub-table or array as handled by the caller.
  void consumed(std::string_view k) { read_.insert(std::string(k)); }

  // Any key that was not read is unknown here.
  void finish() const {
    for (const auto& [k, n] : t_) {
      if (read_.count(std::string(k.str()))) continue;
      std::string known;
      for (const auto& r : read_) known += (known.empty() ? "" : ", ") + r;
      throw InputError(fmt::format("{}: {} = {}: unknown key here (known: {})", where(&n), key(k.str()), show(&n), known));
    }
  }

  static std::string show(const toml::node* n) {
    std::ostringstream s;
    if (n->is_table()) s << "{...}";
    else if (n->is_array()) s << "[...]";
    else n->visit([&](const auto& v) { s << v; });
    return s.str();
  }

 private:
  const std::string& file_;
  const toml::table& t_;
  std::string path_;
  RotorConfig& cfg_;
  std::set<std::string> read_;
};

const toml::table* subTable(TableReader& r, const toml::table& root, std::string_view k) {
  r.consumed(k);
  const toml::node* n = root.get(k);
  if (!n) return nullptr;
  if (!n->is_table()) throw InputError(fmt::format("{}: {}: must be a table [{}]", r.where(n), k, k));
  return n->as_table();
}

// An array of tables ([[name]]); an absent key is an empty list.
std::vector<const toml::table*> tableArray(TableReader& r, const toml::table& root, std::string_view k) {
  r.consumed(k);
  std::vector<const toml::table*> out;
  const toml::node* n = root.get(k);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) throw InputError(fmt::format("{}: {}: must be an array of tables [[{}]]", r.where(n), k, k));
  for (const auto& e : *a) {
    if (!e.is_table()) throw InputError(fmt::format("{}: {}: must be an array of tables [[{}]]", r.where(&e), k, k));
    out.push_back(e.as_table());
  }
  return out;
}

// `inherited`: def is the config's [material] (a shaft segment's keys left out), not the
// built-in steel.
ShaftMaterial readMaterial(TableReader& r, const ShaftMaterial& def, bool inherited = false) {
  const char* origin = inherited ? "from [material]" : "default";
  ShaftMaterial m;
  m.youngsModulus = r.number("youngs_modulus_GPa", "GPa", kPositive, def.youngsModulus / 1e9, 1e9, origin);
  if (r.has("shear_modulus_GPa")) {
    // E and G given: nu = E/(2G) - 1, which must lie in (-1, 0.5) for an isotropic solid.
    const double G = r.number("shear_modulus_GPa", "GPa", {m.youngsModulus / 3e9, kInf, true, false}, {}, 1e9);
    m.poissonRatio = m.youngsModulus / (2.0 * G) - 1.0;
    if (r.has("poisson_ratio"))
      throw InputError(fmt::format("{}: {}: give poisson_ratio or shear_modulus_GPa, not both",
                                   r.where(nullptr), r.key("shear_modulus_GPa")));
  } else {
    m.poissonRatio = r.number("poisson_ratio", "-", {-1.0, 0.5, true, true}, def.poissonRatio, 1.0, origin);
  }
  m.density = r.number("density_kg_m3", "kg/m^3", kPositive, def.density, 1.0, origin);
  return m;
}

void readFilm(TableReader& r, FilmBearingSpec& f, bool floating) {
  f.innerClearance = r.number("inner_clearance_um", "um", kPositive, {}, 1e-6);
  f.innerLength = r.number("inner_length_mm", "mm", kPositive, {}, 1e-3);
  f.supplyPressure = r.number("supply_pressure_bar", "bar gauge", kNonNegative, 2.0, 1e5);
  f.supplyTemperature = r.number("supply_temperature_K", "K", {200.0, 600.0}, 310.0);
  f.ambientPressure = r.number("ambient_pressure_bar", "bar absolute", kPositive, 1.01, 1e5);
  if (!floating) {
    f.grooveWidth = r.number("groove_width_mm", "mm", {0.0, f.innerLength * 1e3, false, true}, 0.0, 1e-3);
    return;
  }
  f.outerClearance = r.number("outer_clearance_um", "um", kPositive, {}, 1e-6);
  f.outerLength = r.number("outer_length_mm", "mm", kPositive, {}, 1e-3);
  // The housing's groove sits in the outer film, the ring's holes open into the inner one:
  // each must be narrower than its film.
  f.grooveWidth = r.number("groove_width_mm", "mm", {0.0, f.outerLength * 1e3, false, true}, 0.0, 1e-3);
  f.ringOuterDiameter = r.number("ring_outer_diameter_mm", "mm", kPositive, {}, 1e-3);
  f.ringWidth = r.number("ring_width_mm", "mm", kPositive, f.outerLength * 1e3, 1e-3);
  f.ringDensity = r.number("ring_density_kg_m3", "kg/m^3", kPositive, 7850.0);
  f.holeCount = r.integer("holes", 0, 64, 6);
  f.holeDiameter = r.number("hole_diameter_mm", "mm", {0.0, f.innerLength * 1e3, true, true}, 1.5, 1e-3);
}

// The ring must be a ring: its outer diameter above its bore, the journal plus the inner
// film's two clearances (else its mass and inertia come out negative).
void requireRingAroundJournal(TableReader& r, const FilmBearingSpec& f, double journalDiameter) {
  const double bore = journalDiameter + 2.0 * f.innerClearance;
  if (!(f.ringOuterDiameter > bore))
    throw InputError(fmt::format("{}: {} = {:g}: must be > {:g}, the ring's bore (journal {:g} mm + 2 x inner "
                                 "clearance) [mm]",
                                 r.whereKey("ring_outer_diameter_mm"), r.key("ring_outer_diameter_mm"),
                                 f.ringOuterDiameter * 1e3, bore * 1e3, journalDiameter * 1e3));
}

// The kind of support and what it needs: the eight coefficients of a linear support, or the
// film geometry of a plain or floating-ring bearing (timoshenko and jeffcott rotors alike).
void readSupport(TableReader& r, BearingSpec& b) {
  parseSupportType(r.string("type", {"rigid", "linear", "plain", "floating-ring"}), b.type);
  if (b.type == SupportType::Linear) {
    LinearSupport& l = b.linear;
    l.kxx = r.number("kxx_N_m", "N/m", kAny, 0.0);
    l.kxy = r.number("kxy_N_m", "N/m", kAny, 0.0);
    l.kyx = r.number("kyx_N_m", "N/m", kAny, 0.0);
    l.kyy = r.number("kyy_N_m", "N/m", kAny, 0.0);
    l.cxx = r.number("cxx_N_s_m", "N s/m", kAny, 0.0);
    l.cxy = r.number("cxy_N_s_m", "N s/m", kAny, 0.0);
    l.cyx = r.number("cyx_N_s_m", "N s/m", kAny, 0.0);
    l.cyy = r.number("cyy_N_s_m", "N s/m", kAny, 0.0);
  } else if (b.type == SupportType::Plain || b.type == SupportType::FloatingRing) {
    readFilm(r, b.film, b.type == SupportType::FloatingRing);
  }
}

void readTimoshenko(const std::string& file, const toml::table& root, TableReader& top, RotorConfig& cfg) {
  RotorSpec& s = cfg.rotor;
  ShaftMaterial material;
  bool materialGiven = false;
  if (const toml::table* t = subTable(top, root, "material")) {
    TableReader r(file, *t, "material", cfg);
    material = readMaterial(r, material);
    r.finish();
    materialGiven = true;
  }

  const auto shaft = tableArray(top, root, "shaft");
  if (shaft.empty())
    throw InputError(fmt::format("{}: shaft: missing value, must be at least one [[shaft]] segment", top.where(nullptr)));
  for (size_t i = 0; i < shaft.size(); ++i) {
    TableReader r(file, *shaft[i], fmt::format("shaft[{}]", i), cfg);
    ShaftSegmentSpec seg;
    seg.length = r.number("length_mm", "mm", kPositive, {}, 1e-3);
    seg.section.outerDiameter = r.number("outer_diameter_mm", "mm", kPositive, {}, 1e-3);
    seg.section.boreDiameter =
        r.number("bore_diameter_mm", "mm", Range{0.0, seg.section.outerDiameter * 1e3, false, true}, 0.0, 1e-3);
    seg.section.material = readMaterial(r, material, materialGiven);
    r.finish();
    s.segments.push_back(seg);
  }
  const double L = s.shaftLength();
  const Range onShaft = closed(0.0, L * 1e3);
  std::set<std::string> names;  // of disks, sensors and bearings: one namespace in the run file

  const auto disks = tableArray(top, root, "disks");
  for (size_t i = 0; i < disks.size(); ++i) {
    const toml::table* t = disks[i];
    TableReader r(file, *t, fmt::format("disks[{}]", i), cfg);
    DiskSpec d;
    const std::string name = r.identifier("name", fmt::format("disk{}", i), names);
    const double pos = r.number("position_mm", "mm", onShaft, {}, 1e-3);
    if (r.has("mass_g")) {
      d.mass = r.number("mass_g", "g", kPositive, {}, 1e-3);
      d.polarInertia = r.number("polar_inertia_kg_m2", "kg m^2", kNonNegative);
      d.diametralInertia = r.number("diametral_inertia_kg_m2", "kg m^2", kNonNegative, d.polarInertia / 2, 1.0,
                                    "derived: polar inertia / 2, a thin disk");
      d.width = r.number("width_mm", "mm", kNonNegative, 0.0, 1e-3);
    } else {
      const double D = r.number("outer_diameter_mm", "mm", kPositive, {}, 1e-3);
      const double bore = r.number("bore_diameter_mm", "mm", {0.0, D * 1e3, false, true}, 0.0, 1e-3);
      const double w = r.number("width_mm", "mm", kPositive, {}, 1e-3);
      const double rho = r.number("density_kg_m3", "kg/m^3", kPositive, material.density, 1.0,
                                  materialGiven ? "from [material]" : "default");
      d = diskFromGeometry(D, bore, w, rho);
    }
    d.name = name;
    d.position = pos;
    if (d.width > 0.0 && (pos - d.width / 2 < -1e-9 || pos + d.width / 2 > L + 1e-9))
      throw InputError(fmt::format("{}: disks[{}].width_mm = {:g}: the disk must lie on the shaft, 0..{:g} [mm]",
                                   r.where(t->get("width_mm")), i, d.width * 1e3, L * 1e3));
    if (r.has("polar_inertia_target_kg_m2")) {
      const double target = r.number("polar_inertia_target_kg_m2", "kg m^2", kPositive);
      double geometric = d.polarInertia;
      for (const auto& sg : s.segments)
        geometric += sg.section.material.density * 2.0 * sg.section.areaMoment() * sg.length;
      for (const auto& od : s.disks) geometric += od.polarInertia;
      if (target < geometric)
        throw InputError(fmt::format("{}: disks[{}].polar_inertia_target_kg_m2 = {:g}: must be >= {:g}, the "
                                     "rotor's own polar inertia [kg m^2]",
                                     r.where(t->get("polar_inertia_target_kg_m2")), i, target, geometric));
      // A lumped inertia at the disk makes up the difference (docs/model.md#rotor):
      // Delta J_p, with Delta J_d = Delta J_p / 2 (a thin ring or disk of no mass).
      cfg.addedPolarInertia = target - geometric;
      d.polarInertia += cfg.addedPolarInertia;
      d.diametralInertia += cfg.addedPolarInertia / 2;
    }
    r.finish();
    s.disks.push_back(d);
  }

  const auto unb = tableArray(top, root, "unbalances");
  for (size_t i = 0; i < unb.size(); ++i) {
    TableReader r(file, *unb[i], fmt::format("unbalances[{}]", i), cfg);
    UnbalanceSpec u;
    u.position = r.number("position_mm", "mm", onShaft, {}, 1e-3);
    if (r.has("mass_g")) {  // mass times radius, or the product directly
      u.amount = r.number("mass_g", "g", kPositive, {}, 1e-3) * r.number("radius_mm", "mm", kPositive, {}, 1e-3);
    } else {
      u.amount = r.number("amount_g_mm", "g mm", kPositive, {}, 1e-6);
    }
    u.phase = r.number("phase_deg", "deg", closed(-360.0, 360.0), 0.0, std::numbers::pi / 180.0);
    r.finish();
    s.unbalances.push_back(u);
  }

  const auto sensors = tableArray(top, root, "sensors");
  for (size_t i = 0; i < sensors.size(); ++i) {
    TableReader r(file, *sensors[i], fmt::format("sensors[{}]", i), cfg);
    SensorSpec x;
    x.name = r.identifier("name", fmt::format("S{}", i + 1), names);
    x.position = r.number("position_mm", "mm", onShaft, {}, 1e-3);
    r.finish();
    s.sensors.push_back(x);
  }

  const auto bearings = tableArray(top, root, "bearings");
  for (size_t i = 0; i < bearings.size(); ++i) {
    TableReader r(file, *bearings[i], fmt::format("bearings[{}]", i), cfg);
    BearingSpec b;
    b.name = r.identifier("name", fmt::format("bearing{}", i + 1), names);
    b.position = r.number("position_mm", "mm", onShaft, {}, 1e-3);
    readSupport(r, b);
    if (b.type == SupportType::FloatingRing) requireRingAroundJournal(r, b.film, s.outerDiameterAt(b.position));
    r.finish();
    s.bearings.push_back(b);
  }

  if (const toml::table* t = subTable(top, root, "damping")) {
    TableReader r(file, *t, "damping", cfg);
    const std::string kind = r.string("model", {"rayleigh", "modal", "none"}, "rayleigh");
    s.damping.kind = kind == "rayleigh" ? StructuralDampingKind::Rayleigh
                     : kind == "modal"  ? StructuralDampingKind::Modal
                                        : StructuralDampingKind::None;
    // No damping: no ratio to report (one given is read and has no effect).
    if (s.damping.kind != StructuralDampingKind::None || r.has("ratio"))
      s.damping.ratio = r.number("ratio", "-", {0.0, 1.0, false, true}, 0.01);
    if (s.damping.kind == StructuralDampingKind::Rayleigh) {
      s.damping.frequency1 = r.number("frequency1_Hz", "Hz", kNonNegative, 0.0);
      s.damping.frequency2 = r.number("frequency2_Hz", "Hz", kNonNegative, 0.0);
    }
    r.finish();
  }
}

void readJeffcott(const std::string& file, const toml::table& root, TableReader& top, RotorConfig& cfg) {
  const toml::table* t = subTable(top, root, "jeffcott");
  if (!t) throw InputError(fmt::format("{}: jeffcott: missing value, rotor.type = \"jeffcott\" needs a [jeffcott] table", top.where(nullptr)));
  TableReader r(file, *t, "jeffcott", cfg);
  JeffcottSpec& j = cfg.jeffcott;
  j.diskMass = r.number("disk_mass_g", "g", kPositive, {}, 1e-3);
  j.journalMass = r.number("journal_mass_g", "g", kPositive, {}, 1e-3);
  j.shaftStiffness = r.number("shaft_stiffness_N_m", "N/m", kPositive);
  j.diskDamping = r.number("disk_damping_N_s_m", "N s/m", kNonNegative, 0.0);
  j.span = r.number("span_mm", "mm", kPositive, 80.0, 1e-3);
  j.journalDiameter = r.number("journal_diameter_mm", "mm", kPositive, 7.5, 1e-3);
  j.unbalance = r.number("unbalance_g_mm", "g mm", kNonNegative, 0.0, 1e-6);
  j.unbalancePhase = r.number("unbalance_phase_deg", "deg", closed(-360.0, 360.0), 0.0, std::numbers::pi / 180.0);
  r.finish();
  const auto bearings = tableArray(top, root, "bearings");
  if (bearings.size() != 2)
    throw InputError(fmt::format("{}: bearings: a Jeffcott rotor needs exactly 2 [[bearings]] (left, right), got {}",
                                 top.where(nullptr), bearings.size()));
  std::set<std::string> names;
  for (size_t i = 0; i < 2; ++i) {
    TableReader br(file, *bearings[i], fmt::format("bearings[{}]", i), cfg);
    BearingSpec& b = i == 0 ? j.leftBearing : j.rightBearing;
    b.name = br.identifier("name", i == 0 ? "left" : "right", names);
    readSupport(br, b);
    if (b.type == SupportType::FloatingRing) requireRingAroundJournal(br, b.film, j.journalDiameter);
    br.finish();
  }
}

}  // namespace

// [runup], [thermal], [contact]: the run-up's settings (core/runup/RunUpSettings.h).
void readRunUp(const std::string& file, const toml::table& root, TableReader& top, RotorConfig& cfg) {
  RunUpSettings& s = cfg.runUp;
  if (const toml::table* t = subTable(top, root, "runup")) {
    TableReader r(file, *t, "runup", cfg);
    s.startSpeedHz = r.number("start_speed_Hz", "Hz", kPositive, s.startSpeedHz);
    s.endSpeedHz = r.number("end_speed_Hz", "Hz", kPositive, s.endSpeedHz);
    s.duration = r.number("duration_s", "s", kRunUpTime, s.duration);
    r.consumed("speed_table");
    if (const toml::node* n = t->get("speed_table")) {
      const toml::array* a = n->as_array();
      auto bad = [&](const toml::node* at) {
        return InputError(fmt::format("{}: runup.speed_table: must be [[time_s, speed_Hz], ...] with at least two rows",
                                      r.where(at)));
      };
      if (!a || a->size() < 2) throw bad(n);
      for (const auto& row : *a) {
        const toml::array* pair = row.as_array();
        if (!pair || pair->size() != 2) throw bad(&row);
        const auto time = (*pair)[0].value<double>(), speed = (*pair)[1].value<double>();
        if (!time || !speed) throw bad(&row);
        s.tableTimes.push_back(*time);
        s.tableSpeedsHz.push_back(*speed);
      }
      // A table is the whole profile: a ramp's keys beside it would be silently ignored.
      for (const char* ramp : {"start_speed_Hz", "end_speed_Hz", "duration_s"})
        if (const toml::node* k = t->get(ramp))
          throw InputError(fmt::format("{}: runup.{}: not with runup.speed_table (the table sets the speeds and "
                                       "its last time the duration; shorten a run with --duration)",
                                       r.where(k), ramp));
    }
    CavitationModel model = s.model;
    const std::string name = r.string("model", {"two-phase", "half-sommerfeld", "elrod", "short-bearing"}, "two-phase");
    parseCavitationModel(name, model);
    s.model = model;
    s.innerCellsCircumferential = r.integer("inner_cells_circumferential", 16, 4096, s.innerCellsCircumferential);
    s.innerCellsAxial = r.integer("inner_cells_axial", 2, 1024, s.innerCellsAxial);
    s.outerCellsCircumferential = r.integer("outer_cells_circumferential", 16, 4096, s.outerCellsCircumferential);
    s.outerCellsAxial = r.integer("outer_cells_axial", 2, 1024, s.outerCellsAxial);
    s.centrifugalHolePressure = r.string("centrifugal_hole_pressure", {"on", "off"}, "off") == "on";
    s.filmStepTolerance = r.number("film_step_tolerance", "-", {1e-12, 1e-3, false, false}, s.filmStepTolerance);
    s.temperatureTable = r.name("temperature_table", "");
    s.integrator = r.string("integrator", {"ros2", "ra34pw2", "cvode"}, s.integrator);
    s.relativeTolerance = r.number("relative_tolerance", "-", {1e-9, 0.1, false, false}, s.relativeTolerance);
    s.displacementTolerance = r.number("displacement_tolerance_m", "m", {1e-16, 1e-6, false, false}, s.displacementTolerance);
    s.filmJacobian = r.string("film_jacobian", {"exact", "finite-difference"}, s.filmJacobian);
    s.filmTimeScheme = r.string("film_time_scheme", {"backward-euler", "bdf2"}, s.filmTimeScheme);
    s.filmJacobianPoint = r.string("film_jacobian_point", {"step", "accepted"}, s.filmJacobianPoint);
    s.filmStages = r.string("film_stages", {"own-time", "whole-step"}, s.filmStages);
    s.jacobianReuse = r.integer("jacobian_reuse_steps", 1, 1000, s.resolvedJacobianReuse());
    s.filmThreads = r.integer("film_threads", 0, 64, s.filmThreads);
    s.reductionCutoffHz = r.number("reduction_cutoff_Hz", "Hz", kNonNegative, s.reductionCutoffHz);
    s.sampleRate = r.number("sample_rate_Hz", "Hz", {100.0, 1e7, false, false}, s.sampleRate);
    s.fieldInterval = r.number("field_interval_ms", "ms", kRunUpInterval, s.fieldInterval * 1e3, 1e-3);
    s.checkpointInterval = r.number("checkpoint_interval_ms", "ms", kRunUpInterval, s.checkpointInterval * 1e3, 1e-3);
    r.finish();
  }
  if (const toml::table* t = subTable(top, root, "thermal")) {
    TableReader r(file, *t, "thermal", cfg);
    s.alphaShaft = r.number("alpha_shaft_1_K", "1/K", closed(0.0, 1e-4), s.alphaShaft);
    s.alphaRing = r.number("alpha_ring_1_K", "1/K", closed(0.0, 1e-4), s.alphaRing);
    s.alphaHousing = r.number("alpha_housing_1_K", "1/K", closed(0.0, 1e-4), s.alphaHousing);
    s.assemblyTemperature = r.number("assembly_temperature_C", "degC", closed(-50.0, 300.0), s.assemblyTemperature - 273.15) + 273.15;
    // The thermal network (core/thermal/ThermalNetworkSpec.h): `rotorsim thermal`, and the
    // run-up's temperatures with model = "network".
    s.thermalModel = r.string("model", {"table", "network"}, s.thermalModel);
    s.thermalStart = r.string("initial_temperatures", {"steady", "supply"}, s.thermalStart);
    ThermalNetworkSpec& n = s.thermalNetwork;
    n.filmWallNusselt = r.number("film_wall_nusselt", "-", closed(0.0, 100.0), n.filmWallNusselt);
    n.ringConductivity = r.number("ring_conductivity_W_mK", "W/(m K)", {0.0, 500.0, true, false}, n.ringConductivity);
    n.shaftToAmbient = r.number("shaft_to_ambient_W_K", "W/K", closed(0.0, 1e3), n.shaftToAmbient);
    n.housingToAmbient = r.number("housing_to_ambient_W_K", "W/K", closed(0.0, 1e4), n.housingToAmbient);
    n.ambientTemperature = r.number("ambient_temperature_C", "degC", closed(-50.0, 300.0), n.ambientTemperature - 273.15) + 273.15;
    n.holeRecirculation = r.number("hole_recirculation", "-", closed(0.0, 1.0), n.holeRecirculation);
    n.solidSpecificHeat = r.number("ring_specific_heat_J_kgK", "J/(kg K)", {0.0, 5000.0, true, false}, n.solidSpecificHeat);
    n.shaftHeatCapacity = r.number("shaft_heat_capacity_J_K", "J/K", closed(0.0, 1e6), n.shaftHeatCapacity);
    n.housingHeatCapacity = r.number("housing_heat_capacity_J_K", "J/K", closed(0.0, 1e6), n.housingHeatCapacity);
    n.tolerance = r.number("tolerance_K", "K", closed(1e-6, 1.0), n.tolerance);
    n.maxIterations = r.integer("max_iterations", 1, 1000, n.maxIterations);
    r.finish();
  }
  if (const toml::table* t = subTable(top, root, "contact")) {
    TableReader r(file, *t, "contact", cfg);
    ContactParameters& c = s.contact;
    c.roughnessOverlap = r.number("roughness_overlap_um", "um", kPositive, c.roughnessOverlap * 1e6, 1e-6);
    c.friction = r.number("friction_coefficient", "-", closed(0.0, 1.0), c.friction);
    c.slipSpeed = r.number("slip_speed_m_s", "m/s", kPositive, c.slipSpeed);
    s.contactRestitution = r.number("restitution", "-", {0.0, 1.0, true, false}, s.contactRestitution);
    s.contactImpactSpeed = r.number("impact_speed_m_s", "m/s", kPositive, s.contactImpactSpeed);
    s.contactStiffness = r.number("stiffness_N_m", "N/m", kNonNegative, 0.0);
    r.finish();
  }
  s.contact.damping = huntCrossleyDamping(s.contactRestitution, s.contactImpactSpeed);
}

RotorConfig parseRotorConfig(std::string_view text, const std::string& sourceName) {
  RotorConfig cfg;
  cfg.source = sourceName;
  cfg.text = std::string(text);
  toml::table root;
  try {
    root = toml::parse(text, sourceName);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}: {}", sourceName, e.source().begin.line, e.description()));
  }
  // Record the file's own "# assumption:" notes, so `rotorsim model` can list them.
  {
    std::istringstream in{std::string(text)};
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      const auto p = line.find("# assumption:");
      if (p == std::string::npos) continue;
      std::string code = line.substr(0, p);
      while (!code.empty() && (code.back() == ' ' || code.back() == '\t')) code.pop_back();
      cfg.assumptions.push_back(fmt::format("line {}: {}{}{}", n, code, code.empty() ? "" : "  -- ",
                                            line.substr(p + 13 + (line.size() > p + 13 && line[p + 13] == ' '))));
    }
  }
  TableReader top(sourceName, root, "", cfg);
  std::string type = "timoshenko";
  std::string elementLengthWhere = sourceName;
  if (const toml::table* t = subTable(top, root, "rotor")) {
    TableReader r(sourceName, *t, "rotor", cfg);
    type = r.string("type", {"timoshenko", "jeffcott"}, "timoshenko");
    cfg.rotor.name = cfg.jeffcott.name = r.name("name", "rotor");
    cfg.rotor.maxElementLength = r.number("max_element_length_mm", "mm", kPositive, 10.0, 1e-3);
    elementLengthWhere = r.whereKey("max_element_length_mm");
    cfg.rotor.gravity = cfg.jeffcott.gravity = r.number("gravity_m_s2", "m/s^2", kNonNegative, 9.81);
    cfg.referenceMass = r.number("reference_mass_g", "g", kNonNegative, 0.0, 1e-3);
    cfg.referencePolarInertia = r.number("reference_polar_inertia_kg_m2", "kg m^2", kNonNegative, 0.0);
    r.finish();
  }
  if (const toml::table* t = subTable(top, root, "oil")) {
    TableReader r(sourceName, *t, "oil", cfg);
    cfg.oil.kinematicViscosity40 = r.number("nu40_mm2_s", "mm^2/s", kPositive, 60.0, 1e-6);
    cfg.oil.kinematicViscosity100 = r.number("nu100_mm2_s", "mm^2/s", {0.0, cfg.oil.kinematicViscosity40 * 1e6, true, true}, 10.5, 1e-6);
    cfg.oil.density15 = r.number("density15_kg_m3", "kg/m^3", kPositive, 850.0);
    cfg.oil.densityCoefficient = r.number("density_coefficient_1_K", "1/K", closed(0.0, 0.01), 6.4e-4);
    r.finish();
  }
  if (type == "jeffcott") {
    readJeffcott(sourceName, root, top, cfg);
    cfg.lumped = true;
  } else {
    readTimoshenko(sourceName, root, top, cfg);
    // The element count of the finite-element shaft: the model's matrices and modes grow
    // with its square, so an element length typed in metres (0.01) runs out of memory.
    const double L = cfg.rotor.shaftLength(), elements = L / cfg.rotor.maxElementLength;
    if (!(elements <= kMaxShaftElements))
      throw InputError(fmt::format("{}: rotor.max_element_length_mm = {:g}: splits the {:g} mm shaft into {:.3g} "
                                   "elements, more than {:g}; must be >= {:g} [mm]",
                                   elementLengthWhere, cfg.rotor.maxElementLength * 1e3, L * 1e3, elements,
                                   kMaxShaftElements, L / kMaxShaftElements * 1e3));
  }
  readRunUp(sourceName, root, top, cfg);
  cfg.runUp.oil = cfg.oil;
  IntegratorMethod method{};
  if (!parseIntegratorMethod(cfg.runUp.integrator, method) || !integratorMethodAvailable(method))
    throw InputError(fmt::format("{}: runup.integrator = \"{}\": not available in this build", sourceName,
                                 cfg.runUp.integrator));
  if (cfg.runUp.filmStages == "whole-step" && cfg.runUp.integrator == "cvode")
    throw InputError(fmt::format("{}: runup.film_stages = \"whole-step\": needs runup.integrator \"ros2\" or \"ra34pw2\" "
                                 "(CVODE steps the films to its own stage times)",
                                 sourceName));
  top.finish();
  return cfg;
}

RotorConfig readRotorConfig(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("{}: is a directory, not a rotor config file", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the rotor config", path));
  std::ostringstream s;
  s << in.rdbuf();
  return parseRotorConfig(s.str(), path);
}

RotorConfig defaultRotorConfig() {
  RotorConfig cfg = parseRotorConfig(kPaperRotorToml, "paper_rotor.toml (built in)");
  cfg.builtIn = true;
  return cfg;
}

TemperatureTable temperatureTableFor(const RotorConfig& config) {
  const std::string& path = config.runUp.temperatureTable;
  if (path.empty()) return defaultTemperatureTable();
  std::filesystem::path p(path);
  if (p.is_relative() && !config.builtIn) p = std::filesystem::path(config.source).parent_path() / p;
  return readTemperatureTable(p.string());
}

RunUpProfile runUpProfileFor(const RotorConfig& config) { return runUpProfile(config.runUp, config.source); }

RotorModel buildModel(const RotorConfig& config) {
  return config.lumped ? buildJeffcottModel(config.jeffcott) : buildRotorModel(config.rotor);
}

}  // namespace rotorsim
