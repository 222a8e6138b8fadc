#include "io/provenance.hpp"

#include <omp.h>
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

std::string valid_utf8(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  const auto* u = reinterpret_cast<const unsigned char*>(s.data());
  for (std::size_t i = 0; i < s.size();) {
    const unsigned c = u[i];
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    bool ok = n > 0 && i + n <= s.size() && !(n == 2 && c < 0xc2);
    for (std::size_t k = 1; ok && k < n; ++k) ok = (u[i + k] & 0xc0) == 0x80;
    if (ok && n == 3) {  // no overlong forms, no surrogates
      const unsigned c1 = u[i + 1];
      ok = !(c == 0xe0 && c1 < 0xa0) && !(c == 0xed && c1 >= 0xa0);
    }
    if (ok && n == 4) {
      const unsigned c1 = u[i + 1];
      ok = c <= 0xf4 && !(c == 0xf0 && c1 < 0x90) && !(c == 0xf4 && c1 >= 0x90);
    }
    if (ok) {
      out.append(s, i, n);
      i += n;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

void set_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s += ' ';
    s += argv[i];
  }
  cmdline() = valid_utf8(s);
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
          // the kernels' threads (OMP_NUM_THREADS); results do not depend on it
          // (tests/reliability/properties.py determinism)
          {"openmp_threads", omp_get_max_threads()},
          {"date_utc", utc_now_iso()},
          {"command_line", command_line()}};
}

}  // namespace wavetank
