#include "input/near_name.hpp"

#include <algorithm>
#include <cctype>

namespace demkit::input {
namespace {

char lower(char c) {
  return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

// Lower case without separators and without a trailing unit "[m]" / "(m)".
std::string canonical(std::string_view s) {
  while (!s.empty() && s.back() == ' ')
    s.remove_suffix(1);
  if (!s.empty() && (s.back() == ']' || s.back() == ')')) {
    const char open = s.back() == ']' ? '[' : '(';
    if (const auto at = s.rfind(open); at != std::string_view::npos && at > 0) s = s.substr(0, at);
  }
  std::string out;
  for (const char c : s)
    if (c != '_' && c != '-' && c != ' ' && c != '.') out += lower(c);
  return out;
}

// "particles" -> "particle", "bodies" -> "body"; other names unchanged.
std::string singular(std::string s) {
  if (s.size() > 4 && s.ends_with("ies")) return s.substr(0, s.size() - 3) + "y";
  if (s.size() > 3 && s.ends_with('s') && !s.ends_with("ss")) s.pop_back();
  return s;
}

// Optimal string alignment distance, case-insensitive.
std::size_t edits(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i)
    d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j)
    d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::size_t allowed_edits(std::string_view a, std::string_view b) {
  const std::size_t len = std::min(a.size(), b.size());
  return len >= 8 ? 2 : len >= 4 ? 1 : 0;
}

}  // namespace

bool same_form(std::string_view typed, std::string_view known) {
  if (typed == known) return false;  // not another form: the name itself
  const std::string a = canonical(typed), b = canonical(known);
  return !a.empty() && (a == b || singular(a) == singular(b));
}

bool near_name(std::string_view typed, std::string_view known) {
  if (typed == known) return false;
  return same_form(typed, known) || edits(typed, known) <= allowed_edits(typed, known);
}

std::string nearest_name(std::string_view typed, const std::vector<std::string>& known,
                         bool form_only) {
  std::string best;
  std::size_t best_score = static_cast<std::size_t>(-1);
  for (const auto& k : known) {
    std::size_t score;
    if (same_form(typed, k))
      score = 0;
    else if (!form_only && near_name(typed, k))
      score = edits(typed, k);
    else
      continue;
    if (score < best_score) {
      best = k;
      best_score = score;
    }
  }
  return best;
}

}  // namespace demkit::input
