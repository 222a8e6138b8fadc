// The one FFTW planner lock (models/fftw_api.hpp).
#include "models/fftw_api.hpp"

namespace wavetank::fftw {

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace wavetank::fftw
