// `wavetank models` and `wavetank keys`: the model registry and the scene
// key table as the program knows them. `keys --markdown` prints the key
// table of experiments/scenes/README.md; `keys --check FILE` fails when the
// table between FILE's markers is not the generated one (a test runs it),
// `keys --update FILE` rewrites that section and nothing else.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/commands.hpp"
#include "io/scene_keys.hpp"
#include "models/registry.hpp"

namespace wavetank {

namespace {

const char* edge_list(const ModelFeatures& f, std::string& buf) {
  buf.clear();
  for (auto e : f.edges) {
    if (!buf.empty()) buf += ',';
    buf += to_string(e);
  }
  return buf.c_str();
}

}  // namespace

int cmd_models(bool json) {
  if (json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& m : model_registry()) {
      nlohmann::json keys = nlohmann::json::array();
      for (const auto& k : m.keys) keys.push_back("model." + k.name);
      std::vector<std::string> edges;
      for (auto e : m.features.edges) edges.emplace_back(to_string(e));
      arr.push_back({{"name", m.name},
                     {"summary", m.summary},
                     {"second_order", m.second_order},
                     {"edges", edges},
                     {"objects", m.features.objects},
                     {"float", static_cast<bool>(m.make_float) && m.features.float32},
                     {"keys", keys}});
    }
    std::cout << arr.dump(2) << "\n";
    return 0;
  }
  std::printf("%-14s %-7s %-6s %-36s %s\n", "name", "order", "float", "edges", "summary");
  std::string buf;
  for (const auto& m : model_registry())
    std::printf("%-14s %-7s %-6s %-36s %s\n", m.name.c_str(), m.second_order ? "second" : "first",
                m.make_float && m.features.float32 ? "yes" : "no", edge_list(m.features, buf), m.summary.c_str());
  return 0;
}

int cmd_keys(const std::string& check_file, const std::string& update_file) {
  const std::string table = scene_keys_markdown();
  const std::string file = check_file.empty() ? update_file : check_file;
  if (file.empty()) {
    std::cout << table;
    return 0;
  }
  std::ifstream in(file);
  if (!in) {
    std::cerr << "wavetank keys: cannot read " << file << "\n";
    return 2;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string b = keys_begin_marker(), e = keys_end_marker();
  const auto pb = text.find(b), pe = text.find(e);
  if (pb == std::string::npos || pe == std::string::npos || pe < pb) {
    std::cerr << "wavetank keys: " << file << " has no generated key table (markers '" << b << "' ... '" << e
              << "')\n";
    return 2;
  }
  const std::size_t start = pb + b.size() + 1;  // after the marker's newline
  const std::string current = text.substr(start, pe - start);
  if (!check_file.empty()) {
    if (current == table) return 0;
    std::cerr << "wavetank keys: the key table in " << file
              << " differs from the scene key declarations; regenerate it with `./wavetank keys --update " << file
              << "`\n";
    return 1;
  }
  const std::string updated = text.substr(0, start) + table + text.substr(pe);
  const std::string tmp = file + ".wavetank-tmp";
  {
    std::ofstream out(tmp);
    out << updated;
    if (!out) {
      std::cerr << "wavetank keys: cannot write " << tmp << "\n";
      return 1;
    }
  }
  std::rename(tmp.c_str(), file.c_str());
  return 0;
}

}  // namespace wavetank
