// The models experiment's diffraction scenes: a plane wave train from a wave
// maker meets a reflecting cylinder ([[constraint]] kind = "wall", a disc).
// The amplitude A(p) at each point p of a ring of radius a + lambda / 4
// around the cylinder (theta = 0 .. pi every 5 degrees; the pattern is
// symmetric) and of the line behind it (y = the centre's, from the ring to
// lambda behind the centre, every lambda / 24) is a least-squares fit of
// a cos(omega t) + b sin(omega t) + c over the last two wave periods (every
// period / 16) of the surface interpolated bilinearly from the four nodes
// around p. The exact amplitude is |eta| of MacCamy-Fuchs
// (reference/maccamy_fuchs) for water's k of the wave period and depth
// (omega^2 = g k tanh k d) times the wave maker's amplitude A_0; the error is
// max_p |A(p) - A_0 |eta_MF(p)|| / A_0. Time-gated: the scenes end before the
// wave scattered back to the wave maker (a driven, reflecting edge) and the
// side walls' images of the cylinder reach it (docs/theory.md s.16,
// experiments/models/README.md).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "models/model.hpp"
#include "models/scene.hpp"

namespace wavetank::models_exp {

class DiffractionProbe {
 public:
  explicit DiffractionProbe(const Scene& sc);
  double sample_dt() const { return period_ / 16; }
  void sample(double t, const Model<double>& m, const double* y);
  struct Point {
    std::string where;  // "ring" or "behind"
    double coord = 0;   // theta (radians) on the ring, x - centre (metres) behind
    double amplitude = 0, exact = 0;  // over A_0
  };
  struct Result {
    double err_max = 0;      // max |A - A_0 |eta_MF|| / A_0 over every point
    double err_rms_m = 0;    // RMS of A - A_0 |eta_MF| over every point, metres
    double err_front_m = 0;  // |A - A_0 |eta_MF|| at theta = pi on the ring (the lit side), metres
    double a0 = 0, ka = 0, k = 0, radius = 0;
    std::vector<Point> points;
  };
  Result result() const;

 private:
  struct Sampled {
    Point p;
    std::array<std::size_t, 4> node{};
    std::array<double, 4> w{};
    std::array<double, 3> rhs{0, 0, 0};
  };
  double period_, omega_, t_fit_, a0_, k_, radius_;
  std::vector<double> z_;
  std::vector<Sampled> pts_;
  double gram_[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

}  // namespace wavetank::models_exp
