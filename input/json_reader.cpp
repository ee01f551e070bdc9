#include "input/json_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "input/near_name.hpp"
#include "input/text_encoding.hpp"

namespace demkit::input {
namespace {

using nlohmann::json;

// "file:line:column" of a byte offset into the text (1-based, as editors count).
std::string position(const std::string& where, std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  // nlohmann reports the offset just past the offending token
  if (col > 1) --col;
  return where + ":" + std::to_string(line) + ":" + std::to_string(col);
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1,
// column 5: " prefix (we print our own position).
std::string rule_of(const std::string& what) {
  std::string s = what;
  if (const auto b = s.find("] "); s.rfind("[json.exception.", 0) == 0 && b != std::string::npos)
    s = s.substr(b + 2);
  if (s.rfind("parse error", 0) == 0)
    if (const auto c = s.find(": "); c != std::string::npos) s = s.substr(c + 2);
  return s;
}

// The DOM builder of nlohmann plus what it does not check: a key repeated in one object
// (nlohmann silently keeps the last), nesting deeper than kMaxDepth (the copies and printers
// recurse), and numbers outside the double range (nlohmann's out_of_range.406, which is not a
// parse_error).
class StrictSax : public nlohmann::detail::json_sax_dom_parser<json> {
public:
  static constexpr std::size_t kMaxDepth = 64;
  using Base = nlohmann::detail::json_sax_dom_parser<json>;
  StrictSax(json& root, const std::string& where, std::string_view text)
      : Base(root, false), where_(where), text_(text) {}

  bool start_object(std::size_t n) {
    enter();
    frames_.push_back({true, {}, {}, 0});
    return Base::start_object(n);
  }
  bool key(std::string& k) {
    auto& f = frames_.back();
    for (const auto& seen : f.keys)
      if (seen == k)
        throw InputError(where_ + ": " + path(k) +
                         ": duplicate key (a JSON object must not repeat a key)");
    f.keys.push_back(k);
    f.current = k;
    return Base::key(k);
  }
  bool end_object() {
    frames_.pop_back();
    advance();
    return Base::end_object();
  }
  bool start_array(std::size_t n) {
    enter();
    frames_.push_back({false, {}, {}, 0});
    return Base::start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    advance();
    return Base::end_array();
  }
  bool null() { return advance(), Base::null(); }
  bool boolean(bool v) { return advance(), Base::boolean(v); }
  bool number_integer(json::number_integer_t v) { return advance(), Base::number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return advance(), Base::number_unsigned(v); }
  bool number_float(json::number_float_t v, const std::string& s) {
    advance();
    return Base::number_float(v, s);
  }
  bool string(std::string& v) { return advance(), Base::string(v); }
  template <class Exception>
  bool parse_error(std::size_t offset, const std::string& token, const Exception& ex) {
    std::string rule = rule_of(ex.what());
    if (ex.id == 406) rule = "number outside the range of a double: '" + token + "'";
    throw InputError(position(where_, text_, offset) + ": malformed JSON: " + rule);
  }

private:
  struct Frame {
    bool object;
    std::vector<std::string> keys;
    std::string current;
    std::size_t index;
  };
  void enter() const {
    if (frames_.size() >= kMaxDepth)
      throw InputError(where_ + ": " + path("") + ": nested deeper than " +
                       std::to_string(kMaxDepth) + " levels");
  }
  void advance() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }
  std::string path(const std::string& last) const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const auto& f = frames_[i];
      const bool is_last = i + 1 == frames_.size();
      if (f.object) {
        const std::string& k = is_last ? last : f.current;
        if (k.empty() && is_last) break;
        if (!p.empty()) p += '.';
        p += k;
      } else {
        p += '[';
        p += std::to_string(f.index);
        p += ']';
      }
    }
    return p.empty() ? "(top level)" : p;
  }

  std::string where_;
  std::string_view text_;
  std::vector<Frame> frames_;
};

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& where) {
  text = skip_utf8_bom(text, where);  // positions count from after it, as editors show them
  json root;
  StrictSax sax(root, where, text);
  // strict: trailing content after the value is an error; no comments
  json::sax_parse(text.begin(), text.end(), &sax, json::input_format_t::json, true, false);
  if (root.is_discarded()) throw InputError(where + ": malformed JSON");
  return root;
}

