#include "cases/bulk/bulk_judge.hpp"

#include <cmath>
#include <cstdio>

#include "cases/bulk/bulk_format.hpp"
#include "cases/bulk/bulk_variants.hpp"
#include "input/input_error.hpp"
#include "input/json_reader.hpp"
#include "input/law_block.hpp"

namespace demkit::cases::bulk {
using input::InputError;
using nlohmann::json;

namespace {

std::string show(const json& v) {
  return v.is_number() ? g(v.get<double>(), 6) : v.is_string() ? v.get<std::string>() : v.dump();
}

bool same(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    // 1e-9 relative: a value printed with 10 or more digits on both sides reads as equal
    return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y));
  }
  return a == b;
}

void diff_declared(const json& run, const json& ref, const std::string& prefix,
                   std::vector<std::string>& notes) {
  for (auto it = run.begin(); it != run.end(); ++it) {
    const auto r = ref.find(it.key());
    if (r == ref.end()) continue;
    if (it->is_object() && r->is_object()) {
      diff_declared(*it, *r, prefix + it.key() + ".", notes);
    } else if (!same(*it, *r)) {
      notes.push_back(prefix + it.key() + ": the run declares " + show(*it) +
                      ", the reference ran " + show(*r));
    }
  }
}

const json& need(const json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(where + ": missing " + key + " (not a kit result.json?)");
  return *it;
}

std::vector<double> per_seed(const json& stat, const std::string& where) {
  const auto it = stat.find("per_seed");
  if (it == stat.end() || !it->is_array())
    throw InputError(where + ".per_seed: missing (a result.json with per-seed values)");
  std::vector<double> v;
  for (const auto& x : *it) {
    if (!x.is_null() && !x.is_number()) throw InputError(where + ".per_seed: must hold numbers");
    v.push_back(x.is_number() ? x.get<double>() : NAN);
  }
  return v;
}

}  // namespace

MeasureSettings settings_from_result(const json& result) {
  MeasureSettings m;
  const json st = result.value("parameters", json::object()).value("stages", json::object());
  m.eta_f_stress = st.value("eta_f_stress", m.eta_f_stress);
  m.eta_f_stress_alt = st.value("eta_f_stress_alt", m.eta_f_stress_alt);
  m.rumpf_diameter = st.value("rumpf_diameter", m.rumpf_diameter);
  m.drop_fraction = st.value("drop_fraction", m.drop_fraction);
  m.post_peak_strain = st.value("post_peak_strain", m.post_peak_strain);
  return m;
}

Side side_from_run(const BulkRun& run, const MeasureSettings& m) {
  Side s;
  s.source = run.dir;
  s.code = run.code + " " + run.version;
  s.seeds = run.seeds;
  s.sigma1 = run.sigma1;
  const auto& q = judged_quantities();
  s.given.assign(q.size(), true);
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (q[k] == "Z_peak") s.given[k] = run.has_Z;
    if (q[k] == "f_atp") s.given[k] = run.has_f_at;
  }
  s.values.assign(run.sigma1.size(), std::vector<std::vector<double>>(q.size()));
  for (std::size_t i = 0; i < run.seeds.size(); ++i)
    for (std::size_t l = 0; l < run.sigma1.size(); ++l) {
      const auto b = measure_level(run.curves[i][l], run, m);
      for (std::size_t k = 0; k < q.size(); ++k)
        s.values[l][k].push_back(quantity(b, q[k]));
    }
  for (std::size_t i = 0; i < run.seeds.size(); ++i)
    for (std::size_t l = 0; l < run.sigma1.size(); ++l)
      s.rates.push_back(measure_rates(run.curves[i][l]));
  s.declared = {{"law", law_values(run.law)},
                {"particles", run.particles},
                {"solid_volume", run.solid_volume},
                {"geometry", {{"mould_radius", run.mould_radius}}},
                {"rates",
                 {{"consolidation_speed", run.consolidation_speed},
                  {"unconfined_speed", run.unconfined_speed},
                  {"relax_time", run.relax_time}}}};
  return s;
}

