// gimbal_demo: three nested gimbal rings and an aircraft driven by Euler angles, showing gimbal lock,
// and an interpolation mode comparing Euler-angle lerp, slerp and orient's spline.
// All rotation math goes through orientation.hpp (orient); this file is window, panel and input.
#include "cli.hpp"
#include "orientation.hpp"
#include "scene.hpp"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace gd = gimbal_demo;

namespace {

std::string g_glfw_error;
void on_glfw_error(int code, const char* description) {
  g_glfw_error = "GLFW error " + std::to_string(code) + ": " + (description ? description : "?");
}

constexpr int max_keys = 6;
constexpr double nose_radius = 1.75;  // interpolation mode: the traced point on the nose's line
const gd::rgb method_color[gd::method_count] = {{1.0f, 0.55f, 0.10f}, {0.10f, 0.90f, 0.95f}, {0.95f, 0.25f, 0.90f}};

struct app {
  gd::options opt;
  gd::convention conv;
  gd::angles_deg angles{};
  gd::demo_mode mode = gd::demo_mode::gimbal;
  gd::camera cam;
  bool quit = false;
  bool deterministic = false;  // fixed time step (--frames / --script)

  // interpolation
  std::vector<gd::angles_deg> keys{{-40, 10, -20}, {100, 55, 60}, {170, -35, 150}};
  double anim_t = 0;  // in key units, 0 .. keys-1
  int anim_dir = 1;
  bool playing = true;
  double speed = 0.4;  // key intervals per second
  bool show_method[gd::method_count] = {true, true, true};
  bool interp_rings = false;  // interpolation mode: also show the gimbal driven by the Euler lerp

  // continuity-preserving extraction keeps its previous result
  gd::angles_deg previous_extraction{};
  gd::convention previous_conv;
  bool have_previous = false;

  // derived each frame
  gd::quat q = gd::quat::identity();
  gd::gimbal_chain chain;
  gd::lock_state lock;
  gd::extraction ex;
};

void round_angles(gd::angles_deg& a) {
  for (double& v : a) v = std::round(v * 1000) / 1000;
}

void step_angle(app& s, std::size_t i, double delta) {
  s.angles[i] = gd::wrap_deg(s.angles[i] + delta);
  if (s.angles[i] == -180.0) s.angles[i] = 180.0;
  round_angles(s.angles);
}

void cycle_order(app& s, int dir) {
  const auto& seq = gd::sequences();
  int idx = 0;
  for (int i = 0; i < 12; ++i)
    if (seq[static_cast<std::size_t>(i)] == s.conv.axes) idx = i;
  idx = (idx + dir + 12) % 12;
  s.conv.axes = seq[static_cast<std::size_t>(idx)];
}

void set_lock(app& s, int which) { s.angles[1] = gd::lock_angle_deg(s.conv, which); }

/// The keyboard shortcuts (also used by the script's "key" command). Returns false for an unknown key.
bool apply_key(app& s, int key, int mods) {
  const double step = (mods & GLFW_MOD_SHIFT) ? 1.0 : 5.0;
  switch (key) {
    case GLFW_KEY_Q:
      step_angle(s, 0, step);
      break;
    case GLFW_KEY_A:
      step_angle(s, 0, -step);
      break;
    case GLFW_KEY_W:
      step_angle(s, 1, step);
      break;
    case GLFW_KEY_S:
      step_angle(s, 1, -step);
      break;
    case GLFW_KEY_E:
      step_angle(s, 2, step);
      break;
    case GLFW_KEY_D:
      step_angle(s, 2, -step);
      break;
    case GLFW_KEY_O:
      cycle_order(s, (mods & GLFW_MOD_SHIFT) ? -1 : 1);
      break;
    case GLFW_KEY_F:
      s.conv.intrinsic = !s.conv.intrinsic;
      break;
    case GLFW_KEY_L:
      set_lock(s, (mods & GLFW_MOD_SHIFT) ? 1 : 0);
      break;
    case GLFW_KEY_R:
      s.angles = {0, 0, 0};
      break;
    case GLFW_KEY_M:
      s.mode = s.mode == gd::demo_mode::gimbal ? gd::demo_mode::interpolate : gd::demo_mode::gimbal;
      break;
    case GLFW_KEY_SPACE:
      s.playing = !s.playing;
      break;
    case GLFW_KEY_C:
      s.cam = gd::camera{};
      break;
    case GLFW_KEY_ESCAPE:
      s.quit = true;
      break;
    default:
      return false;
  }
  return true;
}

bool key_from_name(const std::string& name, int& key, int& mods) {
  std::string n = name;
  mods = 0;
  if (n.rfind("shift+", 0) == 0) {
    mods = GLFW_MOD_SHIFT;
    n = n.substr(6);
  }
  if (n.size() == 1 && n[0] >= 'a' && n[0] <= 'z')
    key = GLFW_KEY_A + (n[0] - 'a');
  else if (n == "escape")
    key = GLFW_KEY_ESCAPE;
  else if (n == "space")
    key = GLFW_KEY_SPACE;
  else
    return false;
  return true;
}

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
  if (auto* s = static_cast<app*>(glfwGetWindowUserPointer(w))) apply_key(*s, key, mods);
}

