// Expanding a sweep's axes into runs (sweep_plan.hpp): the product, the ids.
#include "run/sweep_plan.hpp"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>

namespace wavetank::sweep {

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& what) {
  throw SweepError(where + ": " + key + ": " + what);
}

std::string value_text(const KeyValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return key_value_text(v);
}

// A value as part of a directory name: letters, digits and . + - _ kept;
// spaces, brackets and quotes dropped, an array's commas become ':'
// ("[1, 2]" -> "1:2"), anything else '~'. Two values that read the same are
// refused by expand().
std::string id_part(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-' || c == '_') out += c;
    else if (c == ',') out += ':';
    else if (c != ' ' && c != '[' && c != ']' && c != '"' && c != '\'') out += '~';
  }
  return out.empty() ? "~" : out;
}

}  // namespace

const KeyValue& Run::value(const std::string& key) const {
  for (auto it = set.rbegin(); it != set.rend(); ++it)  // an axis value comes after the fixed one
    if (it->key == key) return it->value;
  throw std::logic_error("sweep run " + id + ": no value for '" + key + "'");
}

double Run::number(const std::string& key) const {
  const KeyValue& v = value(key);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  throw std::logic_error("sweep run " + id + ": '" + key + "' is not a number");
}

std::string Run::text(const std::string& key) const {
  const KeyValue& v = value(key);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  throw std::logic_error("sweep run " + id + ": '" + key + "' is not a string");
}

std::vector<std::string> axis_keys(const std::vector<Axis>& axes) {
  std::vector<std::string> out;
  for (const auto& ax : axes) out.insert(out.end(), ax.keys.begin(), ax.keys.end());
  return out;
}

void check_axis_keys(const std::vector<Axis>& axes, const std::string& where) {
  std::set<std::string> keys;
  for (const auto& k : axis_keys(axes))
    if (!keys.insert(k).second) fail(where, "axis", "key '" + k + "' is on two axes");
}

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<Run> expand(const Overrides& fixed, const std::vector<Axis>& axes, const std::string& where) {
  check_axis_keys(axes, where);
  for (std::size_t a = 0; a < axes.size(); ++a) {  // the reader checks these too; code-built axes are held to the same
    if (axes[a].keys.empty() || axes[a].values.empty())
      fail(where, "axis[" + std::to_string(a) + "]", "needs a key and a non-empty list of values");
    for (const auto& entry : axes[a].values)
      if (entry.size() != axes[a].keys.size())
        fail(where, "axis[" + std::to_string(a) + "]",
             "a zipped axis needs one value per key (" + std::to_string(axes[a].keys.size()) + ")");
  }
  // names in run ids: the key's last part, or the whole key where two axes share it
  std::map<std::string, int> leaves;
  for (const auto& k : axis_keys(axes)) ++leaves[k.substr(k.rfind('.') + 1)];
  auto label = [&](const std::string& k) {
    const std::string leaf = k.substr(k.rfind('.') + 1);
    return leaves[leaf] > 1 ? k : leaf;
  };
  std::size_t total = 1;
  for (const auto& ax : axes) {
    total *= ax.values.size();
    if (total > 100000) fail(where, "axis", "expands to more than 100000 runs");
  }
  std::vector<Run> runs;
  std::map<std::string, std::size_t> seen;
  for (std::size_t r = 0; r < total; ++r) {
    Run run;
    run.index = r;
    run.set = fixed;
    std::size_t rest = r;
    std::vector<std::size_t> pick(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {  // the last axis varies fastest
      pick[a] = rest % axes[a].values.size();
      rest /= axes[a].values.size();
    }
    std::string id;
    for (std::size_t a = 0; a < axes.size(); ++a)
      for (std::size_t q = 0; q < axes[a].keys.size(); ++q) {
        const auto& key = axes[a].keys[q];
        const auto& v = axes[a].values[pick[a]][q];
        run.set.push_back({key, v});
        run.values.push_back({key, value_text(v)});
        id += (id.empty() ? "" : ",") + id_part(label(key)) + "=" + id_part(value_text(v));
      }
    if (id.empty()) id = "base";
    if (id.size() > 160) id = id.substr(0, 140) + "-" + fnv1a_hex(id);  // a file name stays well under 255
    if (const auto it = seen.find(id); it != seen.end())
      fail(where, "axis", "runs " + std::to_string(it->second) + " and " + std::to_string(r) +
                              " get the same id '" + id + "' (two values that read the same in a directory name)");
    seen[id] = r;
    run.id = id;
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace wavetank::sweep
