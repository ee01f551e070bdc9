// The variants of `demkit verify uniaxial --diagnose` (issue 24 item 3): the differences between
// the law another code's run declares (run.json's SPEC §9 block) and the law of the kit case it is
// judged against, and the kit cases that switch them, each alone and all together.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "input/law_block.hpp"

namespace demkit::cases::bulk {

// One SPEC §9 key whose value differs: `run` the other code's (or --variant's), `reference` the
// kit case's. Values as SPEC §9 writes them (friction_limit by name, limit_force a bool).
struct Difference {
  std::string key;
  nlohmann::json run, reference;
  std::string source = "run.json";  // "run.json" (declared) or "--variant"
};

// A kit run: the reference case with these keys set to their `run` values.
struct Variant {
  std::string name;  // "friction_limit=total-normal", several joined by " + "
  std::vector<Difference> switched;
};

// The keys a variant may switch, in SPEC §9's order: k1 k2 f0 kadh chi e kt mu mu_r
// friction_limit limit_force (n is 1 in the uniaxial protocol on both sides).
const std::vector<std::string>& variant_keys();

// The block as SPEC §9 values, every key of variant_keys() (kt and chi resolved).
nlohmann::json law_values(const input::LawBlock& b);

// The keys of variant_keys() where `run` and `ref` differ (numbers: beyond 1e-9 relative, the
// judge's rule for declared values printed with 10 or more digits).
std::vector<Difference> declared_differences(const input::LawBlock& run,
                                             const input::LawBlock& ref);

// "KEY=VALUE" of --variant against the reference's law: InputError naming --variant and the rule
// (a key not of variant_keys(), a value the law block refuses, a value equal to the reference's).
Difference parse_variant(const std::string& text, const input::LawBlock& ref);

// `key` set to `value` against the reference's law: InputError prefixed by `source` when the
// switched block is no valid SPEC §9 block or the value is the reference's.
Difference make_variant(const std::string& key, const nlohmann::json& value,
                        const input::LawBlock& ref, const std::string& source);

// What a contact-level verdict found (the --format json of `demkit verify trace|plugin`), as the
// law variants that reproduce it in the kit: its cause's faults that a parameter stands for
// (limit-force-default-on: limit_force=true; k2-as-ratio: k2 = k1 k2 of the run's law;
// kadh-as-ratio, f0-missing, kadh-missing, damping-missing: e=1, unload-on-k1: k2 = k1,
// chi-ignored, limit-force-missing), and for a tangential failure the other friction limit.
// `notes` says what gives none. InputError when the file is not such a verdict.
struct ContactVariants {
  std::vector<Difference> differences;
  std::vector<std::string> notes;
};
ContactVariants contact_variants(const nlohmann::json& verdict, const std::string& file,
                                 const input::LawBlock& run, const input::LawBlock& ref);

// Each difference alone, then all together (when there are several); a --variant difference of a
// key the run also declares replaces nothing: both are tried.
std::vector<Variant> variants_of(const std::vector<Difference>& d);

// "friction_limit=total-normal": a variant's name (and its folder under --out).
std::string variant_name(const std::vector<Difference>& switched);

// The reference's law block from its resolved material (a UniaxialSpec's resolved["material"]).
input::LawBlock law_of_material(const nlohmann::json& material, const std::string& where);

// The kit case of a variant: `base` a uniaxial case's JSON (a case file, or a result.json's
// parameters), its material replaced by the resolved `material` with the switched keys set, its
// seeds and sigma1 replaced, no VTK, "case" = `id` (the case file's place, "<folder>/<name>").
nlohmann::json variant_case(const nlohmann::json& base, const nlohmann::json& material,
                            const Variant& v, const std::string& id,
                            const std::vector<std::uint64_t>& seeds,
                            const std::vector<double>& sigma1);

}  // namespace demkit::cases::bulk
