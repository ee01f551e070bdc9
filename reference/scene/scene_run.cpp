#include "reference/scene/scene_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "reference/io/atomic_file.hpp"
#include "reference/io/vtk.hpp"

namespace demkit::ref::scene {
namespace {

DemSystem take_system(Scene& s) {
  DemSystem out = std::move(s.system);
  s.system = DemSystem{};
  return out;
}

std::string join(const std::string& dir, const std::string& file) {
  return (std::filesystem::path(dir) / file).string();
}

}  // namespace

SceneRun::SceneRun(Scene scene, std::string out_dir)
    : meta_(std::move(scene)), solver_(take_system(meta_), meta_.solver),
      out_dir_(std::move(out_dir)) {
  if (!out_dir_.empty() && meta_.outputs.csv_every > 0) {
    std::vector<std::string> names;
    for (const auto& c : meta_.outputs.columns)
      names.push_back(c.name);
    csv_ = std::make_unique<io::CsvSeries>(join(out_dir_, meta_.outputs.csv_file), names);
  }
  apply_programs();
  sample();
}

void SceneRun::apply_programs() {
  // Piecewise-constant velocity of the fixed bodies over [t, t + dt]: the segment running at t
  // (a segment ends at the first step boundary at or after its end, like the wall programs).
  auto& B = solver_.system().bodies;
  const double t = solver_.time(), slack = 1e-3 * solver_.system().dt;
  for (const auto& p : meta_.programs) {
    double end = 0;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (const auto& s : p.segments) {
      end += s.duration;
      if (t < end - slack) {
        v = s.velocity;
        break;
      }
    }
    B.velocity[p.body] = v;
  }
}

void SceneRun::step() {
  solver_.step();
  apply_programs();
  if (!meta_.has_pair_law && solver_.steps() % 64 == 0 && solver_.sphere_contacts() > 0)
    throw input::InputError(meta_.where +
                            ".materials: bodies touch at t = " + std::to_string(solver_.time()) +
                            " s but the scene gives no pair law (add materials)");
  sample();
}

void SceneRun::sample() {
  if (out_dir_.empty()) return;
  const std::uint64_t n = solver_.steps();
  const bool last = n >= meta_.steps;
  if (csv_ && (n % meta_.outputs.csv_every == 0 || last)) {
    std::vector<double> row;
    row.reserve(meta_.outputs.columns.size());
    for (const auto& c : meta_.outputs.columns)
      row.push_back(column(c));
    csv_->row(row);
  }
  if (meta_.outputs.vtk_every > 0 && (n % meta_.outputs.vtk_every == 0 || last)) {
    char name[64];
    std::snprintf(name, sizeof name, "_%09llu.vtk", static_cast<unsigned long long>(n));
    const std::string file = meta_.outputs.vtk_prefix + name;
    io::write_vtk_spheres(join(out_dir_, file), solver_.system(), solver_.time(), n);
    vtk_files_.push_back({file, solver_.time()});
    written_.push_back(file);
  }
}

void SceneRun::finish() {
  if (finished_) return;
  finished_ = true;
  if (csv_) {
    csv_->finish();
    written_.push_back(meta_.outputs.csv_file);
  }
  if (!vtk_files_.empty()) {
    // ParaView's file-series format: opening <prefix>.vtk.series loads the snapshots with their
    // times.
    std::string s = "{\n  \"file-series-version\": \"1.0\",\n  \"files\": [\n";
    for (std::size_t i = 0; i < vtk_files_.size(); ++i) {
      char t[40];
      std::snprintf(t, sizeof t, "%.17g", vtk_files_[i].second);
      const std::string base = std::filesystem::path(vtk_files_[i].first).filename().string();
      s += "    { \"name\": \"" + base + "\", \"time\": " + t + " }" +
           (i + 1 < vtk_files_.size() ? ",\n" : "\n");
    }
    s += "  ]\n}\n";
    const std::string series = meta_.outputs.vtk_prefix + ".vtk.series";
    io::write_file_atomically(join(out_dir_, series), s);
    written_.push_back(series);
  }
}

Eigen::Vector3d SceneRun::contact_force(std::uint32_t b) const {
  const auto& B = solver_.system().bodies;
  const Eigen::Vector3d f = solver_.body_force()[b];
  return std::isfinite(B.mass[b]) ? Eigen::Vector3d(f - B.mass[b] * solver_.system().gravity) : f;
}

Coordination SceneRun::coordination() const {
  const auto& S = solver_.system().spheres;
  Coordination c;
  c.bodies = meta_.free_bodies();
  double dmax = 0;
  for (double r : S.radius)
    dmax = std::max(dmax, 2 * r);
  if (S.size() == 0 || !(dmax > 0)) return c;
  // Sort the spheres of free bodies into cells of side dmax, then test the 27 neighbour cells.
  struct Item {
    std::uint64_t key;
    std::uint32_t sphere;
  };
  auto cell = [&](const Eigen::Vector3d& x, int d) {
    return static_cast<std::int64_t>(std::floor(x[d] / dmax));
  };
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    auto u = [](std::int64_t v) {
      return static_cast<std::uint64_t>(v + (1ll << 20)) & 0x1fffffull;
    };
    return (u(i) << 42) | (u(j) << 21) | u(k);
  };
  std::vector<Item> items;
  for (std::uint32_t s = 0; s < S.size(); ++s)
    if (!meta_.body_fixed[S.body[s]])
      items.push_back(
          {key(cell(S.position[s], 0), cell(S.position[s], 1), cell(S.position[s], 2)), s});
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.key < b.key || (a.key == b.key && a.sphere < b.sphere);
  });
  std::vector<std::uint64_t> pairs;
  for (const auto& it : items) {
    const std::uint32_t i = it.sphere;
    const auto ci = cell(S.position[i], 0), cj = cell(S.position[i], 1),
               ck = cell(S.position[i], 2);
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int d = -1; d <= 1; ++d) {
          const std::uint64_t k = key(ci + a, cj + b, ck + d);
          auto lo = std::lower_bound(items.begin(), items.end(), k,
                                     [](const Item& x, std::uint64_t v) { return x.key < v; });
          for (; lo != items.end() && lo->key == k; ++lo) {
            const std::uint32_t j = lo->sphere;
            if (j <= i || S.body[j] == S.body[i]) continue;
            const double rs = S.radius[i] + S.radius[j];
            if ((S.position[i] - S.position[j]).squaredNorm() < rs * rs) {
              const std::uint64_t bi = std::min(S.body[i], S.body[j]),
                                  bj = std::max(S.body[i], S.body[j]);
              pairs.push_back((bi << 32) | bj);
            }
          }
        }
  }
  std::sort(pairs.begin(), pairs.end());
  c.pairs = static_cast<std::size_t>(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
  return c;
}

