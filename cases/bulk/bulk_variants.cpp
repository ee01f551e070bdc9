#include "cases/bulk/bulk_variants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "input/input_error.hpp"
#include "input/json_reader.hpp"

namespace demkit::cases::bulk {
using input::InputError;
using nlohmann::json;

namespace {

bool same(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    // 1e-9 relative: a value printed with 10 or more digits on both sides reads as equal
    return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y));
  }
  return a == b;
}

std::string show(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) {
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", v.get<double>());
    return b;
  }
  return v.dump();
}

std::string key_list() {
  std::string s;
  for (const auto& k : variant_keys())
    s += (s.empty() ? "" : ", ") + k;
  return s;
}

}  // namespace

const std::vector<std::string>& variant_keys() {
  static const std::vector<std::string> k = {
      "k1", "k2", "f0", "kadh", "chi", "e", "kt", "mu", "mu_r", "friction_limit", "limit_force"};
  return k;
}

json law_values(const input::LawBlock& b) {
  return {{"k1", b.k1},
          {"k2", b.k2},
          {"f0", b.f0},
          {"kadh", b.kadh},
          {"chi", b.chi},
          {"e", b.e},
          {"kt", b.kt},
          {"mu", b.mu},
          {"mu_r", b.mu_r},
          {"friction_limit", b.friction_limit},
          {"limit_force", b.limit_force}};
}

std::vector<Difference> declared_differences(const input::LawBlock& run,
                                             const input::LawBlock& ref) {
  const json a = law_values(run), b = law_values(ref);
  std::vector<Difference> d;
  for (const auto& k : variant_keys())
    if (!same(a[k], b[k])) d.push_back({k, a[k], b[k], "run.json"});
  return d;
}

Difference parse_variant(const std::string& text, const input::LawBlock& ref) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--variant: '" + text +
                     "': must be KEY=VALUE (e.g. friction_limit=total-normal)");
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  bool known = false;
  for (const auto& k : variant_keys())
    known = known || k == key;
  if (!known)
    throw InputError("--variant: '" + key + "' is not a SPEC §9 law key a variant can switch (" +
                     key_list() + ")");
  json v;
  if (key == "friction_limit") {
    v = value;
  } else if (key == "limit_force") {
    if (value != "true" && value != "false")
      throw InputError("--variant: limit_force: must be true or false (got '" + value + "')");
    v = value == "true";
  } else {
    std::size_t used = 0;
    double x = NAN;
    try {
      x = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || !std::isfinite(x))
      throw InputError("--variant: " + key + ": must be a finite number (got '" + value + "')");
    v = x;
  }
  return make_variant(key, v, ref, "--variant");
}

Difference make_variant(const std::string& key, const json& value, const input::LawBlock& ref,
                        const std::string& source) {
  // the reference's law with this key switched must be a valid SPEC §9 block (its ranges)
  json m = law_values(ref);
  m[key] = value;
  input::ObjectReader r(m, source);
  (void)input::read_law(r);
  if (same(value, law_values(ref)[key]))
    throw InputError(source + ": " + key + "=" + show(value) +
                     ": the reference case already runs this value (nothing to switch)");
  return {key, value, law_values(ref)[key], source};
}

