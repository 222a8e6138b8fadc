// The textbook baseline: array of structs, double, an explicit spring list,
// forces scattered to both ends, then a separate update loop (the paper's
// scheme as one would first write it). Fixed edges; stretch c (l - L) r / l.
#pragma once
#include <vector>

namespace wavetank::bench {

class Textbook {
 public:
  Textbook(int nx, int ny, double h, double m, double c, double gamma);
  void kick(double amplitude, double radius);  // central Gaussian velocity kick
  void step(double dt);
  std::size_t springs() const { return springs_.size(); }
  double height(int k) const { return nodes_[k].x[2]; }

 private:
  struct Node {
    double x[3], v[3], f[3];
    double mass;
    bool fixed;
  };
  struct SpringAB {
    int a, b;
    double rest, c;
  };
  int nx_, ny_;
  double h_, gamma_;
  std::vector<Node> nodes_;
  std::vector<SpringAB> springs_;
};

}  // namespace wavetank::bench
