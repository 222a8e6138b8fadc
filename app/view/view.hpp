// `wavetank view SCENE`: the scene live in a GLFW window (see view.cpp).
#pragma once
#include <string>
#include <vector>

namespace wavetank {

struct ViewArgs {
  std::string scene;
  std::vector<std::string> set;  // key=value overrides
  int width = 1024, height = 768;
  double tau_px = 1.0;           // adaptive triangulation bound
  bool overlay = true;           // on-screen text: ms per step, frame time, triangles
  // Scripted mode (tests): stop after `frames` frames (0 = run until closed),
  // one model step per frame instead of real time; click at pixel `click`
  // on frame `click_frame`; write the last frame to `screenshot`.
  int frames = 0;
  std::vector<double> click;     // {x, y} pixels, empty = none
  int click_frame = 1;
  std::string screenshot;        // written through io::OutputFile (output rules)
  bool force = false;            // replace an existing screenshot written by wavetank
};
// 0 ok, 2 bad input, 4 no window / GL context (headless without a display).
int cmd_view(const ViewArgs& a);

}  // namespace wavetank
