// gimbal_demo: OpenGL 3.3 core renderer. Geometry is generated here; every transform is an orient
// matrix or quaternion (camera included), converted to float only when handed to GL.
#include "scene.hpp"

#include <epoxy/gl.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace gimbal_demo {

namespace {

constexpr real pi = orient::pi_v<real>;

const char* const vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_nrm;
uniform mat4 u_mvp;
uniform mat4 u_model;
uniform mat3 u_nmat;
out vec3 v_nrm;
out vec3 v_pos;
void main() {
  v_nrm = u_nmat * a_nrm;
  v_pos = (u_model * vec4(a_pos, 1.0)).xyz;
  gl_Position = u_mvp * vec4(a_pos, 1.0);
}
)";

const char* const fragment_shader = R"(#version 330 core
in vec3 v_nrm;
in vec3 v_pos;
uniform vec3 u_color;
uniform float u_lit;
uniform vec3 u_eye;
uniform vec3 u_light;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_nrm);
  vec3 v = normalize(u_eye - v_pos);
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = max(dot(n, u_light), 0.0);
  float specular = pow(max(dot(n, normalize(u_light + v)), 0.0), 40.0);
  vec3 lit = u_color * (0.28 + 0.72 * diffuse) + vec3(0.22) * specular;
  o_color = vec4(mix(u_color, lit, u_lit), 1.0);
}
)";

using fmat4 = orient::mat4<float>;
using fmat3 = orient::mat3<float>;

fmat4 to_float(const mat4& m) {
  fmat4 r{};
  for (std::size_t i = 0; i < 16; ++i) r.elements[i] = static_cast<float>(m.elements[i]);
  return r;
}

unsigned compile(unsigned type, const char* src, std::string& error) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    error = std::string("shader compile failed: ") + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

vec3 axis_vec(int a) { return {a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0}; }

/// The rotation that maps the local x axis to `a` and local y to `b` (a, b orthogonal unit axes):
/// a torus built in the local xy plane then lies in span(a, b) with its pivots on a.
mat4 basis(const vec3& a, const vec3& b) {
  const vec3 c = orient::cross(a, b);
  mat4 m = mat4::identity();
  for (std::size_t i = 0; i < 3; ++i) {
    m(i, 0) = a[i];
    m(i, 1) = b[i];
    m(i, 2) = c[i];
  }
  return m;
}

mat4 scale(real x, real y, real z) { return orient::scaling(vec3{x, y, z}); }
mat4 move(real x, real y, real z) { return orient::translation(vec3{x, y, z}); }
mat4 move(const vec3& v) { return orient::translation(v); }

}  // namespace

rgb axis_color(int axis) noexcept {
  switch (axis) {
    case 0:
      return {0.92f, 0.20f, 0.18f};
    case 1:
      return {0.20f, 0.80f, 0.24f};
    default:
      return {0.22f, 0.42f, 0.98f};
  }
}

renderer::mesh renderer::upload(const std::vector<vertex>& v) {
  mesh m;
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.vbo);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glEnableVertexAttribArray(0);
  // OpenGL takes a vertex attribute's byte offset disguised as a pointer; there is no other spelling.
  // NOLINTNEXTLINE(performance-no-int-to-ptr)
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(vertex), reinterpret_cast<const void*>(offsetof(vertex, p)));
  glEnableVertexAttribArray(1);
  // NOLINTNEXTLINE(performance-no-int-to-ptr)
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(vertex), reinterpret_cast<const void*>(offsetof(vertex, n)));
  update(m, v);
  glBindVertexArray(0);
  return m;
}

void renderer::update(mesh& m, const std::vector<vertex>& v) {
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(vertex)), v.data(), GL_DYNAMIC_DRAW);
  m.count = static_cast<int>(v.size());
}

void renderer::release(mesh& m) {
  if (m.vbo) glDeleteBuffers(1, &m.vbo);
  if (m.vao) glDeleteVertexArrays(1, &m.vao);
  m = mesh{};
}

