// reference/io: atomic files, CSV series, VTK round trip.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reference/io/atomic_file.hpp"
#include "reference/io/csv_series.hpp"
#include "reference/io/vtk.hpp"
#include "reference/solver/builder.hpp"

using namespace demkit::ref;
namespace fs = std::filesystem;

namespace {
std::string tmpdir(const std::string& name) {
  const fs::path p = fs::path(DEMKIT_TMP) / "io_tests" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}
std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(AtomicFile, AppearsOnlyWhenCommitted) {
  const std::string d = tmpdir("atomic");
  const std::string p = d + "/a.txt";
  {
    io::AtomicFile f(p);
    f.stream() << "half";
    EXPECT_FALSE(fs::exists(p));
  }  // destroyed without commit: nothing left behind
  EXPECT_FALSE(fs::exists(p));
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}), 0);
  {
    io::AtomicFile f(p);
    f.stream() << "whole";
    f.commit();
  }
  EXPECT_EQ(slurp(p), "whole");
  io::write_file_atomically(p, "replaced");
  EXPECT_EQ(slurp(p), "replaced");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}), 1);
}

TEST(CsvSeries, HeaderRowsAndExactNumbers) {
  const std::string p = tmpdir("csv") + "/s.csv";
  io::CsvSeries c(p, {"t", "x"});
  const double x = 0.1 + 0.2;
  c.row(std::vector<double>{0.0, x});
  c.row(std::vector<double>{1e-7, -3.0});
  EXPECT_THROW(c.row(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(p));
  c.finish();
  std::istringstream in(slurp(p));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,x");
  std::getline(in, line);
  EXPECT_EQ(std::stod(line.substr(line.find(',') + 1)), x);  // 17 digits: exact
  EXPECT_EQ(c.rows(), 2u);
}

TEST(Vtk, RoundTripIsExact) {
  DemSystem s;
  EepaParams p;
  p.k1 = p.k2 = 1000;
  p.e = 0.5;
  set_uniform_law(s, p, 2);
  add_sphere_body(s, Eigen::Vector3d(1e-3, 2e-3, 3e-3), 5e-4, 1e4, 1,
                  Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1, 2, 3));
  add_clump_body(s, paired_particle(), Eigen::Vector3d(-1e-3, 0, 1e-3),
                 Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized())),
                 0, Eigen::Vector3d(0, 0, -0.5), Eigen::Vector3d(10, 0, 0));
  sphere_world_positions(s.bodies, s.spheres.body, s.spheres.offset, s.spheres.position,
                         RotationMode::rigid);
  const std::string path = tmpdir("vtk") + "/snap.vtk";
  io::write_vtk_spheres(path, s, 1.25e-3, 42);
  const auto want = io::vtk_snapshot(s, 1.25e-3, 42);
  const auto got = io::read_vtk_spheres(path);
  ASSERT_EQ(got.position.size(), 3u);
  EXPECT_EQ(got.time, 1.25e-3);
  EXPECT_EQ(got.step, 42u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(got.position[i], want.position[i]);
    EXPECT_EQ(got.velocity[i], want.velocity[i]);
    EXPECT_EQ(got.radius[i], want.radius[i]);
    EXPECT_EQ(got.body[i], want.body[i]);
    EXPECT_EQ(got.type[i], want.type[i]);
  }
  // the velocity of a clump sphere includes the spin: v + omega x (x_s - x_b)
  const Eigen::Vector3d lever = s.spheres.position[1] - s.bodies.position[1];
  EXPECT_NEAR((got.velocity[1] - (s.bodies.velocity[1] + s.bodies.omega[1].cross(lever))).norm(),
              0.0, 1e-15);
  // what ParaView's legacy reader needs
  const std::string text = slurp(path);
  EXPECT_EQ(text.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
  EXPECT_NE(text.find("DATASET POLYDATA"), std::string::npos);
  EXPECT_NE(text.find("VERTICES 3 6"), std::string::npos);
  EXPECT_NE(text.find("VECTORS velocity double"), std::string::npos);
}
