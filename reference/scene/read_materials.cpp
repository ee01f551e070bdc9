#include <optional>

#include "input/input_error.hpp"
#include "input/law_block.hpp"
#include "reference/scene/law_params.hpp"
#include "reference/scene/read_common.hpp"
#include "reference/scene/readers.hpp"
#include "reference/solver/builder.hpp"

namespace demkit::ref::scene::detail {
namespace {

using input::ObjectReader;

input::LawBlock read_law_object(const nlohmann::json& j, const std::string& where) {
  ObjectReader r(j, where);
  const auto b = input::read_law(r);
  r.finish();
  return b;
}

// "pairs": the blocks of the listed type pairs (both orders) and their names.
void read_pairs(ObjectReader& mr, int T, std::vector<PairLawBlock>& blocks,
                std::vector<std::string>& names) {
  const auto* pa = mr.find("pairs");
  if (!pa) return;
  if (!pa->is_array())
    mr.fail("pairs", "must be an array of {types: [a, b], law: {..}} or {types: [a, b], "
                     "hertz_mindlin: {..}}");
  for (std::size_t i = 0; i < pa->size(); ++i) {
    const std::string w = indexed(mr.field("pairs"), i);
    ObjectReader p((*pa)[i], w);
    const auto& t = p.value("types");
    if (!t.is_array() || t.size() != 2 || !t[0].is_number_integer() || !t[1].is_number_integer())
      p.fail("types", "must be [a, b] (two type indices)");
    const int a = t[0].get<int>(), b = t[1].get<int>();
    if (a < 0 || b < 0 || a >= T || b >= T)
      p.fail("types", "type index outside 0 ... " + std::to_string(T - 1));
    const auto ab = static_cast<std::size_t>(a * T + b), ba = static_cast<std::size_t>(b * T + a);
    if (blocks[ab].eepa || blocks[ab].hertz_mindlin)
      p.fail("types",
             "types (" + std::to_string(a) + ", " + std::to_string(b) + ") already have a law");
    if (p.has("law") == p.has("hertz_mindlin"))
      p.fail("law", "give exactly one of law (EEPA) and hertz_mindlin");
    const std::string name = "materials.pairs[" + std::to_string(i) + "]";
    if (p.has("law")) {
      blocks[ab].eepa = blocks[ba].eepa = read_law_object(p.value("law"), p.field("law"));
      names[ab] = names[ba] = name + ".law";
    } else {
      ObjectReader h = p.object("hertz_mindlin");
      blocks[ab].hertz_mindlin = blocks[ba].hertz_mindlin = input::read_hertz_mindlin_pair(h);
      h.finish();
      names[ab] = names[ba] = name + ".hertz_mindlin";
    }
    p.finish();
  }
}

}  // namespace

std::vector<std::string> read_materials(ObjectReader& r, Scene& s, int max_type) {
  DemSystem& S = s.system;
  std::vector<std::string> pair_names;
  const auto* m = r.find("materials");
  if (!m) {
    // No pair law: the bodies must never touch (the runner checks). An inert placeholder.
    EepaParams inert;
    inert.k1 = inert.k2 = 1;
    inert.e = 1;
    set_uniform_law(S, inert, max_type + 1);
    s.has_pair_law = false;
    pair_names.assign(static_cast<std::size_t>(S.types * S.types), "(none)");
    return pair_names;
  }
  ObjectReader mr(*m, r.field("materials"));
  int T = max_type + 1;
  if (mr.has("types")) {
    const auto t = positive_int(mr, "types", kMaxType + 1);
    if (static_cast<int>(t) < T)
      mr.fail("types",
              "must cover every body type (the bodies use type " + std::to_string(max_type) + ")");
    T = static_cast<int>(t);
  }
  std::vector<PairLawBlock> blocks(static_cast<std::size_t>(T * T));
  pair_names.assign(static_cast<std::size_t>(T * T), "");
  read_pairs(mr, T, blocks, pair_names);
  std::optional<input::LawBlock> def;
  if (mr.has("default")) def = read_law_object(mr.value("default"), mr.field("default"));
  mr.finish();
  S.types = T;
  S.pair_law.resize(static_cast<std::size_t>(T * T));
  for (int a = 0; a < T; ++a)
    for (int b = 0; b < T; ++b) {
      const auto ab = static_cast<std::size_t>(a * T + b);
      if (blocks[ab].hertz_mindlin) continue;  // set below
      if (!blocks[ab].eepa && !def)
        mr.fail("pairs", "no law for types (" + std::to_string(std::min(a, b)) + ", " +
                             std::to_string(std::max(a, b)) + "): add a pairs entry or a default");
      if (!blocks[ab].eepa) {
        pair_names[ab] = "materials.default";
        blocks[ab].eepa = def;
      }
      S.pair_law[ab] = make_pair_law(eepa_params(*blocks[ab].eepa));
    }
  for (int a = 0; a < T; ++a)
    for (int b = a; b < T; ++b)
      if (const auto& h = blocks[static_cast<std::size_t>(a * T + b)].hertz_mindlin)
        set_hertz_mindlin_pair(S, a, b, h->G, h->nu, h->mu, h->e);
  s.pair_blocks = std::move(blocks);
  return pair_names;
}

}  // namespace demkit::ref::scene::detail
