#include "verify/faults.hpp"

#include <stdexcept>

namespace demkit::verify {

const std::array<FaultInfo, fault_count>& fault_catalogue() {
  static const std::array<FaultInfo, fault_count> c{{
#define DEMKIT_FAULT(id, name, cause) {Fault::id, name, cause},
#include "verify/faults.def"
#undef DEMKIT_FAULT
  }};
  return c;
}

const FaultInfo& fault_info(Fault f) {
  const auto i = static_cast<std::size_t>(f);
  if (i >= fault_count) throw std::out_of_range("fault_info: not a fault");
  return fault_catalogue()[i];
}

std::optional<Fault> fault_by_name(std::string_view name) {
  for (const auto& f : fault_catalogue())
    if (name == f.name) return f.id;
  return std::nullopt;
}

namespace {

// The members `field` of the faults in s, in catalogue order, joined with sep.
std::string join(FaultSet s, const char* FaultInfo::*field, std::string_view sep) {
  std::string out;
  for (const auto& f : fault_catalogue())
    if (has(s, f.id)) {
      if (!out.empty()) out += sep;
      out += f.*field;
    }
  return out;
}

}  // namespace

std::string fault_set_name(FaultSet s) {
  const std::string out = join(s, &FaultInfo::name, "+");
  return out.empty() ? "none" : out;
}

std::string fault_set_cause(FaultSet s) {
  return join(s, &FaultInfo::cause, "; and ");
}

}  // namespace demkit::verify