void update_derived(app& s) {
  s.q = gd::from_angles(s.angles, s.conv);
  s.chain = gd::make_chain(s.angles, s.conv);
  s.lock = gd::lock_of(s.angles, s.conv);
  if (!s.have_previous || s.previous_conv != s.conv) {
    s.previous_extraction = s.angles;
    s.previous_conv = s.conv;
    s.have_previous = true;
  }
  s.ex = gd::extract(s.q, s.conv, s.previous_extraction);
  if (s.ex.available) s.previous_extraction = s.ex.continuous;
}

char axis_letter(int a, bool upper = true) { return static_cast<char>((upper ? 'X' : 'x') + a); }

std::string formula(const gd::convention& c) {
  // intrinsic ABC: R = R_A(a0) R_B(a1) R_C(a2); extrinsic abc: R = R_c(a2) R_b(a1) R_a(a0)
  std::string s = "R = ";
  for (int k = 0; k < 3; ++k) {
    const int i = c.intrinsic ? k : 2 - k;
    s += "R";
    s += axis_letter(c.axes[static_cast<std::size_t>(i)], false);
    s += "(a" + std::to_string(i) + ")";
    if (k < 2) s += " ";
  }
  return s;
}

const char* ring_word(int r) { return r == 0 ? "outer" : (r == 1 ? "middle" : "inner"); }

