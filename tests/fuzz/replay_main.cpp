// A main for the fuzz targets where libFuzzer is not linked (any compiler):
// runs LLVMFuzzerTestOneInput once on every file named, or found under a
// folder named, on the command line, and says how many. ctest runs each
// target over its committed seed corpus this way (fuzz.*.corpus).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {
void replay(const std::filesystem::path& p, int& n) {
  std::ifstream in(p, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  ++n;
}
}  // namespace

int main(int argc, char** argv) {
  int n = 0;
  for (int k = 1; k < argc; ++k) {
    const std::filesystem::path p(argv[k]);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) replay(e.path(), n);
    } else {
      replay(p, n);
    }
  }
  std::cout << n << " inputs replayed\n";
  return n > 0 ? 0 : 1;
}
