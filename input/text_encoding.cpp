#include "input/text_encoding.hpp"

#include "input/input_error.hpp"

namespace demkit::input {

std::string_view skip_utf8_bom(std::string_view text, const std::string& where) {
  if (text.starts_with("\xEF\xBB\xBF")) return text.substr(3);
  const auto refuse = [&](const char* kind) {
    throw InputError(where + ":1:1: starts with a " + std::string(kind) +
                     " byte-order mark: the readers take UTF-8 only (save it as UTF-8)");
  };
  if (text.starts_with(std::string_view("\x00\x00\xFE\xFF", 4)) ||
      text.starts_with(std::string_view("\xFF\xFE\x00\x00", 4)))
    refuse("UTF-32");
  if (text.starts_with("\xFE\xFF") || text.starts_with("\xFF\xFE")) refuse("UTF-16");
  return text;
}

}  // namespace demkit::input
