#include "verify/trace.hpp"

#include "input/csv.hpp"

namespace demkit::verify {

Trace load_trace(const std::string& path) {
  const auto csv = input::read_csv(path, {"t", "delta", "delta_dot", "f_n"}, {"f_hys", "delta_p"},
                                  /*allow_extra=*/true);
  Trace tr;
  tr.source = path;
  tr.t = csv.columns[csv.column("t")];
  tr.delta = csv.columns[csv.column("delta")];
  tr.delta_dot = csv.columns[csv.column("delta_dot")];
  tr.f_n = csv.columns[csv.column("f_n")];
  if (csv.column("f_hys") >= 0) tr.f_hys = csv.columns[csv.column("f_hys")];
  if (csv.column("delta_p") >= 0) tr.delta_p = csv.columns[csv.column("delta_p")];
  tr.line = csv.line;
  for (std::size_t i = 1; i < tr.rows(); ++i)
    if (tr.t[i] < tr.t[i - 1])
      throw input::InputError(path + ":" + std::to_string(tr.line[i]) + ": column 't': must not decrease");
  return tr;
}

}  // namespace demkit::verify
