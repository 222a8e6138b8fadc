#include "models/keys.hpp"

#include <charconv>
#include <cstdio>

namespace wavetank {

const char* to_string(KeyType t) {
  switch (t) {
    case KeyType::number: return "number";
    case KeyType::integer: return "integer";
    case KeyType::boolean: return "true or false";
    case KeyType::text: return "string";
    case KeyType::choice: return "string";
    case KeyType::numbers: return "array of numbers";
    case KeyType::rows: return "array of arrays of numbers";
  }
  return "?";
}

namespace {
// The shortest decimal that reads back as the same double; a float keeps a
// decimal point (as TOML writes floats).
std::string shortest(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (std::isfinite(v) && s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}
// The same without the forced decimal point (integer bounds).
std::string plain(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t q = 0; q < v.size(); ++q) s += (q ? ", " : "") + shortest(v[q]);
  return s + "]";
}
}  // namespace

std::string KeyRange::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + plain(lo) + ", " + plain(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + plain(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + plain(hi);
  return "any";
}

std::string key_value_text(const KeyValue& v) {
  struct V {
    std::string operator()(double d) const { return shortest(d); }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    std::string operator()(const std::vector<double>& a) const { return list(a); }
    std::string operator()(const std::vector<std::vector<double>>& r) const {
      std::string s = "[";
      for (std::size_t q = 0; q < r.size(); ++q) s += (q ? ", " : "") + list(r[q]);
      return s + "]";
    }
  };
  return std::visit(V{}, v);
}

}  // namespace wavetank