double SceneRun::column(const OutputColumn& c) const {
  using K = OutputColumn::Kind;
  const auto& sys = solver_.system();
  switch (c.kind) {
  case K::time:
    return solver_.time();
  case K::step:
    return static_cast<double>(solver_.steps());
  case K::kinetic_energy:
    return solver_.kinetic_energy();
  case K::potential_energy:
    return solver_.potential_energy();
  case K::coordination:
    return coordination().z();
  case K::sphere_contacts:
    return static_cast<double>(solver_.sphere_contacts());
  case K::body_contacts:
    return static_cast<double>(solver_.body_contacts());
  case K::tensile_contacts:
  case K::mean_tensile_force: {
    std::size_t n = 0;
    double m = 0;
    solver_.tensile_contacts(n, m);
    return c.kind == K::tensile_contacts ? static_cast<double>(n) : m;
  }
  case K::wall: {
    const auto& W = sys.walls;
    const std::size_t w = c.index;
    const std::string& f = c.field;
    if (f == "load") return W.normal_load(w);
    if (f == "stress") return W.stress(w);
    if (f == "contacts") return W.load[w].contacts;
    const int d = f.back() - 'x';
    return f.size() == 1 ? W.position(w)[d] : W.load[w].force[d];
  }
  case K::body: {
    const auto& B = sys.bodies;
    const std::uint32_t b = c.index;
    const std::string& f = c.field;
    const int d = f.back() - 'x';
    if (f.size() == 1) return B.position[b][d];
    if (f[0] == 'v') return B.velocity[b][d];
    if (f[0] == 'w') return B.omega[b][d];
    return solver_.body_force()[b][d];
  }
  }
  return 0;
}

}  // namespace demkit::ref::scene
