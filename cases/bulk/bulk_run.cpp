#include "cases/bulk/bulk_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "input/csv.hpp"
#include "input/input_error.hpp"
#include "input/json_reader.hpp"
#include "reference/protocol/uniaxial_measure.hpp"

namespace demkit::cases::bulk {
namespace fs = std::filesystem;
using input::InputError;
using input::ObjectReader;
using nlohmann::json;

namespace {

constexpr const char* kFormat = "demkit-uniaxial-run 1";
// Rows of the unconfined compression at most this far apart (s): 2.5 x the kit's sample interval
// (1e-4 s, SPEC §6's curves), so that a code sampling every 1e-4 s or every 20 steps of the kit's
// reduced-case dt (2.01e-4 s, LIGGGHTS' fix ave/time in cases/peers/liggghts-uniaxial) passes,
// and the peak is read within 0.5 um of platen travel (2 mm/s): the kit's own rows (every 10
// steps) give a sigma_u 0.003 % below its step-by-step peak.
constexpr double kMaxRowGap = 2.5e-4;
// Rows of the loading and the unloading at most this far apart (s): these stages are read at their
// events (first contact, sigma_a >= 300 and 500 Pa for eta_f, the crossing, the platen free); a
// row up to 1e-3 s late at consolidation_speed = 5 mm/s moves H by 5 um, eta_f by (1 - eta) 5 um /
// H < 2e-4 (reduced size, H ~ 17 mm), 1/30 of eta_f's seed scatter (sd 0.0059, 12 seeds).
constexpr double kMaxRowGapConfined = 1e-3;
// |eta - (1 - V_solid / (A H))| allowed: a fifth of the seed scatter of eta_c at reduced size
// (sd 0.0047 over 12 seeds, reports/golden-sources/uniaxial-reduced-12-seeds): an eta column
// further off means H or solid_volume is not what the format asks (the measurement uses H).
constexpr double kEtaTol = 1e-3;
// The last unloading row (the platen free) may show a load of at most this fraction of sigma1:
// the kit's own rows there carry 2.2-4.5 Pa at sigma1 = 16 and 36 kPa (< 3e-4 sigma1; the forces
// of the step in which the last contact opened), a platen still pressing on the sample more.
constexpr double kFreeLoad = 1e-3;

std::string at(const StageCurve& c, std::size_t row, const char* column) {
  return c.file + ":" + std::to_string(c.line[row]) + ": column '" + column + "': ";
}

std::string g(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

std::vector<double> column_or_empty(const input::CsvTable& t, const char* name) {
  const int c = t.column(name);
  return c < 0 ? std::vector<double>{} : t.columns[static_cast<std::size_t>(c)];
}

StageCurve read_stage(const std::string& path, const BulkRun& run, double max_gap) {
  if (!fs::exists(path)) throw InputError(path + ": missing (every seed and level needs it)");
  const input::CsvTable t = input::read_csv(path, required_columns(), optional_columns());
  StageCurve c;
  c.file = path;
  c.line = t.line;
  c.t = column_or_empty(t, "t");
  c.H = column_or_empty(t, "H");
  c.sigma_a = column_or_empty(t, "sigma_a");
  c.Z = column_or_empty(t, "Z");
  c.f_at = column_or_empty(t, "f_at");
  const auto eta = column_or_empty(t, "eta");
  const auto tensile = column_or_empty(t, "tensile_contacts");
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (i > 0 && c.t[i] < c.t[i - 1]) throw InputError(at(c, i, "t") + "must not decrease");
    if (i > 0 && c.t[i] - c.t[i - 1] > max_gap)
      throw InputError(at(c, i, "t") + g(c.t[i] - c.t[i - 1]) +
                       " s after the previous row: this stage's rows at most " + g(max_gap) +
                       " s apart");
    if (!(c.H[i] > 0))
      throw InputError(at(c, i, "H") + "must be > 0 (m: the platen's height above the bottom)");
    if (!c.Z.empty() && c.Z[i] < 0) throw InputError(at(c, i, "Z") + "must be >= 0");
    if (!c.f_at.empty() && c.f_at[i] < 0)
      throw InputError(at(c, i, "f_at") + "must be >= 0 (N: the mean magnitude)");
    if (!tensile.empty() && (tensile[i] < 0 || tensile[i] != std::floor(tensile[i])))
      throw InputError(at(c, i, "tensile_contacts") + "must be a whole number >= 0");
    if (!eta.empty()) {
      const double want = ref::protocol::porosity(run.solid_volume, run.area, c.H[i]);
      if (!(std::abs(eta[i] - want) <= kEtaTol))
        throw InputError(at(c, i, "eta") + g(eta[i]) + " is not 1 - solid_volume / (pi R^2 H) = " +
                         g(want) + " (to " + g(kEtaTol) +
                         "): H must be the platen's height above the bottom platen and "
                         "solid_volume the particles' volume");
    }
  }
  return c;
}

// H must not increase (down == true) or not decrease.
void monotone_H(const StageCurve& c, bool down) {
  for (std::size_t i = 1; i < c.H.size(); ++i)
    if (down ? c.H[i] > c.H[i - 1] : c.H[i] < c.H[i - 1])
      throw InputError(at(c, i, "H") + (down ? "must not increase (the platen moves down)"
                                             : "must not decrease (the platen moves up)"));
}

void starts_after(const StageCurve& c, const StageCurve& before) {
  if (c.t.front() < before.t.back())
    throw InputError(at(c, 0, "t") + g(c.t.front()) + " s is before the last row of " +
                     before.file + " (" + g(before.t.back()) + " s): the stages follow in time");
}

void check_level(const LevelCurves& L) {
  const StageCurve& c = L.confined;
  const std::size_t last = c.t.size() - 1;
  for (std::size_t i = 0; i < last; ++i)
    if (c.sigma_a[i] >= L.sigma1)
      throw InputError(
          at(c, i, "sigma_a") + g(c.sigma_a[i]) + " Pa reaches sigma1 = " + g(L.sigma1) +
          " Pa before the last row: the loading ends at the first row " + "with sigma_a >= sigma1");
  if (!(c.sigma_a[last] >= L.sigma1))
    throw InputError(at(c, last, "sigma_a") + "the last row (" + g(c.sigma_a[last]) +
                     " Pa) must be the first with sigma_a >= sigma1 = " + g(L.sigma1) + " Pa");
  monotone_H(c, true);
  const StageCurve& u = L.unloading;
  const std::size_t ul = u.t.size() - 1;
  if (!(std::abs(u.sigma_a[ul]) <= kFreeLoad * L.sigma1))
    throw InputError(at(u, ul, "sigma_a") + g(u.sigma_a[ul]) +
                     " Pa: the last row must be the first with no particle touching the platen "
                     "(|sigma_a| <= " +
                     g(kFreeLoad) + " sigma1; eta_c is taken at its H)");
  monotone_H(u, false);
  starts_after(u, c);
  monotone_H(L.unconfined, true);
  starts_after(L.unconfined, u);
}

int positive_int(ObjectReader& r, const char* key) {
  const json& v = r.value(key);
  if (!v.is_number_integer() || v.get<long long>() <= 0 || v.get<long long>() > 100000000)
    r.fail(key, "must be a positive integer");
  return static_cast<int>(v.get<long long>());
}

double positive(ObjectReader& r, const char* key) {
  const double x = r.number(key);
  if (!(x > 0)) r.fail(key, "must be > 0");
  return x;
}

}  // namespace

const std::vector<std::string>& required_columns() {
  static const std::vector<std::string> c = {"t", "H", "sigma_a"};
  return c;
}
const std::vector<std::string>& optional_columns() {
  static const std::vector<std::string> c = {"eta",   "Z",        "tensile_contacts", "f_at",
                                             "F_top", "F_bottom", "F_side",           "step"};
  return c;
}

std::string level_folder(std::uint64_t seed, double sigma1) {
  char b[64];
  std::snprintf(b, sizeof b, "seed%llu/sigma%gkPa", static_cast<unsigned long long>(seed),
                sigma1 / 1000);
  return b;
}

BulkRun read_bulk_run(const std::string& dir) {
  if (!fs::is_directory(dir))
    throw InputError(dir + ": not a folder (a run in the interchange format is a folder with "
                           "run.json)");
  const std::string meta = (fs::path(dir) / "run.json").string();
  if (!fs::exists(meta)) throw InputError(meta + ": missing (the run's description)");
  const json j = input::load_json_file(meta);
  if (!j.is_object()) throw InputError(meta + ": must be a JSON object");
  ObjectReader top(j, meta);
  BulkRun run;
  run.dir = dir;
  if (top.string("format") != kFormat)
    top.fail("format", std::string("must be \"") + kFormat + "\"");
  run.code = top.string("code");
  if (run.code.empty()) top.fail("code", "must name the code");
  run.version = top.string("version");
  {
    ObjectReader law = top.object("law");
    run.law = input::read_law(law);
    law.finish();
    if (run.law.n != 1.0) law.fail("n", "the uniaxial protocol runs n = 1 (the paper)");
    run.law_json = j.at("law");
  }
  run.particles = positive_int(top, "particles");
  run.solid_volume = positive(top, "solid_volume");
  {
    ObjectReader geo = top.object("geometry");
    run.mould_radius = positive(geo, "mould_radius");
    if (geo.has("platen_radius")) (void)positive(geo, "platen_radius");
    geo.finish();
    run.area = std::numbers::pi * run.mould_radius * run.mould_radius;
  }
  {
    ObjectReader rates = top.object("rates");
    run.consolidation_speed = positive(rates, "consolidation_speed");
    run.unconfined_speed = positive(rates, "unconfined_speed");
    run.relax_time = rates.number("relax_time");
    if (!(run.relax_time >= 0)) rates.fail("relax_time", "must be >= 0 (s)");
    rates.finish();
  }
  {
    const json& s = top.value("seeds");
    if (!s.is_array() || s.empty()) top.fail("seeds", "must be a non-empty array of seeds");
    for (const auto& x : s) {
      if (!x.is_number_unsigned()) top.fail("seeds", "must hold non-negative integers");
      for (auto y : run.seeds)
        if (y == x.get<std::uint64_t>()) top.fail("seeds", "must be distinct");
      run.seeds.push_back(x.get<std::uint64_t>());
    }
  }
  {
    const json& s = top.value("sigma1");
    if (!s.is_array() || s.empty()) top.fail("sigma1", "must be a non-empty array of Pa");
    for (const auto& x : s) {
      if (!x.is_number() || !(x.get<double>() > 0))
        top.fail("sigma1", "must hold positive numbers (Pa)");
      if (!run.sigma1.empty() && !(x.get<double>() > run.sigma1.back()))
        top.fail("sigma1", "must ascend strictly");
      run.sigma1.push_back(x.get<double>());
    }
  }
  top.finish();
  run.has_Z = run.has_f_at = true;
  for (auto seed : run.seeds) {
    auto& per = run.curves.emplace_back();
    for (double s1 : run.sigma1) {
      const fs::path f = fs::path(dir) / level_folder(seed, s1);
      LevelCurves L;
      L.sigma1 = s1;
      L.confined = read_stage((f / "confined.csv").string(), run, kMaxRowGapConfined);
      L.unloading = read_stage((f / "unloading.csv").string(), run, kMaxRowGapConfined);
      L.unconfined = read_stage((f / "unconfined.csv").string(), run, kMaxRowGap);
      check_level(L);
      run.has_Z = run.has_Z && !L.unconfined.Z.empty();
      run.has_f_at = run.has_f_at && !L.unconfined.f_at.empty();
      per.push_back(std::move(L));
    }
  }
  return run;
}

}  // namespace demkit::cases::bulk
