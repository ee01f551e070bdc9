// The byte-order marks at the start of a text file, one rule for every reader (JSON and CSV): a
// UTF-8 BOM (EF BB BF, which spreadsheet programs write with "CSV UTF-8") is skipped; a UTF-16 or
// UTF-32 BOM is bad input (the readers take UTF-8 only).
#pragma once

#include <string>
#include <string_view>

namespace demkit::input {

// `text` without a leading UTF-8 BOM; InputError "<where>: starts with a UTF-16 byte-order mark
// ..." for a UTF-16/32 one.
std::string_view skip_utf8_bom(std::string_view text, const std::string& where);

}  // namespace demkit::input
