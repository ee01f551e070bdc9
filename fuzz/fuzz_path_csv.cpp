// Target: the path CSVs: demkit contact path --path (t,delta[,delta_dot]) and
// demkit verify plugin --replay (t,delta[,delta_dot][,v_t], a trailing tangential ramp).
#include "fuzz/fuzz_common.hpp"
#include "input/csv.hpp"
#include "verify/drive_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = demkit::fuzz::write_scratch(data, size, "path.csv");
  demkit::fuzz::guarded([&] { demkit::input::read_path_csv(file); });
  demkit::fuzz::guarded([&] { demkit::verify::read_path_file(file); });
  return 0;
}
