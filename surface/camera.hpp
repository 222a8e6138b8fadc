// A pinhole camera and the screen-space error of the view-dependent
// triangulation. Pixel coordinates of a point P with view basis (s, u, f)
// (right, up, forward) and depth d = f.(P - eye):
//   px = W/2 + K s.(P - eye) / d,  py = H/2 - K u.(P - eye) / d,
//   K  = (H/2) / tan(fov_y / 2)   (pixels per unit of x/d; square pixels).
// This is exactly what gl_draw's projection does, so errors measured here
// are errors in the rendered image.
#pragma once
#include <array>

namespace wavetank {

using Vec3 = std::array<double, 3>;

struct Camera {
  Vec3 eye{25, -40, 35};
  Vec3 target{25, 25, 0};
  Vec3 up{0, 0, 1};
  double fov_y_deg = 45;
  int width = 800;   // viewport, pixels
  int height = 600;
  double near_clip = 0.1;
  double far_clip = 1000;

  double pixels_per_radian() const;  // K
  double depth(const Vec3& p) const; // along the view direction
  // Pixel coordinates (x right, y down); valid when depth(p) > near_clip.
  std::array<double, 2> project(const Vec3& p) const;
  // Column-major OpenGL matrices (gluPerspective / gluLookAt conventions).
  std::array<double, 16> projection_matrix() const;
  std::array<double, 16> view_matrix() const;
  // World-space ray through pixel (x, y): origin eye, unit direction.
  Vec3 ray_direction(double px, double py) const;
  void basis(Vec3& s, Vec3& u, Vec3& f) const;
};

// Screen-space error of drawing `approx` where the surface really is at
// `truth`: the pixel distance between the two projections when both lie in
// front of the near plane; otherwise (a point at or behind the eye) the
// conservative K |truth - approx| / near_clip, which forces full detail there.
double screen_error(const Camera& cam, const Vec3& truth, const Vec3& approx);

}  // namespace wavetank