nlohmann::json load_json_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return parse_json(ss.str(), path);
}

ObjectReader::ObjectReader(const nlohmann::json& j, std::string where)
    : j_(j), where_(std::move(where)) {
  if (!j_.is_object()) throw InputError(where_ + ": must be a JSON object");
}
bool ObjectReader::has(std::string_view key) const {
  asked_.emplace(key);
  return j_.contains(std::string(key));
}

void ObjectReader::fail(std::string_view key, std::string_view rule) const {
  throw InputError(field(key) + ": " + std::string(rule));
}

const nlohmann::json* ObjectReader::find(std::string_view key) {
  asked_.emplace(key);
  auto it = j_.find(std::string(key));
  if (it == j_.end()) return nullptr;
  read_.emplace(key);
  return &*it;
}

const nlohmann::json& ObjectReader::value(std::string_view key) {
  const auto* v = find(key);
  if (!v) missing(key);
  return *v;
}

ObjectReader ObjectReader::object(std::string_view key) {
  const auto& v = value(key);
  if (!v.is_object()) fail(key, "must be a JSON object" + hint(key));
  return ObjectReader(v, field(key));
}

std::string ObjectReader::hint(std::string_view key) const {
  std::vector<std::string> known;
  for (const auto& k : asked_)
    if (k != key) known.push_back(k);
  const auto near = nearest_name(key, known);
  return near.empty() ? "" : " (did you mean '" + near + "'?)";
}

std::string ObjectReader::unasked_near(std::string_view key) const {
  std::vector<std::string> unasked;
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (!asked_.contains(it.key())) unasked.push_back(it.key());
  return nearest_name(key, unasked);
}

std::string ObjectReader::wrapper(std::string_view key) const {
  const auto looks = [&](const json& o) {
    std::size_t n = 0;
    for (const auto& k : asked_)
      n += o.contains(k);
    return n;
  };
  const std::size_t mine = looks(j_);
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    if (asked_.contains(it.key()) || !it->is_object()) continue;
    if (!key.empty() && !it->contains(std::string(key))) continue;
    if (looks(*it) > mine) return it.key();
  }
  return "";
}

namespace {
std::string wrapped(const std::string& where, const std::string& w) {
  // a block read from a whole file is named by the file alone
  const bool file = where.ends_with(".json");
  return "unknown key: the block is wrapped in '" + w + "': give its keys " +
         (file ? "at the top level of " + where : "directly in " + where) + ", not inside '" + w +
         "'";
}
}  // namespace

void ObjectReader::missing(std::string_view key) const {
  if (const auto near = unasked_near(key); !near.empty())
    fail(near, "unknown key (did you mean '" + std::string(key) + "'? '" + std::string(key) +
                   "' is required and missing)");
  if (const auto w = wrapper(key); !w.empty()) fail(w, wrapped(where_, w));
  fail(key, "missing (required)");
}

double ObjectReader::number(std::string_view key) {
  const auto& v = value(key);
  if (!v.is_number()) fail(key, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

double ObjectReader::number_or(std::string_view key, double fallback) {
  return has(key) ? number(key) : fallback;
}

bool ObjectReader::boolean_or(std::string_view key, bool fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "must be true or false");
  return v->get<bool>();
}

std::string ObjectReader::string(std::string_view key) {
  const auto& v = value(key);
  if (!v.is_string()) fail(key, "must be a string");
  return v.get<std::string>();
}

std::string ObjectReader::string_or(std::string_view key, std::string fallback) {
  return has(key) ? string(key) : std::move(fallback);
}

void ObjectReader::finish() const {
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    if (read_.contains(it.key())) continue;
    if (const auto h = hint(it.key()); !h.empty()) fail(it.key(), "unknown key" + h);
    if (it->is_object() && wrapper("") == it.key()) fail(it.key(), wrapped(where_, it.key()));
    fail(it.key(), "unknown key");
  }
}

}  // namespace demkit::input
