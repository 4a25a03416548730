// gimbal_demo: the one place where the demo does rotation math. Everything here goes through orient;
// the rest of the demo (window, renderer, panel) only sees these functions, in degrees where a user
// types numbers and in radians/quaternions otherwise.
#pragma once

#include <orient/orient.hpp>

#include <array>
#include <string>
#include <vector>

namespace gimbal_demo {

using real = double;
using quat = orient::quat<real>;
using vec3 = orient::vec3<real>;
using mat3 = orient::mat3<real>;
using mat4 = orient::mat4<real>;

/// Three angles in degrees, in the order of the convention's axis sequence (angle i belongs to axis i).
using angles_deg = std::array<real, 3>;

/// An Euler convention: axis sequence (0 = x, 1 = y, 2 = z) and frame. Named as scipy writes it:
/// uppercase = intrinsic (moving axes), lowercase = extrinsic (fixed axes).
struct convention {
  std::array<int, 3> axes{0, 1, 2};
  bool intrinsic = true;

  bool proper() const noexcept { return axes[0] == axes[2]; }
  bool operator==(const convention& o) const noexcept { return axes == o.axes && intrinsic == o.intrinsic; }
  bool operator!=(const convention& o) const noexcept { return !(*this == o); }
};

/// The 12 axis sequences in the order the panel lists them (Tait-Bryan first, then proper Euler).
const std::array<std::array<int, 3>, 12>& sequences() noexcept;

/// "XYZ" / "zxz" -> convention; false with a one-line reason in `error` for anything else.
bool parse_convention(const std::string& name, convention& out, std::string& error);
std::string name_of(const convention& c);

/// R(angles) through orient's from_euler.
quat from_angles(const angles_deg& a, const convention& c);

/// The value of the middle angle (degrees) at which the convention is at gimbal lock: +-90 for
/// Tait-Bryan sequences, 0 or 180 for proper Euler sequences. `which` 0 -> first, 1 -> second.
real lock_angle_deg(const convention& c, int which) noexcept;

/// The physical gimbal of a convention, from the outermost ring (fixed to the world) inwards:
/// ring r turns by `angle_rad[r]` about its own `axis[r]` and carries the rings inside it.
/// Intrinsic "XYZ" is x outer, y middle, z inner; extrinsic "xyz" (= intrinsic "ZYX" with the angles
/// reversed) is z outer, y middle, x inner.
struct gimbal_chain {
  std::array<int, 3> axis{};
  std::array<real, 3> angle_rad{};
  std::array<int, 3> angle_index{};  // which of the three user angles drives ring r
  /// The orientation of each ring's frame (world <- ring): the product of the rotations outside it
  /// and its own; ring 2's frame is the object's orientation.
  std::array<quat, 3> frame{};
};
gimbal_chain make_chain(const angles_deg& a, const convention& c);

/// The lock tolerance the demo passes to to_euler_decomposition / to_euler (radians of middle angle). The demo's
/// angles have a resolution of 0.001 degree (1.7e-5 rad), so only the exact lock values fall within
/// 1e-9 rad; orient's default (1 eps) misses about 9% of them in double, because from_euler of an
/// exact lock angle (e.g. XYZ -91,90,-105) lands up to 1.8 eps from the locked set.
constexpr real lock_tolerance_rad = 1e-9;

/// What to_euler says about a quaternion, as the panel shows it.
struct extraction {
  bool available = false;                  // false when this build's orient has no to_euler
  angles_deg canonical{};                  // to_euler(q, order), degrees, canonical ranges
  angles_deg continuous{};                 // to_euler(q, order, previous), degrees
  bool gimbal_lock = false;                // as reported by orient (to_euler_decomposition)
  int lost_angle = -1;                     // the angle to_euler sets to 0 at lock (scipy's rule), -1 if none
  real lock_distance_deg = 0;              // |a1 - nearest lock value|
  int coupling = 1;                        // near lock only a0 + coupling * a2 is determined
  real coupled_deg = 0;                    // that combination
  bool lock_at_default_tolerance = false;  // to_euler_decomposition with orient's default tolerance (1 eps)
  std::string note;                        // a gap note when this build has no to_euler
};
extraction extract(const quat& q, const convention& c, const angles_deg& previous_deg);

/// The gimbal-lock state the demo reports (panel, highlight and the `state` line).
struct lock_state {
  bool locked = false;
  int lost_angle = -1;                        // the angle whose freedom is lost
  std::array<int, 2> coplanar_rings{-1, -1};  // ring indices (0 outer .. 2 inner) that lie in one plane
  std::string source;                         // "to_euler" or "middle angle" (which criterion decided)
};
lock_state lock_of(const angles_deg& a, const convention& c);

// ---- interpolation ------------------------------------------------------------------------------
/// Key orientations given as Euler angles (degrees) in one convention, at times 0, 1, ..., n-1.
struct key_set {
  convention conv;
  std::vector<angles_deg> keys;
};
enum class method { euler_lerp = 0, slerp = 1, spline = 2 };
constexpr int method_count = 3;
const char* method_name(method m) noexcept;
/// True when this build of orient provides the method.
bool method_available(method m) noexcept;
/// The three interpolations of one key set, keys at times 0, 1, ..., n-1:
///   euler_lerp  lerp of the angle triples, then from_euler (what not to do)
///   slerp       orient::slerp between consecutive keys (piecewise great circles, constant speed)
///   spline      orient::bezier_spline through all keys (Shoemake's C1 construction)
class interpolator {
 public:
  explicit interpolator(const key_set& ks);
  /// The orientation at time t (clamped to [0, n-1]).
  quat at(method m, real t) const;

 private:
  key_set keys_;
  std::vector<quat> quats_;
  orient::bezier_spline<real> spline_;
};

/// Rotates v (used for the object's nose, its axes and the camera).
vec3 rotate(const quat& q, const vec3& v);
quat axis_angle(const vec3& unit_axis, real angle_rad);
mat4 to_mat4(const quat& q);
mat3 to_mat3(const quat& q);

real deg(real rad) noexcept;
real rad(real deg) noexcept;
/// a wrapped into (-180, 180].
real wrap_deg(real a) noexcept;

}  // namespace gimbal_demo