void interpolation_panel(app& s, float width) {
  ImGui::Separator();
  ImGui::Text("%zu keys, angles in %s", s.keys.size(), gd::name_of(s.conv).c_str());
  for (int k = 0; k < gd::method_count; ++k) {
    const gd::rgb& c = method_color[k];
    const gd::method mk = static_cast<gd::method>(k);
    ImGui::ColorButton(gd::method_name(mk), ImVec4(c[0], c[1], c[2], 1.0f), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine();
    if (gd::method_available(mk)) {
      ImGui::Checkbox(gd::method_name(mk), &s.show_method[k]);
    } else {
      ImGui::TextDisabled("%s: not in this build of orient", gd::method_name(mk));
    }
  }
  float t = static_cast<float>(s.anim_t);
  ImGui::SetNextItemWidth(width * 0.55f);
  if (ImGui::SliderFloat("time (keys)", &t, 0.0f, static_cast<float>(s.keys.size() - 1), "%.2f"))
    s.anim_t = static_cast<double>(t);
  ImGui::Checkbox("gimbal rings (Euler lerp)", &s.interp_rings);
  ImGui::Checkbox("play", &s.playing);
  ImGui::SameLine();
  float sp = static_cast<float>(s.speed);
  ImGui::SetNextItemWidth(width * 0.3f);
  if (ImGui::SliderFloat("speed", &sp, 0.05f, 2.0f, "%.2f")) s.speed = static_cast<double>(sp);
  for (std::size_t k = 0; k < s.keys.size(); ++k) {
    float v[3] = {static_cast<float>(s.keys[k][0]), static_cast<float>(s.keys[k][1]), static_cast<float>(s.keys[k][2])};
    char label[32];
    std::snprintf(label, sizeof label, "key %zu", k);
    ImGui::SetNextItemWidth(width * 0.55f);
    if (ImGui::DragFloat3(label, v, 0.5f, -360.0f, 360.0f, "%.1f"))
      s.keys[k] = {static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])};
    ImGui::SameLine();
    ImGui::PushID(static_cast<int>(k));
    if (ImGui::SmallButton("= sliders")) s.keys[k] = s.angles;
    ImGui::PopID();
  }
  if (s.keys.size() < max_keys && ImGui::Button("add key (from sliders)")) s.keys.push_back(s.angles);
  if (s.keys.size() > 2) {
    ImGui::SameLine();
    if (ImGui::Button("remove last key")) s.keys.pop_back();
  }
  if (s.anim_t > static_cast<double>(s.keys.size() - 1)) s.anim_t = static_cast<double>(s.keys.size() - 1);
  ImGui::TextWrapped(
      "Nose paths: the Euler-angle lerp (orange) wanders off the great circles that slerp (cyan) "
      "follows at constant speed; orient's bezier_spline (magenta) passes smoothly through all keys.");
}

