// Overlay (overlay.hpp) through Dear ImGui's GLFW and OpenGL 2 backends.
#include "app/view/overlay.hpp"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>

#include <stdexcept>

namespace wavetank {

Overlay::Overlay(GLFWwindow* win) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  // The default font (ProggyClean) without horizontal oversampling and
  // snapped to pixels: crisp text at its native 13 px, as a bitmap font.
  ImFontConfig font;
  font.OversampleH = 1;
  font.PixelSnapH = true;
  io.Fonts->AddFontDefault(&font);
  if (!ImGui_ImplGlfw_InitForOpenGL(win, /*install_callbacks=*/false) || !ImGui_ImplOpenGL2_Init()) {
    ImGui::DestroyContext();
    throw std::runtime_error("Dear ImGui: cannot initialise the GLFW / OpenGL 2 backends");
  }
}

Overlay::~Overlay() {
  ImGui_ImplOpenGL2_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void Overlay::draw(const OverlayInfo& s, int w, int h) {
  (void)w;
  ImGui_ImplOpenGL2_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  // bottom-left, sized to its text: the top-left corner stays background
  // (the viewer's screenshot test reads it)
  ImGui::SetNextWindowPos(ImVec2(4.f, static_cast<float>(h) - 4.f), ImGuiCond_Always, ImVec2(0.f, 1.f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;
  if (ImGui::Begin("wavetank", nullptr, flags)) {
    ImGui::Text("t %.3f   dt %.4g   %s", s.t, s.dt, s.integrator.c_str());
    ImGui::Text("step %.3f ms   frame %.1f ms (%.0f fps)", s.step_ms, s.frame_ms,
                s.frame_ms > 0 ? 1e3 / s.frame_ms : 0.0);
    ImGui::Text("%zu triangles   %s   tau %.2g px", s.triangles, s.adaptive ? "adaptive" : "full", s.tau_px);
    ImGui::Text("boundary %s", s.boundary.c_str());
    if (!s.status.empty()) ImGui::TextColored(ImVec4(1.f, 0.45f, 0.35f, 1.f), "STOPPED: %s", s.status.c_str());
    else ImGui::TextUnformatted(s.paused ? "paused" : "running");
  }
  ImGui::End();
  ImGui::Render();
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace wavetank
