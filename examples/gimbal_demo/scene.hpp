// gimbal_demo: the OpenGL 3.3 core renderer (rings, object, paths), lit and depth-tested.
// It receives orientations as orient quaternions and does no Euler math of its own.
#pragma once

#include "orientation.hpp"

#include <array>
#include <map>
#include <utility>
#include <vector>

namespace gimbal_demo {

using rgb = std::array<float, 3>;

struct camera {
  real yaw_deg = 35;
  real pitch_deg = 22;
  real distance = 7.2;
};

struct object_draw {
  quat orientation;
  rgb body;
  bool triad = false;  // draw the body axes (x, y, z) through the object
  real scale = 1.0;
  real needle = 0;  // > 0: a thin line along the nose (+x) out to this distance
  rgb needle_color{1, 1, 1};
};

struct path_draw {
  std::vector<vec3> points;
  rgb color;
};

struct scene_input {
  int fb_width = 0, fb_height = 0;  // framebuffer size in pixels
  int scene_x = 0;                  // the scene uses the framebuffer from this column to the right
  camera cam;
  bool show_rings = true;
  float ring_brightness = 1.0f;
  gimbal_chain chain;
  std::array<bool, 3> ring_highlight{};  // rings drawn with a yellow outline (the coplanar pair)
  bool show_lost_axis = false;
  vec3 lost_axis{1, 0, 0};  // world direction drawn as a dashed yellow axis at lock
  std::vector<object_draw> objects;
  std::vector<path_draw> paths;
  std::vector<vec3> markers;               // small white spheres (interpolation keys)
  std::vector<std::pair<vec3, rgb>> dots;  // small coloured spheres (current nose positions)
};

/// Ring radii, outermost first, and the colour of an axis (x red, y green, z blue).
constexpr std::array<real, 3> ring_radius{2.0, 1.68, 1.36};
rgb axis_color(int axis) noexcept;

class renderer {
 public:
  /// Compiles the shaders and builds the meshes; false (with `error`) when the GL context refuses.
  bool init(std::string& error);
  void shutdown();
  void draw(const scene_input& in);
  /// Window-pixel position of a world point after the last draw(); false when behind the camera.
  bool project(const vec3& p, float& x, float& y) const;

 private:
  struct mesh {
    unsigned vao = 0, vbo = 0;
    int count = 0;
  };
  struct vertex {
    float p[3];
    float n[3];
  };
  static mesh upload(const std::vector<vertex>& v);
  static void update(mesh& m, const std::vector<vertex>& v);
  static void release(mesh& m);
  const mesh& torus(real major, real minor);
  void draw_mesh(const mesh& m, const orient::mat4<float>& model, const rgb& c, bool lit);
  void draw_tube(const std::vector<vec3>& pts, real radius, const rgb& c);

  unsigned program_ = 0;
  int u_mvp_ = -1, u_model_ = -1, u_nmat_ = -1, u_color_ = -1, u_lit_ = -1, u_eye_ = -1, u_light_ = -1;
  mesh sphere_, box_, cylinder_, dynamic_;
  std::map<std::pair<int, int>, mesh> tori_;
  orient::mat4<float> view_proj_{};
  int vp_x_ = 0, vp_w_ = 1, vp_h_ = 1;
};

}  // namespace gimbal_demo
