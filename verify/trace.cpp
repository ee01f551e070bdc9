#include "verify/trace.hpp"

#include <algorithm>

#include "input/csv.hpp"

namespace demkit::verify {

Trace load_trace(const std::string& path) {
  const auto csv = input::read_csv(path, {"t", "delta", "delta_dot", "f_n"}, {"f_hys", "delta_p"},
                                   /*allow_extra=*/true);
  Trace tr;
  tr.source = path;
  const auto col = [&](const char* name) { return static_cast<std::size_t>(csv.column(name)); };
  tr.t = csv.columns[col("t")];
  tr.delta = csv.columns[col("delta")];
  tr.delta_dot = csv.columns[col("delta_dot")];
  tr.f_n = csv.columns[col("f_n")];
  if (csv.column("f_hys") >= 0) tr.f_hys = csv.columns[col("f_hys")];
  if (csv.column("delta_p") >= 0) tr.delta_p = csv.columns[col("delta_p")];
  tr.digits_delta = csv.precision[col("delta")].digits;
  tr.digits_delta_dot = csv.precision[col("delta_dot")].digits;
  tr.digits_f_n = csv.precision[col("f_n")].digits;
  tr.digits = std::max({tr.digits_delta, tr.digits_delta_dot, tr.digits_f_n});
  tr.half_unit_delta = input::half_units(csv, col("delta"), tr.digits);
  tr.half_unit_delta_dot = input::half_units(csv, col("delta_dot"), tr.digits);
  tr.half_unit_f_n = input::half_units(csv, col("f_n"), tr.digits);
  tr.line = csv.line;
  for (std::size_t i = 1; i < tr.rows(); ++i)
    if (tr.t[i] < tr.t[i - 1])
      throw input::InputError(path + ":" + std::to_string(tr.line[i]) +
                              ": column 't': must not decrease");
  return tr;
}

}  // namespace demkit::verify