Side side_from_result(const json& r, const std::string& file) {
  if (!r.is_object()) throw InputError(file + ": must be a JSON object (a kit result.json)");
  Side s;
  s.source = file;
  s.code = "demkit " + r.value("case", std::string("?"));
  const json& params = need(r, "parameters", file);
  for (const auto& x : need(params, "seeds", file + ".parameters"))
    s.seeds.push_back(x.get<std::uint64_t>());
  const json& ff = need(r, "flow_function", file);
  if (!ff.is_array() || ff.empty()) throw InputError(file + ".flow_function: must be a list");
  const auto& q = judged_quantities();
  s.given.assign(q.size(), true);
  const std::vector<double> eta_f =
      per_seed(need(r, "fill_porosity", file), file + ".fill_porosity");
  for (std::size_t l = 0; l < ff.size(); ++l) {
    const std::string where = file + ".flow_function[" + std::to_string(l) + "]";
    s.sigma1.push_back(need(ff[l], "sigma1", where).get<double>());
    auto& lv = s.values.emplace_back(q.size());
    for (std::size_t k = 0; k < q.size(); ++k)
      lv[k] = q[k] == "fill_porosity"
                  ? eta_f
                  : per_seed(need(ff[l], q[k].c_str(), where), where + "." + q[k]);
  }
  // the declared parameters in the run's terms
  {
    input::ObjectReader mat(need(params, "material", file + ".parameters"),
                            file + ".parameters.material");
    const auto law = input::read_law(mat);
    s.declared["law"] = law_values(law);
  }
  s.declared["particles"] = params.value("particles", json());
  if (r.contains("geometry")) s.declared["solid_volume"] = r["geometry"].value("solid_volume", 0.0);
  s.declared["geometry"] = {
      {"mould_radius", params.value("geometry", json::object()).value("mould_radius", 7.5e-3)}};
  const json st = params.value("stages", json::object());
  s.declared["rates"] = {{"consolidation_speed", st.value("consolidation_speed", 5e-3)},
                         {"unconfined_speed", st.value("unconfined_speed", 2e-3)},
                         {"relax_time", st.value("relax_time", 0.1)}};
  const double vc = st.value("consolidation_speed", 5e-3);
  s.rates.push_back({vc, vc, st.value("unconfined_speed", 2e-3)});
  return s;
}

Judgement judge(const Side& run, const Side& ref, double alpha, double power) {
  Judgement j;
  j.alpha = alpha;
  j.power = power;
  j.run_source = run.source + " (" + run.code + ")";
  j.ref_source = ref.source + " (" + ref.code + ")";
  const auto& q = judged_quantities();
  struct Pick {
    std::size_t k, l, lr;
  };
  std::vector<Pick> picks;
  for (std::size_t l = 0; l < run.sigma1.size(); ++l) {
    std::size_t lr = 0;
    while (lr < ref.sigma1.size() &&
           std::abs(ref.sigma1[lr] - run.sigma1[l]) > 1e-9 * run.sigma1[l])
      ++lr;
    if (lr == ref.sigma1.size())
      throw InputError(ref.source + ": no level sigma1 = " + g(run.sigma1[l], 6) +
                       " Pa (the run's); the reference has " + json(ref.sigma1).dump());
    for (std::size_t k = 0; k < q.size(); ++k) {
      if (!run.given[k] || !ref.given[k]) continue;
      if (q[k] == "fill_porosity" && l > 0) continue;  // one per seed: at the first level
      picks.push_back({k, l, lr});
    }
  }
  j.alpha_each = alpha / static_cast<double>(picks.size());
  bool any_deviate = false, any_undecided = false;
  for (const auto& p : picks) {
    Judgement::Row row;
    row.quantity = q[p.k];
    row.sigma1 = run.sigma1[p.l];
    row.c = welch(summarize(run.values[p.l][p.k]), summarize(ref.values[p.lr][p.k]), j.alpha_each,
                  power);
    row.seeds_for_10pct = seeds_to_detect(row.c, 0.1 * std::abs(row.c.ref.mean));
    any_deviate = any_deviate || row.c.verdict == "deviate";
    any_undecided = any_undecided || row.c.verdict == "undecided";
    j.rows.push_back(row);
  }
  {
    using R = double Rates::*;
    const std::pair<const char*, R> rates[] = {{"consolidation_speed", &Rates::consolidation},
                                               {"unloading_speed", &Rates::unloading},
                                               {"unconfined_speed", &Rates::unconfined}};
    for (const auto& [name, m] : rates) {
      double want = 0;
      for (const auto& r : ref.rates)
        want += r.*m / static_cast<double>(ref.rates.size());
      Judgement::Protocol p{name, NAN, want, 0, true};
      for (const auto& r : run.rates) {
        if (!std::isfinite(r.*m)) continue;  // a stage of one row shows no speed
        const double rel = std::abs(r.*m - want) / want;
        if (!(rel <= p.rel)) {
          p.rel = rel;
          p.run = r.*m;
        }
      }
      p.ok = p.rel <= kRateTol;
      any_deviate = any_deviate || !p.ok;
      j.protocol.push_back(p);
    }
  }
  j.verdict = any_deviate ? "deviate" : any_undecided ? "undecided" : "agree";
  diff_declared(run.declared, ref.declared, "", j.notes);
  for (const auto& n : {"Z_peak", "f_atp"})
    for (std::size_t k = 0; k < q.size(); ++k)
      if (q[k] == n && !run.given[k])
        j.notes.push_back(std::string(n) + ": not judged (the run's unconfined.csv has no " +
                          (q[k] == "Z_peak" ? "Z" : "f_at") + " column)");
  return j;
}

