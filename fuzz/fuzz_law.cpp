// Target: a contact-law parameter file (P.json of demkit contact/oracle/verify), read as the
// verify commands read it (mass optional when e = 1) and as the contact commands do.
#include "fuzz/fuzz_common.hpp"
#include "input/law_block.hpp"
#include "verify/law_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = demkit::fuzz::write_scratch(data, size, "P.json");
  demkit::fuzz::guarded([&] { demkit::verify::load_law(file); });
  demkit::fuzz::guarded([&] { demkit::input::load_two_body_file(file, true); });
  return 0;
}
