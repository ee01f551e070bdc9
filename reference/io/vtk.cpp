#include "reference/io/vtk.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "reference/io/atomic_file.hpp"

namespace demkit::ref::io {
namespace {

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

void expect(std::istream& in, const std::string& word, const std::string& path) {
  std::string w;
  if (!(in >> w) || w != word)
    throw std::runtime_error(path + ": expected '" + word + "', got '" + w + "'");
}

}  // namespace

VtkSpheres vtk_snapshot(const DemSystem& sys, double time, std::uint64_t step) {
  VtkSpheres s;
  s.time = time;
  s.step = step;
  const auto& S = sys.spheres;
  const auto& B = sys.bodies;
  for (std::size_t i = 0; i < S.size(); ++i) {
    const std::uint32_t b = S.body[i];
    s.position.push_back(S.position[i]);
    s.velocity.push_back(B.velocity[b] + B.omega[b].cross(S.position[i] - B.position[b]));
    s.radius.push_back(S.radius[i]);
    s.body.push_back(b);
    s.type.push_back(S.type[i]);
  }
  return s;
}

void write_vtk_spheres(const std::string& path, const VtkSpheres& s) {
  AtomicFile f(path);
  auto& o = f.stream();
  const std::size_t n = s.position.size();
  o << "# vtk DataFile Version 3.0\n";
  o << "demkit spheres t=" << num(s.time) << " step=" << s.step << "\n";
  o << "ASCII\nDATASET POLYDATA\n";
  o << "FIELD FieldData 2\nTIME 1 1 double\n"
    << num(s.time) << "\nSTEP 1 1 double\n"
    << s.step << "\n";
  o << "POINTS " << n << " double\n";
  for (const auto& x : s.position)
    o << num(x.x()) << ' ' << num(x.y()) << ' ' << num(x.z()) << '\n';
  o << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t i = 0; i < n; ++i)
    o << "1 " << i << '\n';
  o << "POINT_DATA " << n << '\n';
  o << "SCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (double r : s.radius)
    o << num(r) << '\n';
  o << "SCALARS body_id int 1\nLOOKUP_TABLE default\n";
  for (auto b : s.body)
    o << b << '\n';
  o << "SCALARS type int 1\nLOOKUP_TABLE default\n";
  for (auto t : s.type)
    o << t << '\n';
  o << "VECTORS velocity double\n";
  for (const auto& v : s.velocity)
    o << num(v.x()) << ' ' << num(v.y()) << ' ' << num(v.z()) << '\n';
  f.commit();
}

void write_vtk_spheres(const std::string& path, const DemSystem& sys, double time,
                       std::uint64_t step) {
  write_vtk_spheres(path, vtk_snapshot(sys, time, step));
}

VtkSpheres read_vtk_spheres(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  std::getline(in, line);
  if (line.rfind("# vtk DataFile", 0) != 0)
    throw std::runtime_error(path + ": not a VTK legacy file");
  std::getline(in, line);  // title
  VtkSpheres s;
  expect(in, "ASCII", path);
  expect(in, "DATASET", path);
  expect(in, "POLYDATA", path);
  std::string w;
  std::size_t n = 0;
  while (in >> w) {
    if (w == "FIELD") {
      std::string name;
      int arrays = 0;
      in >> name >> arrays;
      for (int a = 0; a < arrays; ++a) {
        std::string an, type;
        int comps = 0, tuples = 0;
        double v = 0;
        in >> an >> comps >> tuples >> type >> v;
        if (an == "TIME") s.time = v;
        if (an == "STEP") s.step = static_cast<std::uint64_t>(v);
      }
    } else if (w == "POINTS") {
      std::string type;
      in >> n >> type;
      s.position.resize(n);
      for (auto& x : s.position)
        in >> x.x() >> x.y() >> x.z();
    } else if (w == "VERTICES") {
      std::size_t cells = 0, size = 0;
      in >> cells >> size;
      for (std::size_t i = 0; i < size; ++i)
        in >> w;
    } else if (w == "POINT_DATA") {
      std::size_t m = 0;
      in >> m;
      if (m != n) throw std::runtime_error(path + ": POINT_DATA size differs from POINTS");
    } else if (w == "SCALARS") {
      std::string name, type;
      int comps = 1;
      in >> name >> type >> comps;
      expect(in, "LOOKUP_TABLE", path);
      in >> w;
      if (name == "radius") {
        s.radius.resize(n);
        for (auto& r : s.radius)
          in >> r;
      } else {
        std::vector<std::int64_t> v(n);
        for (auto& x : v)
          in >> x;
        if (name == "body_id") s.body = std::move(v);
        if (name == "type") s.type = std::move(v);
      }
    } else if (w == "VECTORS") {
      std::string name, type;
      in >> name >> type;
      s.velocity.resize(n);
      for (auto& v : s.velocity)
        in >> v.x() >> v.y() >> v.z();
    } else {
      throw std::runtime_error(path + ": unexpected '" + w + "'");
    }
    if (!in) throw std::runtime_error(path + ": truncated");
  }
  return s;
}

}  // namespace demkit::ref::io