void panel(app& s, float width, float height, double frame_ms) {
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
  ImGui::Begin("orient gimbal demo", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);

  int mode = s.mode == gd::demo_mode::gimbal ? 0 : 1;
  ImGui::RadioButton("Gimbal", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Interpolate", &mode, 1);
  s.mode = mode == 0 ? gd::demo_mode::gimbal : gd::demo_mode::interpolate;

  // Convention.
  const auto& seq = gd::sequences();
  int current = 0;
  std::string names[12];
  const char* items[12];
  for (std::size_t i = 0; i < 12; ++i) {
    gd::convention c{seq[i], s.conv.intrinsic};
    names[i] = gd::name_of(c) + (c.proper() ? "  (proper Euler)" : "  (Tait-Bryan)");
    items[i] = names[i].c_str();
    if (seq[i] == s.conv.axes) current = static_cast<int>(i);
  }
  ImGui::SetNextItemWidth(width * 0.5f);
  if (ImGui::Combo("axis sequence", &current, items, 12)) s.conv.axes = seq[static_cast<std::size_t>(current)];
  int frame = s.conv.intrinsic ? 0 : 1;
  ImGui::RadioButton("intrinsic (moving axes)", &frame, 0);
  ImGui::SameLine();
  ImGui::RadioButton("extrinsic", &frame, 1);
  s.conv.intrinsic = frame == 0;
  ImGui::Text("order %s:  %s", gd::name_of(s.conv).c_str(), formula(s.conv).c_str());
  if (s.mode == gd::demo_mode::interpolate) interpolation_panel(s, width);

  // Angles.
  ImGui::Separator();
  for (std::size_t i = 0; i < 3; ++i) {
    float v = static_cast<float>(s.angles[i]);
    char label[48];
    std::snprintf(label, sizeof label, "a%zu  about %c (deg)", i, axis_letter(s.conv.axes[i], s.conv.intrinsic));
    ImGui::SetNextItemWidth(width * 0.55f);
    if (ImGui::SliderFloat(label, &v, -180.0f, 180.0f, "%.1f")) {
      s.angles[i] = static_cast<double>(v);
      round_angles(s.angles);
    }
  }
  char b0[32], b1[32];
  std::snprintf(b0, sizeof b0, "lock (a1=%g)", gd::lock_angle_deg(s.conv, 0));
  std::snprintf(b1, sizeof b1, "lock (a1=%g)", gd::lock_angle_deg(s.conv, 1));
  if (ImGui::Button(b0)) set_lock(s, 0);
  ImGui::SameLine();
  if (ImGui::Button(b1)) set_lock(s, 1);
  ImGui::SameLine();
  if (ImGui::Button("zero")) s.angles = {0, 0, 0};
  update_derived(s);

  // Gimbal lock.
  ImGui::Separator();
  if (s.lock.locked) {
    const int outer = s.chain.axis[0], inner = s.chain.axis[2];
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.15f, 1.0f), "GIMBAL LOCK  (a1 = %g)", s.angles[1]);
    ImGui::TextWrapped(
        "The %s ring (%c) and the %s ring (%c) are coplanar (highlighted): the inner axis %c now "
        "lies on the outer axis %c, so a%d and a%d turn the object about the same line. "
        "Lost: rotation about the dashed yellow axis. to_euler folds the motion into a0 and "
        "returns a%d = 0.",
        ring_word(s.lock.coplanar_rings[0]), axis_letter(s.chain.axis[static_cast<std::size_t>(s.lock.coplanar_rings[0])]),
        ring_word(s.lock.coplanar_rings[1]), axis_letter(s.chain.axis[static_cast<std::size_t>(s.lock.coplanar_rings[1])]),
        axis_letter(inner), axis_letter(outer), s.chain.angle_index[0], s.chain.angle_index[2], s.lock.lost_angle);
  } else {
    ImGui::TextDisabled("no gimbal lock (lock at a1 = %g or %g)", gd::lock_angle_deg(s.conv, 0), gd::lock_angle_deg(s.conv, 1));
  }

  // Readouts (lines kept under ~44 characters so that the 345 px panel of a 960 px window fits them).
  ImGui::Separator();
  ImGui::Text("q = %+.4f %+.4fi %+.4fj %+.4fk", s.q.w, s.q.x, s.q.y, s.q.z);
  const gd::mat3 m = gd::to_mat3(s.q);
  for (std::size_t r = 0; r < 3; ++r)
    ImGui::Text("%s [ %+.4f  %+.4f  %+.4f ]", r == 1 ? "R =" : "   ", m(r, 0), m(r, 1), m(r, 2));
  if (s.ex.available) {
    ImGui::Text("to_euler       a0       a1       a2");
    ImGui::Text("canonical %8.3f %8.3f %8.3f", s.ex.canonical[0], s.ex.canonical[1], s.ex.canonical[2]);
    ImGui::Text("previous  %8.3f %8.3f %8.3f", s.ex.continuous[0], s.ex.continuous[1], s.ex.continuous[2]);
    ImGui::TextDisabled("canonical: a0,a2 in [-180,180], a1 in %s", s.conv.proper() ? "[0,180]" : "[-90,90]");
    ImGui::TextDisabled("previous: to_euler(q, order, last frame's)");
    ImGui::Text("to_euler_decomposition: lock %s (tolerance 1e-9 rad)", s.ex.gimbal_lock ? "YES" : "no");
    ImGui::Text("  at default tolerance (2 eps): %s", s.ex.lock_at_default_tolerance ? "yes" : "no");
    ImGui::Text("  distance from lock %.3g deg", s.ex.lock_distance_deg);
    ImGui::Text("  determined: a0 %c a2 = %.3f", s.ex.coupling > 0 ? '+' : '-', s.ex.coupled_deg);
    if (s.ex.gimbal_lock)
      ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.15f, 1.0f), "  lost: a0 %c a2 (returned a%d = 0)", s.ex.coupling > 0 ? '-' : '+',
                         s.ex.lost_angle);
  } else {
    ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.4f, 1.0f), "to_euler: n/a");
  }
  if (!s.ex.note.empty()) ImGui::TextWrapped("%s", s.ex.note.c_str());

  ImGui::Separator();
  if (ImGui::CollapsingHeader("keyboard shortcuts")) {
    ImGui::TextWrapped(
        "Q/A  W/S  E/D: a0, a1, a2 +/- 5 deg (with Shift: 1 deg)\n"
        "L / Shift+L: middle angle to its lock value\nR: zero angles   O / Shift+O: next / previous "
        "sequence   F: intrinsic <-> extrinsic\nM: gimbal <-> interpolate   Space: play/pause   "
        "C: reset camera   Esc: quit\nMouse: drag to orbit, wheel to zoom");
  }
  ImGui::TextDisabled("frame %.1f ms", frame_ms);
  ImGui::End();
}

