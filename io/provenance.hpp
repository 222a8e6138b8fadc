// Provenance for every result file: build (git revision, compiler, flags,
// library versions), host, CPU, date and command line.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace wavetank {

// `s` with every byte that is not part of valid UTF-8 replaced by U+FFFD
// (JSON holds only UTF-8: a path or an argument may hold anything).
std::string valid_utf8(const std::string& s);
// Set once by main() so every meta.json carries the exact command line.
void set_command_line(int argc, char** argv);
const std::string& command_line();
nlohmann::json provenance();
std::string cpu_model();
std::string utc_now_iso();

}  // namespace wavetank
