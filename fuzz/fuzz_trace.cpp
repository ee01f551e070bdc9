// Target: a force trace of another code (demkit verify trace --trace), read and judged against
// a fixed adhesive elasto-plastic law, the recogniser and the verdict printers included.
#include "demkit/oracles/law.hpp"
#include "fuzz/fuzz_common.hpp"
#include "input/json_reader.hpp"
#include "input/law_block.hpp"
#include "verify/judge.hpp"
#include "verify/law_input.hpp"
#include "verify/report_trace.hpp"
#include "verify/trace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto law = [] {
    demkit::input::ObjectReader r(
        demkit::input::parse_json(R"({"k1": 1000, "k2": 5000, "f0": -1e-4, "kadh": 200,
                                      "e": 0.5, "n": 1.5, "mass_star": 1e-6})",
                                  "law"),
        "law");
    return demkit::verify::to_oracle_law(demkit::input::read_two_body(r));
  }();
  const auto file = demkit::fuzz::write_scratch(data, size, "trace.csv");
  demkit::fuzz::guarded([&] {
    const auto tr = demkit::verify::load_trace(file);
    if (tr.rows() > 400) return;  // the recogniser is ~200 law runs per row: keep execs fast
    const auto v = demkit::verify::judge_trace(law, tr, demkit::verify::Tolerance{});
    (void)demkit::verify::trace_verdict_text("fuzz", file, law, v);
    (void)demkit::verify::trace_verdict_json(file, law, v).dump();
  });
  return 0;
}
