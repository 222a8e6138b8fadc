// One declaration per scene key: its name, type, default, allowed range and a
// one-line doc, bound to the member of the scene (or of one [[constraint]],
// [[object]], [[disturbance]] table) it sets. The scene reader (io/scene_io),
// `wavetank validate`'s JSON, the defaults and the key table in
// experiments/scenes/README.md all come from these declarations; models add
// their own [model] keys through their registry row (models/registry.hpp).
//
// Every number key rejects NaN and infinities; integers are range-checked as
// 64-bit values before they are narrowed to their member.
#pragma once
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace wavetank {

struct Scene;

enum class KeyType { number, integer, boolean, text, choice, numbers, rows };
const char* to_string(KeyType t);

// A value as the scene reader sees it (integers are kept apart from numbers so
// that 3.5 is refused for an integer key).
using KeyValue = std::variant<double, long long, bool, std::string, std::vector<double>, std::vector<std::vector<double>>>;
// Values by key name (a method's options).
using Options = std::map<std::string, KeyValue>;

// Closed or open bounds of a number or integer key.
struct KeyRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const;  // "> 0", ">= 0", "in [0, 4]", "any"
};
inline KeyRange positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
inline KeyRange non_negative() { return {0, std::numeric_limits<double>::infinity(), false, false}; }
inline KeyRange any_value() { return {}; }
inline KeyRange closed(double lo, double hi) { return {lo, hi, false, false}; }
inline KeyRange at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }

// Target: Scene for the [grid] ... [record] tables, the spec struct for the
// arrays of tables. `derive`, when set, computes the default from the scene
// read so far (tables are read in declaration order).
template <class Target>
struct Key {
  std::string name;  // within its table
  KeyType type = KeyType::number;
  std::string doc;
  KeyValue def;
  // A default that depends on other keys: the scene read so far and the
  // table's own target (the same scene for the scene's tables).
  std::function<KeyValue(const Scene&, const Target&)> derive;
  std::string def_text;                           // how a derived default reads in the docs
  KeyRange range;                                 // number, integer; for numbers/rows: each element
  std::vector<std::string> choices;               // choice
  std::size_t length = 0;                         // numbers (0: any length), rows: row length
  std::function<void(Target&, const KeyValue&)> set;
  std::function<KeyValue(const Target&)> get;
  bool echo = true;  // written back by scene_to_json (false for a key another key already shows)
};

// ---- declaration helpers: each key is one call --------------------------------
// acc: a callable Target& -> Member&.

template <class Target, class Acc>
Key<Target> number_key(std::string name, Acc acc, double def, KeyRange range, std::string doc) {
  Key<Target> k{std::move(name), KeyType::number, std::move(doc), def, {}, {}, range, {}, 0, {}, {}};
  k.set = [acc](Target& t, const KeyValue& v) { acc(t) = std::get<double>(v); };
  k.get = [acc](const Target& t) { return KeyValue(static_cast<double>(acc(const_cast<Target&>(t)))); };
  return k;
}

template <class Target, class Acc>
Key<Target> integer_key(std::string name, Acc acc, long long def, KeyRange range, std::string doc) {
  Key<Target> k{std::move(name), KeyType::integer, std::move(doc), def, {}, {}, range, {}, 0, {}, {}};
  k.set = [acc](Target& t, const KeyValue& v) {
    using M = std::remove_reference_t<decltype(acc(t))>;
    acc(t) = static_cast<M>(std::get<long long>(v));  // the range was checked as 64-bit first
  };
  k.get = [acc](const Target& t) { return KeyValue(static_cast<long long>(acc(const_cast<Target&>(t)))); };
  return k;
}

template <class Target, class Acc>
Key<Target> bool_key(std::string name, Acc acc, bool def, std::string doc) {
  Key<Target> k{std::move(name), KeyType::boolean, std::move(doc), def, {}, {}, {}, {}, 0, {}, {}};
  k.set = [acc](Target& t, const KeyValue& v) { acc(t) = std::get<bool>(v); };
  k.get = [acc](const Target& t) { return KeyValue(static_cast<bool>(acc(const_cast<Target&>(t)))); };
  return k;
}

template <class Target, class Acc>
Key<Target> text_key(std::string name, Acc acc, std::string def, std::string doc) {
  Key<Target> k{std::move(name), KeyType::text, std::move(doc), std::move(def), {}, {}, {}, {}, 0, {}, {}};
  k.set = [acc](Target& t, const KeyValue& v) { acc(t) = std::get<std::string>(v); };
  k.get = [acc](const Target& t) { return KeyValue(std::string(acc(const_cast<Target&>(t)))); };
  return k;
}