/// What the scene shows in the current mode.
gd::scene_input build_scene(app& s, int fb_w, int fb_h, int scene_x) {
  gd::scene_input in;
  in.fb_width = fb_w;
  in.fb_height = fb_h;
  in.scene_x = scene_x;
  in.cam = s.cam;
  if (s.mode == gd::demo_mode::gimbal) {
    in.chain = s.chain;
    in.show_rings = true;
    if (s.lock.locked) {
      in.ring_highlight[static_cast<std::size_t>(s.lock.coplanar_rings[0])] = true;
      in.ring_highlight[static_cast<std::size_t>(s.lock.coplanar_rings[1])] = true;
      // The lost direction: perpendicular to both remaining rotation axes (outer and middle).
      const gd::vec3 outer = gd::rotate(
          s.chain.frame[0],
          gd::vec3{s.chain.axis[0] == 0 ? 1.0 : 0.0, s.chain.axis[0] == 1 ? 1.0 : 0.0, s.chain.axis[0] == 2 ? 1.0 : 0.0});
      const gd::vec3 middle = gd::rotate(
          s.chain.frame[1],
          gd::vec3{s.chain.axis[1] == 0 ? 1.0 : 0.0, s.chain.axis[1] == 1 ? 1.0 : 0.0, s.chain.axis[1] == 2 ? 1.0 : 0.0});
      in.lost_axis = orient::cross(outer, middle);
      in.show_lost_axis = true;
    }
    in.objects.push_back({s.q, gd::rgb{0.86f, 0.86f, 0.82f}, true});
    return in;
  }
  // Interpolation: the rings follow the Euler-lerp angles (dimmed); the three methods side by side
  // on one sphere, their nose paths traced over the whole key range.
  const gd::interpolator interp(gd::key_set{s.conv, s.keys});
  const double last = static_cast<double>(s.keys.size() - 1);
  const double t = std::min(std::max(s.anim_t, 0.0), last);
  {
    const std::size_t i = std::min(static_cast<std::size_t>(std::floor(t)), s.keys.size() - 2);
    const double u = t - static_cast<double>(i);
    gd::angles_deg a{};
    for (std::size_t k = 0; k < 3; ++k) a[k] = (1 - u) * s.keys[i][k] + u * s.keys[i + 1][k];
    in.chain = gd::make_chain(a, s.conv);
  }
  in.show_rings = s.interp_rings;
  in.ring_brightness = 0.45f;
  const gd::vec3 nose{nose_radius, 0, 0};
  for (int k = 0; k < gd::method_count; ++k) {
    const gd::method mk = static_cast<gd::method>(k);
    if (!gd::method_available(mk) || !s.show_method[k]) continue;
    gd::path_draw p;
    p.color = method_color[k];
    const int samples = 60 * static_cast<int>(s.keys.size() - 1);
    for (int j = 0; j <= samples; ++j) p.points.push_back(gd::rotate(interp.at(mk, last * j / samples), nose));
    in.paths.push_back(p);
    const gd::quat q = interp.at(mk, t);
    gd::object_draw o{
        q, gd::rgb{0.3f + 0.6f * method_color[k][0], 0.3f + 0.6f * method_color[k][1], 0.3f + 0.6f * method_color[k][2]}, false};
    o.scale = 0.6;
    o.needle = nose_radius;
    o.needle_color = method_color[k];
    in.objects.push_back(o);
    in.dots.push_back({gd::rotate(q, nose), method_color[k]});
  }
  for (const auto& key : s.keys) in.markers.push_back(gd::rotate(gd::from_angles(key, s.conv), nose));
  return in;
}

