#include "cases/bulk/bulk_diagnose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "cases/bulk/bulk_format.hpp"
#include "cases/lib/case_file.hpp"
#include "cases/lib/runner.hpp"
#include "cases/lib/uniaxial_case.hpp"
#include "input/input_error.hpp"
#include "input/json_reader.hpp"
#include "reference/io/atomic_file.hpp"

namespace demkit::cases::bulk {
namespace fs = std::filesystem;
using input::InputError;
using nlohmann::json;

namespace {

std::string kpa(double sigma1) {
  return g(sigma1 / 1000, 6) + "kPa";
}

std::string show(const json& v) {
  return v.is_string() ? v.get<std::string>() : v.is_number() ? g(v.get<double>(), 10) : v.dump();
}

std::string joined(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : sep) + x;
  return s;
}

ReferenceCase from_base(json base, const std::string& where) {
  ReferenceCase r;
  input::ObjectReader top(base, where);
  const UniaxialSpec s = read_uniaxial_spec(top, where);
  r.material = s.resolved.at("material");
  r.law = law_of_material(r.material, where + ".material");
  r.id = base.value("case", std::string("?"));
  r.base = std::move(base);
  r.source = where;
  return r;
}

// name -> verdict of every comparison and protocol rate of a judgement
std::map<std::string, std::string> verdicts(const Judgement& j) {
  std::map<std::string, std::string> v;
  for (const auto& r : j.rows)
    v[r.quantity + "@" + kpa(r.sigma1)] = r.c.verdict;
  for (const auto& p : j.protocol)
    v["protocol:" + p.rate] = p.ok ? "agree" : "deviate";
  return v;
}

}  // namespace

ReferenceCase reference_case_from_file(const std::string& file) {
  const json j = input::load_json_file(file);
  if (!j.is_object()) throw InputError(file + ": must be a JSON object (a kit case file)");
  const auto k = j.find("kind");
  if (k == j.end() || *k != "uniaxial")
    throw InputError(file + ".kind: " + (k == j.end() ? std::string("missing") : k->dump()) +
                     ": the kit reference must be a uniaxial case (kind \"uniaxial\")");
  return from_base(j, file);
}

ReferenceCase reference_case_from_result(const json& result, const std::string& file) {
  const fs::path beside = fs::path(file).parent_path() / "case.json";
  std::error_code ec;
  if (fs::exists(beside, ec)) return reference_case_from_file(beside.string());
  const auto p = result.find("parameters");
  if (p == result.end() || !p->is_object())
    throw InputError(file + ".parameters: missing (not a kit result.json?)");
  json base = *p;
  base["kind"] = "uniaxial";
  base["case"] = result.value("case", std::string("?"));
  base["description"] = result.value("description", std::string());
  try {
    return from_base(base, file + ".parameters");
  } catch (const InputError& e) {
    throw InputError(std::string("--diagnose: ") + e.what() +
                     " (the result's parameters are no case this kit can run: put its case file "
                     "beside it as case.json)");
  }
}

std::vector<KitRun> plan_kit_runs(const ReferenceCase& ref, const std::vector<Variant>& variants,
                                  bool with_reference, const std::string& dir, bool keep,
                                  const std::vector<std::uint64_t>& seeds,
                                  const std::vector<double>& sigma1) {
  std::vector<Variant> all;
  if (with_reference) all.push_back({"reference", {}});
  all.insert(all.end(), variants.begin(), variants.end());
  std::vector<KitRun> runs;
  for (const auto& v : all) {
    std::string folder;  // "k1=2000 + kt=500" -> "k1=2000+kt=500"
    for (const auto& x : v.switched) {
      if (!folder.empty()) folder += '+';
      folder += variant_name({x});
    }
    if (folder.empty()) folder = v.name;
    const fs::path d = fs::path(dir) / folder;
    fs::remove_all(d);
    fs::create_directories(d);
    KitRun k;
    k.variant = v;
    k.case_file = (d / "case.json").string();
    k.out = keep ? d.string() : "";
    const json c = variant_case(ref.base, ref.material, v, folder + "/case", seeds, sigma1);
    ref::io::write_file_atomically(k.case_file, c.dump(1) + "\n");
    (void)load_case(k.case_file);  // every rule of a case file, before anything runs
    runs.push_back(std::move(k));
  }
  return runs;
}

std::vector<std::string> cost_notes(const ReferenceCase& ref,
                                    const std::vector<Variant>& variants) {
  std::vector<std::string> n;
  if (ref.base.contains("dt")) return n;  // a fixed time step: k2 does not move it
  for (const auto& v : variants)
    for (const auto& d : v.switched)
      if (d.key == "k2") {
        const double r = std::sqrt(d.run.get<double>() / ref.law.k2);
        n.push_back(v.name + ": the time step dt_factor sqrt(m/k2) is " + g(r >= 1 ? r : 1 / r, 3) +
                    "x " + (r >= 1 ? "smaller" : "larger") + " than the reference case's: about " +
                    g(r, 3) + "x its steps");
      }
  return n;
}

