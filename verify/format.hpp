// Small formatting helpers shared by the verdict printers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "demkit/oracles/law.hpp"

namespace demkit::verify {

std::string fmt(double x, int digits = 6);         // %.<digits>g
std::string law_summary(const oracles::Law& law);  // "k1=... k2=... ... limit_force=false"
nlohmann::json law_json(const oracles::Law& law);
nlohmann::json number(double x);  // null for NaN / inf

}  // namespace demkit::verify