void labels(const gd::renderer& r, const app& s, const gd::scene_input& in, float scale_x, float scale_y) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  auto put = [&](const gd::vec3& p, ImU32 col, const char* text, float dy = 0) {
    float x = 0, y = 0;
    if (r.project(p, x, y)) dl->AddText(ImVec2(x / scale_x + 9, y / scale_y - 8 + dy), col, text);
  };
  auto col = [](const gd::rgb& c) {
    return IM_COL32(static_cast<int>(c[0] * 255), static_cast<int>(c[1] * 255), static_cast<int>(c[2] * 255), 255);
  };
  if (s.mode == gd::demo_mode::gimbal) {
    const char* body[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
      put(gd::rotate(s.q, gd::vec3{a == 0 ? 1.33 : 0.0, a == 1 ? 1.33 : 0.0, a == 2 ? 1.33 : 0.0}), col(gd::axis_color(a)),
          body[a]);
    for (std::size_t ring = 0; ring < 3; ++ring) {
      const int ax = s.chain.axis[ring];
      const gd::vec3 a = gd::rotate(s.chain.frame[ring], gd::vec3{ax == 0 ? 1.0 : 0.0, ax == 1 ? 1.0 : 0.0, ax == 2 ? 1.0 : 0.0});
      char text[32];
      std::snprintf(text, sizeof text, "%c  a%d", axis_letter(ax), s.chain.angle_index[ring]);
      put((gd::ring_radius[ring] + 0.4) * a, col(gd::axis_color(ax)), text);
    }
  } else {
    for (std::size_t k = 0; k < s.keys.size(); ++k) {
      char text[32];
      std::snprintf(text, sizeof text, "key %zu", k);
      put(gd::rotate(gd::from_angles(s.keys[k], s.conv), gd::vec3{nose_radius + 0.05, 0, 0}), IM_COL32(240, 240, 240, 255), text);
    }
    // Name the moving nose points; stacked (by method) so that nearby points stay readable.
    for (const auto& d : in.dots)
      for (int k = 0; k < gd::method_count; ++k)
        if (d.second == method_color[k])
          put(d.first, col(d.second), gd::method_name(static_cast<gd::method>(k)), 15.0f * static_cast<float>(k - 1));
  }
}

