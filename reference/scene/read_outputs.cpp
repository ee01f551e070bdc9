#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "input/input_error.hpp"
#include "reference/scene/read_common.hpp"
#include "reference/scene/readers.hpp"

namespace demkit::ref::scene::detail {
namespace {

using input::InputError;
using input::ObjectReader;

// The column "wall:NAME.FIELD" or "body:NAME.FIELD" (kind "wall" or "body"), the object found
// (index) or not, and the fields that kind of object has.
OutputColumn object_column(OutputColumn col, const std::string& c, const char* kind,
                           const std::string& name, std::optional<std::uint32_t> index,
                           const std::vector<std::string>& fields, const std::string& where) {
  if (!index) throw InputError(where + ": \"" + c + "\": no " + kind + " named \"" + name + "\"");
  if (std::find(fields.begin(), fields.end(), col.field) == fields.end()) {
    std::string list;
    for (const std::string& f : fields)
      list += (list.empty() ? "" : ", ") + f;
    throw InputError(where + ": \"" + c + "\": " + kind + " fields are " + list);
  }
  col.index = *index;
  return col;
}

OutputColumn read_column(const std::string& c, const Scene& s, const std::string& where) {
  using K = OutputColumn::Kind;
  OutputColumn col;
  col.name = c;
  static const std::map<std::string, K> plain = {{"t", K::time},
                                                 {"step", K::step},
                                                 {"kinetic_energy", K::kinetic_energy},
                                                 {"potential_energy", K::potential_energy},
                                                 {"coordination", K::coordination},
                                                 {"sphere_contacts", K::sphere_contacts},
                                                 {"body_contacts", K::body_contacts},
                                                 {"tensile_contacts", K::tensile_contacts},
                                                 {"mean_tensile_force", K::mean_tensile_force}};
  if (auto it = plain.find(c); it != plain.end()) {
    col.kind = it->second;
    return col;
  }
  const auto dot = c.rfind('.');
  const bool wall = c.rfind("wall:", 0) == 0, body = c.rfind("body:", 0) == 0;
  if ((wall || body) && dot != std::string::npos && dot > 5) {
    const std::string name = c.substr(5, dot - 5);
    col.field = c.substr(dot + 1);
    if (body) {
      col.kind = OutputColumn::Kind::body;
      return object_column(col, c, "body", name, s.find_body(name),
                           {"x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz"},
                           where);
    }
    col.kind = OutputColumn::Kind::wall;
    const auto w = s.find_wall(name);
    return object_column(col, c, "wall", name,
                         w ? std::optional(static_cast<std::uint32_t>(*w)) : std::nullopt,
                         {"load", "stress", "contacts", "x", "y", "z", "fx", "fy", "fz"}, where);
  }
  throw InputError(where + ": unknown column \"" + c +
                   "\" (t, step, kinetic_energy, potential_energy, coordination, "
                   "sphere_contacts, body_contacts, tensile_contacts, mean_tensile_force, "
                   "wall:NAME.FIELD, body:NAME.FIELD)");
}

std::string relative_path(ObjectReader& r, const char* key) {
  const std::string p = r.string(key);
  if (p.empty() || p.front() == '/' || p.find("..") != std::string::npos)
    r.fail(key, "must be a relative path inside the output directory");
  return p;
}

}  // namespace

void read_outputs(ObjectReader& top, Scene& s) {
  if (!top.has("outputs")) return;
  ObjectReader o = top.object("outputs");
  if (o.has("csv")) {
    ObjectReader c = o.object("csv");
    s.outputs.csv_file = relative_path(c, "file");
    s.outputs.csv_every = positive_int(c, "every");
    const auto& cols = c.value("columns");
    if (!cols.is_array() || cols.empty())
      c.fail("columns", "must be a non-empty array of column names");
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const std::string w = indexed(c.field("columns"), i);
      if (!cols[i].is_string()) throw InputError(w + ": must be a string");
      s.outputs.columns.push_back(read_column(cols[i].get<std::string>(), s, w));
    }
    c.finish();
  }
  if (o.has("vtk")) {
    ObjectReader v = o.object("vtk");
    s.outputs.vtk_prefix = relative_path(v, "prefix");
    s.outputs.vtk_every = positive_int(v, "every");
    v.finish();
  }
  o.finish();
}

}  // namespace demkit::ref::scene::detail
