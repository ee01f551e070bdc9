// "Did you mean" for names typed by a user (JSON keys, CSV column names): which known name a typed
// one is near. Two degrees: the same name written in another form (case, '_' '-' ' ' '.', a
// trailing unit in brackets, a plural 's'), which is never a different quantity; and a near
// spelling (one edit in a name of >= 4 characters, two in one of >= 8), which can be.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace demkit::input {

// The same name in another form: "K1" ~ "k1", "deltap" ~ "delta_p", "Delta-P [m]" ~ "delta_p",
// "particle" ~ "particles".
bool same_form(std::string_view typed, std::string_view known);

// same_form, or within a small edit distance (insertions, deletions, substitutions and swaps of
// two neighbours, counted case-insensitively): at most 1 edit when the shorter name has >= 4
// characters, 2 when it has >= 8; none for shorter names ("k1" is not near "k2").
bool near_name(std::string_view typed, std::string_view known);

// The known name nearest to `typed` (a same-form one first, then the fewest edits; the first of
// equals), or "" when none is near. form_only: same_form candidates only.
std::string nearest_name(std::string_view typed, const std::vector<std::string>& known,
                         bool form_only = false);

}  // namespace demkit::input
