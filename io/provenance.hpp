// Provenance for every result file: build (git revision, compiler, flags,
// library versions), host, CPU, date and command line.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace wavetank {

// Set once by main() so every meta.json carries the exact command line.
void set_command_line(int argc, char** argv);
const std::string& command_line();
nlohmann::json provenance();
std::string cpu_model();
std::string utc_now_iso();

}  // namespace wavetank