bool renderer::init(std::string& error) {
  const unsigned vs = compile(GL_VERTEX_SHADER, vertex_shader, error);
  if (!vs) return false;
  const unsigned fs = compile(GL_FRAGMENT_SHADER, fragment_shader, error);
  if (!fs) return false;
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    error = "shader link failed";
    return false;
  }
  u_mvp_ = glGetUniformLocation(program_, "u_mvp");
  u_model_ = glGetUniformLocation(program_, "u_model");
  u_nmat_ = glGetUniformLocation(program_, "u_nmat");
  u_color_ = glGetUniformLocation(program_, "u_color");
  u_lit_ = glGetUniformLocation(program_, "u_lit");
  u_eye_ = glGetUniformLocation(program_, "u_eye");
  u_light_ = glGetUniformLocation(program_, "u_light");

  auto vtx = [](const vec3& p, const vec3& n) {
    return vertex{{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)},
                  {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)}};
  };
  // Unit sphere (smooth normals).
  {
    std::vector<vertex> v;
    const int stacks = 12, slices = 24;
    auto at = [&](int i, int j) {
      const real th = pi * i / stacks, ph = 2 * pi * j / slices;
      return vec3{std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)};
    };
    for (int i = 0; i < stacks; ++i)
      for (int j = 0; j < slices; ++j) {
        const vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        for (const vec3& p : {a, b, c, a, c, d}) v.push_back(vtx(p, p));
      }
    sphere_ = upload(v);
  }
  // Cube [-1, 1]^3 (flat normals).
  {
    std::vector<vertex> v;
    for (int axis = 0; axis < 3; ++axis)
      for (int sign = -1; sign <= 1; sign += 2) {
        const vec3 n = static_cast<real>(sign) * axis_vec(axis);
        const vec3 u = axis_vec((axis + 1) % 3), w = axis_vec((axis + 2) % 3);
        const vec3 c[4] = {n - u - w, n + u - w, n + u + w, n - u + w};
        for (int k : {0, 1, 2, 0, 2, 3}) v.push_back(vtx(c[k], n));
      }
    box_ = upload(v);
  }
  dynamic_ = upload({});
  return true;
}

void renderer::shutdown() {
  release(sphere_);
  release(box_);
  release(dynamic_);
  for (auto& kv : tori_) release(kv.second);
  tori_.clear();
  if (program_) glDeleteProgram(program_);
  program_ = 0;
}

const renderer::mesh& renderer::torus(real major, real minor) {
  const auto key = std::make_pair(static_cast<int>(std::lround(major * 1000)), static_cast<int>(std::lround(minor * 1000)));
  auto it = tori_.find(key);
  if (it != tori_.end()) return it->second;
  std::vector<vertex> v;
  const int segments = 96, sides = 12;
  auto at = [&](int i, int j, vec3& n) {
    const real u = 2 * pi * i / segments, w = 2 * pi * j / sides;
    const vec3 radial{std::cos(u), std::sin(u), 0};
    n = std::cos(w) * radial + vec3{0, 0, std::sin(w)};
    return major * radial + minor * n;
  };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      vec3 na, nb, nc, nd;
      const vec3 a = at(i, j, na), b = at(i + 1, j, nb), c = at(i + 1, j + 1, nc), d = at(i, j + 1, nd);
      const vec3 p[6] = {a, b, c, a, c, d};
      const vec3 n[6] = {na, nb, nc, na, nc, nd};
      for (int k = 0; k < 6; ++k)
        v.push_back({{static_cast<float>(p[k].x), static_cast<float>(p[k].y), static_cast<float>(p[k].z)},
                     {static_cast<float>(n[k].x), static_cast<float>(n[k].y), static_cast<float>(n[k].z)}});
    }
  return tori_.emplace(key, upload(v)).first->second;
}

void renderer::draw_mesh(const mesh& m, const fmat4& model, const rgb& c, bool lit) {
  const fmat4 mvp = view_proj_ * model;
  const fmat3 nmat = orient::transpose(orient::inverse(orient::upper_left(model)));
  glUniformMatrix4fv(u_mvp_, 1, GL_FALSE, mvp.data());
  glUniformMatrix4fv(u_model_, 1, GL_FALSE, model.data());
  glUniformMatrix3fv(u_nmat_, 1, GL_FALSE, nmat.data());
  glUniform3f(u_color_, c[0], c[1], c[2]);
  glUniform1f(u_lit_, lit ? 1.0f : 0.0f);
  glBindVertexArray(m.vao);
  glDrawArrays(GL_TRIANGLES, 0, m.count);
}

