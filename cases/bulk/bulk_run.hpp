// Another code's uniaxial run in the interchange format (docs/validating-your-code.md, "Bulk
// verdicts"): a folder with run.json (the code, its version, the SPEC §9 law it ran, the particles'
// solid volume, geometry, rates, seeds and sigma1 levels) and per seed and level the three stage
// curves seed<S>/sigma<K>kPa/{confined,unloading,unconfined}.csv (K = sigma1 / 1000 printed as
// %g). Read strictly: any file that breaks a rule is an input::InputError naming the file, the
// line, the column and the rule (exit 2), before anything is measured or written.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "input/law_block.hpp"

namespace demkit::cases::bulk {

// One stage's rows; Z, f_at empty when the code did not give them.
struct StageCurve {
  std::string file;
  std::vector<double> t, H, sigma_a, Z, f_at;
  std::vector<int> line;  // source line of each row
};

struct LevelCurves {
  double sigma1 = 0;
  StageCurve confined, unloading, unconfined;
};

struct BulkRun {
  std::string dir;
  std::string code, version;
  input::LawBlock law;
  nlohmann::json law_json;  // the block as declared
  int particles = 0;
  double solid_volume = 0;  // m^3
  double mould_radius = 0;  // m
  double area = 0;          // pi mould_radius^2
  double consolidation_speed = 0, unconfined_speed = 0, relax_time = 0;
  std::vector<std::uint64_t> seeds;
  std::vector<double> sigma1;
  std::vector<std::vector<LevelCurves>> curves;  // [seed][level]
  bool has_Z = false, has_f_at = false;          // in every unconfined.csv
};

// The columns a stage CSV may have: t, H, sigma_a required; the rest optional.
const std::vector<std::string>& required_columns();
const std::vector<std::string>& optional_columns();

// "seed<S>/sigma<K>kPa"
std::string level_folder(std::uint64_t seed, double sigma1);

BulkRun read_bulk_run(const std::string& dir);

}  // namespace demkit::cases::bulk
