// On-screen text for the live viewer: a built-in 5x7 bitmap font drawn as GL
// quads in window coordinates (no font library, works on any GL 1.x/2.x
// context, Mesa included). Lower case is shown as upper case.
#pragma once
#include <string>
#include <vector>

namespace wavetank {

// Draws `lines` bottom-left in a w x h framebuffer, `scale` pixels per font
// pixel, on a translucent panel. Restores the GL state it changes.
void draw_overlay(const std::vector<std::string>& lines, int w, int h, int scale = 2);

}  // namespace wavetank