bool write_screenshot(const std::string& path, int w, int h, std::string& error) {
  std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  const std::size_t row = static_cast<std::size_t>(w) * 3;
  for (std::size_t y = 0; y < static_cast<std::size_t>(h) / 2; ++y)
    std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(y * row),
                     pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     pixels.begin() + static_cast<std::ptrdiff_t>((static_cast<std::size_t>(h) - 1 - y) * row));
  if (!stbi_write_png(path.c_str(), w, h, 3, pixels.data(), w * 3)) {
    error = "cannot write screenshot '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  app s;
  std::string error;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::printf(
          "%s\nKeys: Q/A W/S E/D angles +-5 (Shift: 1), L lock, R zero, O order, F frame, M mode, Space play, "
          "C camera, Esc quit. See docs/demo.md.\n",
          gd::usage());
      return 0;
    }
  if (!gd::parse_options(argc, argv, s.opt, error)) {
    std::fprintf(stderr, "gimbal_demo: %s\n", error.c_str());
    return 2;
  }
  std::vector<gd::command> script;
  if (!s.opt.script.empty() && !gd::load_script(s.opt.script, script, error)) {
    std::fprintf(stderr, "gimbal_demo: %s\n", error.c_str());
    return 2;
  }
  s.conv = s.opt.conv;
  s.angles = s.opt.angles;
  round_angles(s.angles);
  s.mode = s.opt.mode;
  s.deterministic = s.opt.frames > 0 || !s.opt.script.empty();

  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    std::fprintf(stderr, "gimbal_demo: cannot open a window (no usable display; set DISPLAY or run under xvfb-run): %s\n",
                 g_glfw_error.c_str());
    return 3;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  // The title gets its final form after the first frame is on screen, so that tools driving the
  // window (xdotool search --name '^orient gimbal demo$') know when input will be handled.
  GLFWwindow* window = glfwCreateWindow(s.opt.width, s.opt.height, "orient gimbal demo (starting)", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "gimbal_demo: cannot create an OpenGL 3.3 core window: %s\n", g_glfw_error.c_str());
    glfwTerminate();
    return 3;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(s.deterministic ? 0 : 1);
  glfwSetWindowUserPointer(window, &s);
  glfwSetKeyCallback(window, on_key);  // before ImGui's backend, which chains to it

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini written next to the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  gd::renderer renderer;
  if (!renderer.init(error)) {
    std::fprintf(stderr, "gimbal_demo: %s\n", error.c_str());
    return 3;
  }

  int rc = 0;
  std::size_t pc = 0;     // next script command
  int wait_frames = 0;    // script "frames N"
  std::string shot_path;  // script "shot FILE" pending for this frame
  long frame_index = 0;
  std::vector<double> frame_ms;
  double last_ms = 0;
  auto t_prev = std::chrono::steady_clock::now();

  while (true) {
    const auto t_start = std::chrono::steady_clock::now();
    glfwPollEvents();
    if (glfwWindowShouldClose(window)) s.quit = true;

    // Script: run commands until one needs a rendered frame.
    while (wait_frames == 0 && shot_path.empty() && pc < script.size() && !s.quit) {
      const gd::command& c = script[pc++];
      const auto& a = c.args;
      if (c.verb == "order")
        gd::parse_convention(a[0], s.conv, error);
      else if (c.verb == "angles") {
        gd::parse_angles(a[0], s.angles);
        round_angles(s.angles);
      } else if (c.verb == "angle") {
        double v = 0;
        gd::parse_number(a[1], v);
        s.angles[static_cast<std::size_t>(a[0][0] - '0')] = v;
        round_angles(s.angles);
      } else if (c.verb == "mode")
        gd::parse_mode(a[0], s.mode);
      else if (c.verb == "time") {
        gd::parse_number(a[0], s.anim_t);
        s.playing = false;
      } else if (c.verb == "play")
        s.playing = true;
      else if (c.verb == "pause")
        s.playing = false;
      else if (c.verb == "camera") {
        gd::parse_number(a[0], s.cam.yaw_deg);
        gd::parse_number(a[1], s.cam.pitch_deg);
        gd::parse_number(a[2], s.cam.distance);
      } else if (c.verb == "frames")
        wait_frames = std::stoi(a[0]);
      else if (c.verb == "shot")
        shot_path = a[0];
      else if (c.verb == "quit")
        s.quit = true;
      else if (c.verb == "key") {
        int key = 0, mods = 0;
        if (!key_from_name(a[0], key, mods) || !apply_key(s, key, mods)) {
          std::fprintf(stderr, "gimbal_demo: %s:%d: unknown key '%s'\n", s.opt.script.c_str(), c.line, a[0].c_str());
          rc = 2;
          s.quit = true;
        }
      }
    }
    const bool last_frame = s.quit || (s.opt.frames > 0 && frame_index + 1 >= s.opt.frames);

    // Animation time.
    const auto now = std::chrono::steady_clock::now();
    const double dt = s.deterministic ? 1.0 / 60.0 : std::min(std::chrono::duration<double>(now - t_prev).count(), 0.1);
    t_prev = now;
    if (s.mode == gd::demo_mode::interpolate && s.playing && s.keys.size() > 1) {
      const double end = static_cast<double>(s.keys.size() - 1);
      s.anim_t += s.anim_dir * s.speed * dt;
      if (s.anim_t >= end) {
        s.anim_t = end;
        s.anim_dir = -1;
      }
      if (s.anim_t <= 0) {
        s.anim_t = 0;
        s.anim_dir = 1;
      }
    }

    int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    glfwGetWindowSize(window, &win_w, &win_h);
    const float sx = win_w > 0 ? static_cast<float>(fb_w) / static_cast<float>(win_w) : 1.0f;
    const float sy = win_h > 0 ? static_cast<float>(fb_h) / static_cast<float>(win_h) : 1.0f;

    const float panel_w = std::min(430.0f, std::max(260.0f, static_cast<float>(win_w) * 0.36f));
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureMouse) {
      if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        s.cam.yaw_deg -= 0.35 * static_cast<double>(io.MouseDelta.x);
        s.cam.pitch_deg = std::min(89.0, std::max(-89.0, s.cam.pitch_deg + 0.35 * static_cast<double>(io.MouseDelta.y)));
      }
      if (io.MouseWheel != 0.0f)
        s.cam.distance = std::min(30.0, std::max(3.0, s.cam.distance * std::pow(0.9, static_cast<double>(io.MouseWheel))));
    }
    panel(s, panel_w, static_cast<float>(win_h), last_ms);

    gd::scene_input in = build_scene(s, fb_w, fb_h, static_cast<int>(panel_w * sx));
    renderer.draw(in);
    labels(renderer, s, in, sx, sy);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (!shot_path.empty()) {
      if (!write_screenshot(shot_path, fb_w, fb_h, error)) {
        std::fprintf(stderr, "gimbal_demo: %s\n", error.c_str());
        rc = 1;
      }
      shot_path.clear();
    }
    if (last_frame && !s.opt.screenshot.empty() && !write_screenshot(s.opt.screenshot, fb_w, fb_h, error)) {
      std::fprintf(stderr, "gimbal_demo: %s\n", error.c_str());
      rc = 1;
    }
    glfwSwapBuffers(window);
    if (frame_index == 0) glfwSetWindowTitle(window, "orient gimbal demo");
    if (wait_frames > 0) --wait_frames;
    ++frame_index;
    last_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
    frame_ms.push_back(last_ms);
    if (last_frame) break;
  }

  update_derived(s);  // the state of the final angles, whatever the last frame's panel saw
  std::printf("state order=%s angles=%s,%s,%s gimbal_lock=%d mode=%s\n", gd::name_of(s.conv).c_str(),
              gd::format_angle(s.angles[0]).c_str(), gd::format_angle(s.angles[1]).c_str(), gd::format_angle(s.angles[2]).c_str(),
              s.lock.locked ? 1 : 0, gd::mode_name(s.mode));
  std::fflush(stdout);
  if (s.opt.timing && !frame_ms.empty()) {
    // The first frames pay for shader compilation and font upload: report them apart.
    const std::size_t skip = std::min<std::size_t>(frame_ms.size() - 1, 3);
    std::vector<double> steady(frame_ms.begin() + static_cast<std::ptrdiff_t>(skip), frame_ms.end());
    std::sort(steady.begin(), steady.end());
    double sum = 0;
    for (double v : steady) sum += v;
    std::fprintf(stderr, "gimbal_demo: timing size=%dx%d frames=%zu first_ms=%.1f mean_ms=%.2f median_ms=%.2f max_ms=%.2f\n",
                 s.opt.width, s.opt.height, frame_ms.size(), frame_ms[0], sum / static_cast<double>(steady.size()),
                 steady[steady.size() / 2], steady.back());
  }

  renderer.shutdown();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return rc;
}