// A string from a fixed list, mapped to an enum (or any value type E).
template <class Target, class E, class Acc>
Key<Target> choice_key(std::string name, Acc acc, std::vector<std::pair<std::string, E>> map, std::string def,
                       std::string doc) {
  Key<Target> k{std::move(name), KeyType::choice, std::move(doc), std::move(def), {}, {}, {}, {}, 0, {}, {}};
  for (const auto& [s, e] : map) k.choices.push_back(s);
  k.set = [acc, map](Target& t, const KeyValue& v) {
    for (const auto& [s, e] : map)
      if (s == std::get<std::string>(v)) acc(t) = e;
  };
  k.get = [acc, map](const Target& t) {
    const E cur = acc(const_cast<Target&>(t));
    for (const auto& [s, e] : map)
      if (e == cur) return KeyValue(s);
    return KeyValue(std::string("?"));
  };
  return k;
}

// A fixed-length array of numbers into std::array<double, N> (or any length into std::vector<double>).
template <class Target, class Acc>
Key<Target> numbers_key(std::string name, Acc acc, std::vector<double> def, std::size_t length, KeyRange range,
                        std::string doc) {
  Key<Target> k{std::move(name), KeyType::numbers, std::move(doc), std::move(def), {}, {}, range, {}, length, {}, {}};
  k.set = [acc](Target& t, const KeyValue& v) {
    const auto& in = std::get<std::vector<double>>(v);
    auto& m = acc(t);
    if constexpr (requires { m.resize(0); }) m.assign(in.begin(), in.end());
    else
      for (std::size_t q = 0; q < m.size(); ++q) m[q] = in[q];
  };
  k.get = [acc](const Target& t) {
    const auto& m = acc(const_cast<Target&>(t));
    return KeyValue(std::vector<double>(m.begin(), m.end()));
  };
  return k;
}

// An array of rows of `length` numbers into std::vector<std::array<double, length>>.
template <class Target, class Acc>
Key<Target> rows_key(std::string name, Acc acc, std::size_t length, KeyRange range, std::string doc) {
  Key<Target> k{std::move(name), KeyType::rows, std::move(doc), std::vector<std::vector<double>>{}, {}, {}, range,
                {}, length, {}, {}};
  k.set = [acc](Target& t, const KeyValue& v) {
    auto& m = acc(t);
    m.clear();
    for (const auto& row : std::get<std::vector<std::vector<double>>>(v)) {
      typename std::remove_reference_t<decltype(m)>::value_type r{};
      for (std::size_t q = 0; q < r.size(); ++q) r[q] = row[q];
      m.push_back(r);
    }
  };
  k.get = [acc](const Target& t) {
    std::vector<std::vector<double>> out;
    for (const auto& r : acc(const_cast<Target&>(t))) out.emplace_back(r.begin(), r.end());
    return KeyValue(out);
  };
  return k;
}

// The default of `k` computed from the scene read so far; `text` is how the docs show it.
template <class Target, class Fn>
Key<Target> derived(Key<Target> k, Fn derive, std::string text) {
  k.derive = std::move(derive);
  k.def_text = std::move(text);
  return k;
}

// One table of the scene file: "grid", "model", ..., or "disturbance" for [[disturbance]].
template <class Target>
struct KeyTable {
  std::string table;
  bool array = false;  // [[table]]
  std::string doc;
  std::vector<Key<Target>> keys;
};

// Keys stored by name in an options map (e.g. an integrator's [integrator]
// table): acc returns the map, the key's value lives at map[name].
template <class Target, class Acc>
Key<Target> option_key(std::string name, KeyType type, Acc acc, KeyValue def, KeyRange range, std::string doc,
                       std::vector<std::string> choices = {}) {
  Key<Target> k{name, type, std::move(doc), std::move(def), {}, {}, range, std::move(choices), 0, {}, {}};
  k.set = [acc, name](Target& t, const KeyValue& v) { acc(t)[name] = v; };
  k.get = [acc, name](const Target& t) {
    const auto& m = acc(const_cast<Target&>(t));
    const auto it = m.find(name);
    return it == m.end() ? KeyValue{} : it->second;
  };
  return k;
}

// A typed override "table.key" (arrays of tables by index: "disturbance.0.amplitude").
struct Override {
  std::string key;
  KeyValue value;
};
using Overrides = std::vector<Override>;

// A value as TOML writes it (shortest round-trip decimal for numbers).
std::string key_value_text(const KeyValue& v);

}  // namespace wavetank