json judgement_json(const Judgement& j) {
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  json rows = json::array();
  for (const auto& r : j.rows) {
    const auto& c = r.c;
    rows.push_back(
        {{"quantity", r.quantity},
         {"sigma1", r.sigma1},
         {"verdict", c.verdict},
         {"run", {{"seeds", c.run.n}, {"mean", num(c.run.mean)}, {"sd", num(c.run.sd)}}},
         {"reference", {{"seeds", c.ref.n}, {"mean", num(c.ref.mean)}, {"sd", num(c.ref.sd)}}},
         {"difference", num(c.diff)},
         {"relative_difference", num(c.ref.mean != 0 ? c.diff / c.ref.mean : NAN)},
         {"t", num(c.t)},
         {"df", num(c.df)},
         {"p", num(c.p)},
         {"detectable_difference", num(c.detectable)},
         {"seeds_for_10pct", r.seeds_for_10pct > 0 ? json(r.seeds_for_10pct) : json()}});
  }
  json protocol = json::array();
  for (const auto& p : j.protocol)
    protocol.push_back({{"rate", p.rate},
                        {"run", num(p.run)},
                        {"reference", num(p.reference)},
                        {"relative_difference", num(p.rel)},
                        {"tolerance", kRateTol},
                        {"verdict", !p.ok               ? "deviate"
                                    : std::isnan(p.run) ? "not shown"
                                                        : "agree"}});
  return {{"verdict", j.verdict},      {"protocol", protocol}, {"run", j.run_source},
          {"reference", j.ref_source}, {"alpha", j.alpha},     {"alpha_each", j.alpha_each},
          {"power", j.power},          {"comparisons", rows},  {"notes", j.notes}};
}

std::string judgement_text(const Judgement& j) {
  std::string o = "bulk verdict: " + j.verdict + "\n  run:       " + j.run_source +
                  "\n  reference: " + j.ref_source +
                  "\n  Welch's t-test per quantity and level "
                  "at alpha = " +
                  g(j.alpha) + " / " + std::to_string(j.rows.size()) + " = " + g(j.alpha_each, 3) +
                  " (Bonferroni); detectable = the difference these seeds "
                  "find with power " +
                  g(j.power) + "\n";
  char b[400];
  std::snprintf(b, sizeof b, "  %-16s %8s  %-22s %-22s %11s %7s %7s %10s %9s  %s\n", "quantity",
                "sigma1", "run mean (sd) n", "reference mean (sd) n", "difference", "(rel)", "p",
                "detectable", "seeds@10%", "verdict");
  o += b;
  for (const auto& r : j.rows) {
    const auto& c = r.c;
    const std::string run = g(c.run.mean) + " (" + g(c.run.sd, 2) + ") " + std::to_string(c.run.n);
    const std::string ref = g(c.ref.mean) + " (" + g(c.ref.sd, 2) + ") " + std::to_string(c.ref.n);
    const std::string rel = c.ref.mean != 0 ? g(100 * c.diff / c.ref.mean, 2) + "%" : "";
    std::snprintf(b, sizeof b, "  %-16s %6gkPa  %-22s %-22s %11s %7s %7s %10s %9s  %s\n",
                  r.quantity.c_str(), r.sigma1 / 1000, run.c_str(), ref.c_str(), g(c.diff).c_str(),
                  rel.c_str(), g(c.p, 2).c_str(), g(c.detectable, 2).c_str(),
                  r.seeds_for_10pct > 0 ? std::to_string(r.seeds_for_10pct).c_str() : ">1000",
                  c.verdict.c_str());
    o += b;
  }
  std::string weak;
  int n_weak = 0;
  for (const auto& r : j.rows)
    if (r.c.verdict == "agree" && !(r.c.detectable <= 0.1 * std::abs(r.c.ref.mean))) {
      ++n_weak;
      weak += (weak.empty() ? "" : ", ") + r.quantity + " at " + g(r.sigma1 / 1000) + " kPa (" +
              g(100 * r.c.detectable / std::abs(r.c.ref.mean), 2) + " %)";
    }
  if (n_weak > 0)
    o += "  power: " + std::to_string(n_weak) + " of the " + std::to_string(j.rows.size()) +
         " comparisons agree without the power to detect a 10 % difference: " + weak +
         " (detectable difference / reference mean); seeds@10% says what a sharper verdict "
         "needs\n";
  for (const auto& p : j.protocol)
    if (std::isnan(p.run))
      o += "  protocol: " + p.rate + ": not shown by the run's curves (no stage of two rows)\n";
    else
      o += "  protocol: " + p.rate + " from the run's curves " + g(p.run, 6) + " m/s, reference " +
           g(p.reference, 6) + " m/s (" + g(100 * p.rel, 2) + " %, tolerance " + g(100 * kRateTol) +
           " %): " + (p.ok ? "agree" : "deviate") + "\n";
  for (const auto& n : j.notes)
    o += "  note: " + n + "\n";
  return o;
}

}  // namespace demkit::cases::bulk