void run_kit_case(KitRun& k, bool catch_failure) {
  const Case c = load_case(k.case_file);
  RunOptions o;
  o.out_dir = k.out;
  try {
    k.result = run_case(c, o).extra;
    k.ran = true;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    if (!catch_failure) throw;
    k.error = e.what();  // one line for the table: the failed tasks joined by "; "
    for (std::size_t i = k.error.find('\n'); i != std::string::npos; i = k.error.find('\n'))
      k.error.replace(i, 1, "; ");
    while (!k.error.empty() && (k.error.back() == ' ' || k.error.back() == ';'))
      k.error.pop_back();
  }
}

std::vector<std::string> deviating(const Judgement& j) {
  std::vector<std::string> d;  // in the judgement's order: quantities, then the protocol
  for (const auto& r : j.rows)
    if (r.c.verdict == "deviate") d.push_back(r.quantity + "@" + kpa(r.sigma1));
  for (const auto& p : j.protocol)
    if (!p.ok) d.push_back("protocol:" + p.rate);
  return d;
}

void conclude(Diagnosis& d) {
  std::size_t best_removed = 0, best_new = 0, best_keys = 0;
  d.best = -1;
  for (std::size_t i = 0; i < d.runs.size(); ++i) {
    KitRun& k = d.runs[i];
    k.removed.clear();
    k.still.clear();
    k.introduced.clear();
    if (!k.ran) continue;
    const auto v = verdicts(k.j);
    for (const auto& x : d.deviating) {
      const auto it = v.find(x);
      const std::string verdict = it == v.end() ? "not compared" : it->second;
      (verdict == "agree" ? k.removed : k.still).push_back(x);
    }
    for (const auto& x : deviating(k.j))
      if (std::find(d.deviating.begin(), d.deviating.end(), x) == d.deviating.end())
        k.introduced.push_back(x);
    const std::size_t n = k.removed.size(), nn = k.introduced.size(),
                      keys = k.variant.switched.size();
    // the most removed; then the fewest new deviations; then the fewest switched keys
    const bool better =
        n > 0 && (d.best < 0 || n > best_removed ||
                  (n == best_removed && (nn < best_new || (nn == best_new && keys < best_keys))));
    if (better) {
      d.best = static_cast<int>(i);
      best_removed = n;
      best_new = nn;
      best_keys = keys;
    }
  }
  const std::string dev = joined(d.deviating);
  if (d.deviating.empty()) {
    d.conclusion = "nothing to diagnose: no comparison deviates";
  } else if (d.differences.empty()) {
    d.conclusion =
        "no declared variant: the run declares the reference case's law (no difference to "
        "switch), so the deviation of " +
        dev + " is not explained by a declared variant (--variant KEY=VALUE tries one)";
  } else if (d.best < 0) {
    bool any = false;
    for (const auto& k : d.runs)
      any = any || k.ran;
    d.conclusion = any ? "no declared variant removes it: the deviation of " + dev +
                             " remains in every variant run"
                       : "no variant could be run (see each variant's error)";
  } else {
    const KitRun& k = d.runs[static_cast<std::size_t>(d.best)];
    d.conclusion = "the deviation of " + joined(k.removed) + " is removed by " + k.variant.name;
    if (!k.still.empty()) {
      std::vector<std::string> dev_still, other;
      const auto v = verdicts(k.j);
      for (const auto& x : k.still)
        (v.count(x) && v.at(x) == "deviate" ? dev_still : other).push_back(x);
      if (!dev_still.empty())
        d.conclusion += "; " + joined(dev_still) +
                        (dev_still.size() > 1 ? " still deviate" : " still deviates");
      if (!other.empty()) d.conclusion += "; " + joined(other) + " undecided in that variant";
    }
    if (!k.introduced.empty())
      d.conclusion += "; but " + joined(k.introduced) + " deviate(s) in that variant";
    if (k.j.verdict == "agree") d.conclusion += " (the run agrees with the kit in that variant)";
  }
}

