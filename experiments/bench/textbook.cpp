// Textbook baseline (see textbook.hpp): positions are absolute here.
#include "experiments/bench/textbook.hpp"

#include <cmath>

namespace wavetank::bench {

Textbook::Textbook(int nx, int ny, double h, double m, double c, double gamma)
    : nx_(nx), ny_(ny), h_(h), gamma_(gamma), nodes_(static_cast<std::size_t>(nx) * ny) {
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Node& n = nodes_[j * nx + i];
      n = Node{{i * h, j * h, 0}, {0, 0, 0}, {0, 0, 0}, m, i == 0 || j == 0 || i == nx - 1 || j == ny - 1};
    }
  auto add = [&](int a, int b) {
    const double dx = nodes_[b].x[0] - nodes_[a].x[0], dy = nodes_[b].x[1] - nodes_[a].x[1];
    springs_.push_back({a, b, std::sqrt(dx * dx + dy * dy), c});
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * nx + i;
      if (i + 1 < nx) add(a, a + 1);
      if (j + 1 < ny) add(a, a + nx);
      if (i + 1 < nx && j + 1 < ny) add(a, a + nx + 1);
      if (i > 0 && j + 1 < ny) add(a, a + nx - 1);
    }
}

void Textbook::kick(double amplitude, double radius) {
  const double cx = 0.5 * (nx_ - 1) * h_, cy = 0.5 * (ny_ - 1) * h_;
  for (Node& n : nodes_) {
    if (n.fixed) continue;
    const double r2 = (n.x[0] - cx) * (n.x[0] - cx) + (n.x[1] - cy) * (n.x[1] - cy);
    n.v[2] += amplitude * std::exp(-r2 / (radius * radius));
  }
}

void Textbook::step(double dt) {
  for (Node& n : nodes_) n.f[0] = n.f[1] = n.f[2] = 0;
  for (const SpringAB& s : springs_) {
    Node &a = nodes_[s.a], &b = nodes_[s.b];
    double r[3];
    for (int c = 0; c < 3; ++c) r[c] = b.x[c] - a.x[c];
    const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double k = s.c * (l - s.rest) / l;
    for (int c = 0; c < 3; ++c) {
      a.f[c] += k * r[c];
      b.f[c] -= k * r[c];
    }
  }
  for (Node& n : nodes_) {
    if (n.fixed) continue;
    for (int c = 0; c < 3; ++c) {
      const double acc = (n.f[c] - gamma_ * n.v[c]) / n.mass;
      n.v[c] += acc * dt;
      n.x[c] += n.v[c] * dt;
    }
  }
}

}  // namespace wavetank::bench
