#include "io/provenance.hpp"

#include <unistd.h>

#include <ctime>
#include <fstream>
#include <thread>

#include "io/build_info.hpp"

namespace wavetank {

namespace {
std::string& cmdline() {
  static std::string s;
  return s;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s += ' ';
    s += argv[i];
  }
  cmdline() = s;
}
const std::string& command_line() { return cmdline(); }

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto p = line.find(':');
      if (p != std::string::npos) return line.substr(p + 2);
    }
  }
  return "unknown";
}

std::string utc_now_iso() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

nlohmann::json provenance() {
  const auto& b = build_info();
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return {{"git_revision", b.git_revision},
          {"compiler", b.compiler},
          {"flags", b.flags},
          {"build_type", b.build_type},
          {"libraries",
           {{"sundials", b.sundials_version},
            {"gsl", b.gsl_version},
            {"fftw", b.fftw_version},
            {"eigen", b.eigen_version}}},
          {"host", host},
          {"cpu", cpu_model()},
          {"hardware_threads", std::thread::hardware_concurrency()},
          {"date_utc", utc_now_iso()},
          {"command_line", command_line()}};
}

}  // namespace wavetank
