// Pinhole camera maths (see camera.hpp).
#include "surface/camera.hpp"

#include <cmath>

namespace wavetank {

namespace {
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalized(const Vec3& a) {
  const double l = std::sqrt(dot(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}
}  // namespace

void Camera::basis(Vec3& s, Vec3& u, Vec3& f) const {
  f = normalized(sub(target, eye));
  s = normalized(cross(f, up));
  u = cross(s, f);
}

double Camera::pixels_per_radian() const {
  return 0.5 * height / std::tan(0.5 * fov_y_deg * M_PI / 180.0);
}

double Camera::depth(const Vec3& p) const {
  Vec3 s, u, f;
  basis(s, u, f);
  return dot(f, sub(p, eye));
}

std::array<double, 2> Camera::project(const Vec3& p) const {
  Vec3 s, u, f;
  basis(s, u, f);
  const Vec3 d = sub(p, eye);
  const double z = dot(f, d), k = pixels_per_radian();
  return {0.5 * width + k * dot(s, d) / z, 0.5 * height - k * dot(u, d) / z};
}

std::array<double, 16> Camera::projection_matrix() const {
  const double t = 1.0 / std::tan(0.5 * fov_y_deg * M_PI / 180.0);
  const double a = static_cast<double>(width) / height, n = near_clip, fa = far_clip;
  std::array<double, 16> m{};
  m[0] = t / a;
  m[5] = t;
  m[10] = (fa + n) / (n - fa);
  m[11] = -1;
  m[14] = 2 * fa * n / (n - fa);
  return m;
}

std::array<double, 16> Camera::view_matrix() const {
  Vec3 s, u, f;
  basis(s, u, f);
  std::array<double, 16> m{};
  for (int c = 0; c < 3; ++c) {
    m[4 * c + 0] = s[c];
    m[4 * c + 1] = u[c];
    m[4 * c + 2] = -f[c];
  }
  m[12] = -dot(s, eye);
  m[13] = -dot(u, eye);
  m[14] = dot(f, eye);
  m[15] = 1;
  return m;
}

Vec3 Camera::ray_direction(double px, double py) const {
  Vec3 s, u, f;
  basis(s, u, f);
  const double k = pixels_per_radian();
  const double a = (px - 0.5 * width) / k, b = (0.5 * height - py) / k;
  return normalized({f[0] + a * s[0] + b * u[0], f[1] + a * s[1] + b * u[1], f[2] + a * s[2] + b * u[2]});
}

double screen_error(const Camera& cam, const Vec3& truth, const Vec3& approx) {
  if (cam.depth(truth) > cam.near_clip && cam.depth(approx) > cam.near_clip) {
    const auto a = cam.project(truth), b = cam.project(approx);
    return std::hypot(a[0] - b[0], a[1] - b[1]);
  }
  const Vec3 d = sub(truth, approx);
  return cam.pixels_per_radian() * std::sqrt(dot(d, d)) / cam.near_clip;
}

}  // namespace wavetank