void renderer::draw_tube(const std::vector<vec3>& pts, real radius, const rgb& c) {
  if (pts.size() < 2) return;
  const int sides = 8;
  std::vector<vertex> v;
  v.reserve((pts.size() - 1) * sides * 6);
  // Ring frames by parallel transport along the polyline.
  std::vector<vec3> normal(pts.size()), binormal(pts.size());
  vec3 n_prev{0, 0, 0};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const vec3 a = pts[i == 0 ? 0 : i - 1], b = pts[i + 1 < pts.size() ? i + 1 : i];
    vec3 t = b - a;
    const real len = orient::norm(t);
    t = len > 0 ? t / len : vec3{1, 0, 0};
    vec3 n =
        i == 0 ? orient::cross(t, std::fabs(t.x) < 0.9 ? vec3{1, 0, 0} : vec3{0, 1, 0}) : n_prev - orient::dot(n_prev, t) * t;
    const real nl = orient::norm(n);
    n = nl > 1e-12 ? n / nl : orient::normalize(orient::cross(t, vec3{0, 0, 1}));
    normal[i] = n;
    binormal[i] = orient::cross(t, n);
    n_prev = n;
  }
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    for (int j = 0; j < sides; ++j) {
      const real a0 = 2 * pi * j / sides, a1 = 2 * pi * (j + 1) / sides;
      const vec3 d00 = std::cos(a0) * normal[i] + std::sin(a0) * binormal[i];
      const vec3 d01 = std::cos(a1) * normal[i] + std::sin(a1) * binormal[i];
      const vec3 d10 = std::cos(a0) * normal[i + 1] + std::sin(a0) * binormal[i + 1];
      const vec3 d11 = std::cos(a1) * normal[i + 1] + std::sin(a1) * binormal[i + 1];
      const vec3 p[6] = {pts[i] + radius * d00, pts[i + 1] + radius * d10, pts[i + 1] + radius * d11,
                         pts[i] + radius * d00, pts[i + 1] + radius * d11, pts[i] + radius * d01};
      const vec3 n[6] = {d00, d10, d11, d00, d11, d01};
      for (int k = 0; k < 6; ++k)
        v.push_back({{static_cast<float>(p[k].x), static_cast<float>(p[k].y), static_cast<float>(p[k].z)},
                     {static_cast<float>(n[k].x), static_cast<float>(n[k].y), static_cast<float>(n[k].z)}});
    }
  glBindVertexArray(dynamic_.vao);
  update(dynamic_, v);
  draw_mesh(dynamic_, fmat4::identity(), c, true);
}

