// Target: a case file (cases/<dir>/<name>.json, every kind including scene cases with their
// measure blocks), loaded as demkit check/run load it. The scratch file is fuzz/case.json, so
// the seed corpus carries "case": "fuzz/case" (./kit fuzz rewrites the seeds' ids).
#include "cases/lib/case_file.hpp"
#include "fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = demkit::fuzz::write_scratch(data, size, "fuzz/case.json");
  demkit::fuzz::guarded([&] { demkit::cases::load_case(file); });
  return 0;
}