ContactVariants contact_variants(const json& v, const std::string& file, const input::LawBlock& run,
                                 const input::LawBlock& ref) {
  if (!v.is_object() || !v.contains("verdict") || !v.contains("cause") ||
      !(v["verdict"] == "pass" || v["verdict"] == "fail") ||
      !(v["cause"].is_null() || v["cause"].is_string()))
    throw InputError(file +
                     ": not a contact-level verdict (the --format json of demkit verify trace or "
                     "plugin: \"verdict\" pass|fail and \"cause\")");
  ContactVariants out;
  const std::string src = "--contact-verdict " + file;
  if (v["verdict"] == "pass") {
    out.notes.push_back(src + ": the contact law passes: no variant from it");
    return out;
  }
  auto add = [&](const std::string& why, const std::string& key, const json& value) {
    if (same(value, law_values(ref)[key])) {
      out.notes.push_back(src + ": " + why + " stands for " + key + "=" + show(value) +
                          ", the reference's already");
      return;
    }
    out.differences.push_back(make_variant(key, value, ref, src + " (" + why + ")"));
  };
  const std::string cause = v["cause"].is_string() ? v["cause"].get<std::string>() : "";
  if (!cause.empty() && cause != "trace-precision") {
    for (std::size_t at = 0; at <= cause.size();) {
      const std::size_t end = std::min(cause.find('+', at), cause.size());
      const std::string f = cause.substr(at, end - at);
      at = end + 1;
      // faults of verify/faults.cpp that a parameter of the law reproduces in the kit
      if (f == "limit-force-default-on")
        add(f, "limit_force", true);
      else if (f == "limit-force-missing")
        add(f, "limit_force", false);
      else if (f == "f0-missing")
        add(f, "f0", 0.0);
      else if (f == "kadh-missing")
        add(f, "kadh", 0.0);
      else if (f == "k2-as-ratio")
        add(f, "k2", run.k1 * run.k2);
      else if (f == "kadh-as-ratio")
        add(f, "kadh", run.k1 * run.kadh);
      else if (f == "damping-missing")
        add(f, "e", 1.0);
      else if (f == "unload-on-k1")
        add(f, "k2", run.k1);
      else if (f == "chi-ignored")
        add(f, "chi", run.n);
      else
        out.notes.push_back(src + ": cause " + f +
                            ": no law variant reproduces it (a fault of the code, not a "
                            "parameter): not run");
    }
  }
  // a tangential failure (the random paths' counterexample, or a replay's ramp): the kit's
  // tangential law variant is the other friction limit
  const json* m = nullptr;
  if (v.contains("counterexample") && v["counterexample"].is_object())
    m = &v["counterexample"]["mismatch"];
  else if (v.contains("tangential_ramp") && v["tangential_ramp"].is_object())
    m = &v["tangential_ramp"];
  if (m && m->is_object() && m->value("force", std::string()) == "f_t")
    add("a tangential failure", "friction_limit",
        run.friction_limit == "eq13" ? "total-normal" : "eq13");
  if (out.differences.empty() && out.notes.empty())
    out.notes.push_back(src + ": the failure names no cause a law variant reproduces");
  return out;
}

std::string variant_name(const std::vector<Difference>& switched) {
  std::string s;
  for (const auto& d : switched)
    s += (s.empty() ? "" : " + ") + d.key + "=" + show(d.run);
  return s;
}

std::vector<Variant> variants_of(const std::vector<Difference>& d) {
  std::vector<Variant> v;
  for (const auto& x : d)
    v.push_back({variant_name({x}), {x}});
  // all together: the declared ones (a --variant may contradict a declared key: not combined)
  std::vector<Difference> all;
  for (const auto& x : d)
    if (x.source == "run.json") all.push_back(x);
  if (all.size() > 1) v.push_back({variant_name(all), all});
  return v;
}

input::LawBlock law_of_material(const json& material, const std::string& where) {
  input::ObjectReader r(material, where);
  return input::read_law(r);
}

json variant_case(const json& base, const json& material, const Variant& v, const std::string& id,
                  const std::vector<std::uint64_t>& seeds, const std::vector<double>& sigma1) {
  json c = base;
  c["case"] = id;
  c["kind"] = "uniaxial";
  if (!c.contains("labels")) c["labels"] = json::array({"uniaxial"});
  c["description"] = base.value("description", std::string()) +
                     (v.switched.empty() ? std::string(" (the reference)")
                                         : " (diagnosis variant " + v.name + ")");
  // every key explicit (kt = 2/7 k1 is the reference's resolved value, so that switching k1 alone
  // does not also move kt), then the switched ones
  json m = material;
  for (const auto& d : v.switched)
    m[d.key] = d.run;
  c["material"] = m;
  c["seeds"] = seeds;
  c["sigma1"] = sigma1;
  c["vtk"] = false;
  return c;
}

}  // namespace demkit::cases::bulk