void renderer::draw(const scene_input& in) {
  const int w = in.fb_width - in.scene_x > 1 ? in.fb_width - in.scene_x : 1;
  const int h = in.fb_height > 1 ? in.fb_height : 1;
  vp_x_ = in.scene_x;
  vp_w_ = w;
  vp_h_ = h;
  glViewport(0, 0, in.fb_width, in.fb_height);
  glClearColor(0.105f, 0.115f, 0.145f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glViewport(in.scene_x, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);

  // Camera: an orbit about the origin, its orientation an orient quaternion.
  const quat q_cam = axis_angle(vec3{0, 1, 0}, rad(in.cam.yaw_deg)) * axis_angle(vec3{1, 0, 0}, -rad(in.cam.pitch_deg));
  const vec3 eye = rotate(q_cam, vec3{0, 0, in.cam.distance});
  // Looking at the origin with the camera's own up: the view matrix of q_cam at eye.
  const mat4 view = orient::look_at(eye, vec3{0, 0, 0}, rotate(q_cam, vec3{0, 1, 0}));
  const real aspect = static_cast<real>(w) / static_cast<real>(h);
  const mat4 proj = orient::perspective(rad(38), aspect, real(0.1), real(100));  // OpenGL clip space
  view_proj_ = to_float(proj * view);

  glUseProgram(program_);
  const vec3 light = orient::normalize(orient::normalize(eye) + vec3{0.3, 0.9, 0.2});
  glUniform3f(u_eye_, static_cast<float>(eye.x), static_cast<float>(eye.y), static_cast<float>(eye.z));
  glUniform3f(u_light_, static_cast<float>(light.x), static_cast<float>(light.y), static_cast<float>(light.z));

  auto dim = [](const rgb& c, float k) { return rgb{c[0] * k, c[1] * k, c[2] * k}; };

  // World axes, faint, for reference.
  for (int a = 0; a < 3; ++a) draw_tube({vec3{0, 0, 0}, 2.9 * axis_vec(a)}, 0.008, dim(axis_color(a), 0.45f));

  if (in.show_rings) {
    for (std::size_t r = 0; r < 3; ++r) {
      const int ax = in.chain.axis[r];
      const int next = r < 2 ? in.chain.axis[r + 1] : 3 - in.chain.axis[1] - in.chain.axis[2];
      const mat4 frame = to_mat4(in.chain.frame[r]);
      const mat4 place = frame * basis(axis_vec(ax), axis_vec(next));
      const rgb col = dim(axis_color(ax), in.ring_brightness * (r == 2 && in.chain.axis[0] == in.chain.axis[2] ? 0.8f : 1.0f));
      draw_mesh(torus(ring_radius[r], 0.055), to_float(place), col, true);
      // Pivots on the ring's own axis, and the axis itself.
      const vec3 a = rotate(in.chain.frame[r], axis_vec(ax));
      for (real s : {-1.0, 1.0})
        draw_mesh(sphere_, to_float(move(s * (ring_radius[r] + 0.02) * a) * scale(0.085, 0.085, 0.085)), dim(col, 0.6f), true);
      draw_tube({-(ring_radius[r] + 0.35) * a, (ring_radius[r] + 0.35) * a}, 0.014, col);
      if (in.ring_highlight[r]) {
        const rgb yellow{1.0f, 0.86f, 0.15f};
        draw_mesh(torus(ring_radius[r] + 0.085, 0.022), to_float(place), yellow, false);
        draw_mesh(torus(ring_radius[r] - 0.085, 0.022), to_float(place), yellow, false);
      }
    }
  }
  if (in.show_lost_axis) {
    const vec3 a = orient::normalize(in.lost_axis);
    for (int k = -8; k < 8; ++k) {
      const real s0 = 0.3 * k + 0.04, s1 = 0.3 * k + 0.22;
      draw_tube({s0 * a, s1 * a}, 0.02, rgb{1.0f, 0.86f, 0.15f});
    }
  }

  for (const object_draw& o : in.objects) {
    const mat4 r = to_mat4(o.orientation) * scale(o.scale, o.scale, o.scale);
    if (o.needle > 0)
      draw_tube({rotate(o.orientation, vec3{0.9 * o.scale, 0, 0}), rotate(o.orientation, vec3{o.needle, 0, 0})}, 0.012,
                o.needle_color);
    const rgb& b = o.body;
    draw_mesh(sphere_, to_float(r * scale(0.95, 0.15, 0.15)), b, true);  // fuselage (nose +x)
    draw_mesh(sphere_, to_float(r * move(0.18, 0.08, 0) * scale(0.22, 0.08, 0.09)), rgb{0.35f, 0.55f, 0.75f}, true);  // canopy
    draw_mesh(box_, to_float(r * move(0.05, 0, 0) * scale(0.2, 0.018, 0.95)), dim(b, 0.9f), true);       // wings along z
    draw_mesh(box_, to_float(r * move(-0.78, 0, 0) * scale(0.11, 0.014, 0.34)), dim(b, 0.9f), true);     // tail plane
    draw_mesh(box_, to_float(r * move(-0.78, 0.17, 0) * scale(0.12, 0.17, 0.014)), dim(b, 0.8f), true);  // fin (+y up)
    if (o.triad)
      for (int a = 0; a < 3; ++a) {
        const vec3 tip = rotate(o.orientation, 1.25 * axis_vec(a));
        draw_tube({vec3{0, 0, 0}, tip}, 0.02, axis_color(a));
        draw_mesh(sphere_, to_float(move(tip) * scale(0.045, 0.045, 0.045)), axis_color(a), true);
      }
  }
  for (const path_draw& p : in.paths) draw_tube(p.points, 0.018, p.color);
  for (const vec3& m : in.markers)
    draw_mesh(sphere_, to_float(move(m) * scale(0.06, 0.06, 0.06)), rgb{0.95f, 0.95f, 0.95f}, true);
  for (const auto& d : in.dots) draw_mesh(sphere_, to_float(move(d.first) * scale(0.05, 0.05, 0.05)), d.second, true);

  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_DEPTH_TEST);
  glViewport(0, 0, in.fb_width, in.fb_height);
}

bool renderer::project(const vec3& p, float& x, float& y) const {
  const orient::vec4<float> c =
      view_proj_ * orient::vec4<float>{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), 1.0f};
  if (c.w <= 0.0f) return false;
  const float nx = c.x / c.w, ny = c.y / c.w;
  x = static_cast<float>(vp_x_) + (nx * 0.5f + 0.5f) * static_cast<float>(vp_w_);
  y = (1.0f - (ny * 0.5f + 0.5f)) * static_cast<float>(vp_h_);
  return true;
}

}  // namespace gimbal_demo