json diagnosis_json(const Diagnosis& d) {
  json diffs = json::array();
  for (const auto& x : d.differences)
    diffs.push_back(
        {{"key", x.key}, {"run", x.run}, {"reference", x.reference}, {"source", x.source}});
  json vars = json::array();
  for (const auto& k : d.runs) {
    json sw = json::object();
    for (const auto& x : k.variant.switched)
      sw[x.key] = x.run;
    json e = {{"name", k.variant.name},
              {"switched", sw},
              {"case_file", d.out.empty() ? json() : json(k.case_file)},
              {"out", k.out.empty() ? json() : json(k.out)},
              {"ran", k.ran},
              {"error", k.error.empty() ? json() : json(k.error)}};
    if (k.ran) {
      e["verdict"] = k.j.verdict;
      e["removes"] = k.removed;
      e["not_removed"] = k.still;
      e["new_deviations"] = k.introduced;
      e["judgement"] = judgement_json(k.j);
    }
    vars.push_back(e);
  }
  return {
      {"reference_case", d.reference_case},
      {"differences", diffs},
      {"deviating", d.deviating},
      {"kit_runs",
       {{"seeds", d.seeds}, {"sigma1", d.sigma1}, {"out", d.out.empty() ? json() : json(d.out)}}},
      {"variants", vars},
      {"removed_by",
       d.best < 0 ? json() : json(d.runs[static_cast<std::size_t>(d.best)].variant.name)},
      {"conclusion", d.conclusion}};
}

std::string diagnosis_text(const Diagnosis& d, const Judgement& reference) {
  std::string o =
      "diagnosis: the run's declared law against the reference case " + d.reference_case + "\n";
  if (d.differences.empty()) o += "  declared differences: none\n";
  for (const auto& x : d.differences)
    o += "  " + (x.source == "run.json" ? std::string("declared difference") : x.source) + ": " +
         x.key + ": the run " + show(x.run) + ", the reference " + show(x.reference) + "\n";
  o +=
      "  deviating against the reference: " + (d.deviating.empty() ? "none" : joined(d.deviating)) +
      "\n";
  if (!d.runs.empty()) {
    std::string seeds, levels;
    for (auto s : d.seeds)
      seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
    for (double s : d.sigma1)
      levels += (levels.empty() ? "" : ", ") + kpa(s);
    o += "  kit runs (the runner of demkit run): the reference case with each difference alone" +
         std::string(d.runs.size() > d.differences.size() ? " and all together" : "") + ", seeds " +
         seeds + ", sigma1 " + levels +
         (d.out.empty() ? "; outputs not kept (--out DIR keeps them)" : "; outputs in " + d.out) +
         "\n";
    // one table per level: rows the reference comparison and each variant, columns the quantities
    std::vector<double> lv;
    for (const auto& r : reference.rows)
      if (std::find(lv.begin(), lv.end(), r.sigma1) == lv.end()) lv.push_back(r.sigma1);
    std::size_t wname = 9;
    for (const auto& k : d.runs)
      wname = std::max(wname, k.variant.name.size());
    auto cell = [](const Judgement& j, const std::string& q, double s1) -> std::string {
      for (const auto& r : j.rows)
        if (r.quantity == q && r.sigma1 == s1) {
          const std::string rel =
              r.c.ref.mean != 0 && std::isfinite(r.c.diff)
                  ? (r.c.diff >= 0 ? "+" : "") + g(100 * r.c.diff / r.c.ref.mean, 2) + "%"
                  : "";
          return r.c.verdict + " " + rel;
        }
      return "-";
    };
    auto protocol = [](const Judgement& j) {
      std::string s = "agree";
      for (const auto& p : j.protocol)
        if (!p.ok) s = "deviate";
      return s;
    };
    for (double s1 : lv) {
      std::vector<std::string> qs;
      for (const auto& r : reference.rows)
        if (r.sigma1 == s1) qs.push_back(r.quantity);
      o += "  at " + kpa(s1) + ": verdict and (run - kit) / kit per quantity\n    ";
      char b[200];
      std::snprintf(b, sizeof b, "%-*s", static_cast<int>(wname), "variant");
      o += b;
      for (const auto& q : qs) {
        std::snprintf(b, sizeof b, "  %-17s", q.c_str());
        o += b;
      }
      o += "  protocol\n";
      auto row = [&](const std::string& name, const Judgement* j, const std::string& note) {
        std::snprintf(b, sizeof b, "    %-*s", static_cast<int>(wname), name.c_str());
        o += b;
        if (!j) {
          o += "  " + note + "\n";
          return;
        }
        for (const auto& q : qs) {
          std::snprintf(b, sizeof b, "  %-17s", cell(*j, q, s1).c_str());
          o += b;
        }
        o += "  " + protocol(*j) + "\n";
      };
      row("reference", &reference, "");
      for (const auto& k : d.runs)
        row(k.variant.name, k.ran ? &k.j : nullptr, "not run: " + k.error);
    }
  }
  for (const auto& n : d.notes)
    o += "  note: " + n + "\n";
  o += "  conclusion: " + d.conclusion + "\n";
  return o;
}

}  // namespace demkit::cases::bulk
