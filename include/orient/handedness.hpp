/// \file
/// orient: coordinate systems whose axes differ by a permutation or a reflection (handedness, up axis).
///
///       axis_map                        a signed permutation of the axes: where each source axis goes
///       parse_axis_map("x,z,-y")        the same from text; checked_parse_axis_map says why it refused
///       determinant(m), inverse(m), a * b, to_mat3<T>(m), to_mat4<T>(m)
///       convert(m, v)                   vectors and points:               M v
///       convert_axial(m, v)             axial vectors (rotation vectors, angular velocities, cross
///                                       products):                        det(M) M v
///       convert(m, q)                   quaternions: the rotation M R(q) M^T, = (w, det(M) M (x, y, z))
///       convert(m, R), convert(m, X)    3x3 and 4x4 matrices:             M R M^T,  M4 X M4^T
///       convert(m, angles, order)       Euler angles: the triple and the order in the target system
///       gltf_to_unity, ros_to_gltf, ... the maps between common systems (table below)
///
/// Convention. An axis_map describes two coordinate systems, source and target, whose axes lie on the
/// same three lines in space, in another order or direction: source axis i is the target's signed axis
/// m.image(i) = s_i e_p(i). Its matrix M = to_mat3<T>(m) has column i equal to s_i e_p(i), i.e.
/// M(p(i), i) = s_i and zeros elsewhere; coordinates transform as v_target = M v_source. M is
/// orthogonal (M^-1 = M^T = to_mat3(inverse(m))), det M = +1 or -1; -1 means the two systems have
/// opposite handedness. There are 48 such maps (6 permutations x 8 sign patterns), 24 of each sign.
///
///       Text: "x,z,-y" lists the images of source x, y and z (source x -> target +x, source y -> target
///
/// +z, source z -> target -y): three terms separated by commas, each an optional '+' or '-' and a
/// letter x, y or z (upper case accepted), every letter once, no spaces. name() spells it back without
/// '+' signs. As a formula on components the same map reads v_target = (v.x, -v.z, v.y), the rows of
/// M: inverse(m) is the map whose text is that formula, so the two readings are never the same map
/// (except for the maps that are their own inverses). Compositions: (a * b) is b, then a, as
/// to_mat3(a * b) == to_mat3(a) * to_mat3(b).
///
/// What each conversion means. A vector, a point, a rotation or a transform keeps its physical meaning
/// and gets the target's coordinates. convert(m, q) is the rotation M R(q) M^T, the same motion seen in
/// the target system: by the same angle, about the converted axis det(M) M n, so (w, det(M) M v): w is
/// kept (canonical quaternions stay canonical, -q maps to -convert(m, q)). Under a reflection an axial
/// vector (a rotation axis, an angular velocity, a cross product) changes sign relative to the polar
/// ones: cross(convert(m, a), convert(m, b)) == convert_axial(m, cross(a, b)). convert(m, R) = M R M^T
/// holds for any 3x3 matrix (rotation, scale, inertia tensor, covariance): entry (p(i), p(j)) is s_i
/// s_j R(i, j). convert(m, X) = M4 X M4^T with M4 = [M 0; 0 1] holds for any 4x4 matrix: for an affine
/// transform [A t; 0 1] it is [M A M^T, M t; 0 1], both the frame X maps from and the frame it maps to
/// converted (to convert only one, multiply by to_mat4<T>(m) on that side). Euler angles: each
/// elementary rotation about source axis e_i by a is the rotation about M e_i = s e_j, i.e. about
/// target axis j by det(M) s a; so the order keeps its frame (extrinsic / intrinsic) and its kind
/// (Tait-Bryan / proper), its axes are permuted, and the angles change sign where det(M) s = -1:
///
///       from_euler(r.angles, r.order) == convert(m, from_euler(angles, order)),  r = convert(m, angles, order),
///
/// to the rounding of the two from_euler calls (every permuted order is one of the 24: euler_order
/// represents all of them).
///
///       orient's own formulas (to_mat3(q), rotation_z, from_euler) are coordinate algebra and hold in
///
/// either handedness: in a left-handed system rotation_z(+a) still turns +x towards +y, which seen in
/// that system's picture is clockwise looking from +z. Meshes: positions and normals convert as
/// vectors (convert), but a map with determinant -1 reverses the winding of every triangle (swap two
/// indices, or the front-face setting), and a glTF tangent's w (the bitangent sign) is multiplied by
/// determinant(m).
///
/// Exactness. Every component of every result is a component of the input or its negation, moved: no
/// rounding, for every input (signed zeros, infinities and NaN payloads move with their components;
/// -fno-signed-zeros, part of -ffast-math, may lose the sign of a zero). So convert(inverse(m),
/// convert(m, x)) == x bit for bit for vectors, quaternions, matrices and Euler triples (with their
/// orders); in -ffast-math builds as values. Measured: 0 ulp (tests/handedness_test.cpp, all 48 maps,
/// float, double, long double, against the conjugation by the exact M computed in integers and the
/// 113-bit reference). The Euler identity above has only from_euler's own rounding: each side within
/// 4 eps of its exact rotation (docs/design.md), so bound 4 eps of quaternion distance. Measured
/// over 24 orders x 48 maps x 11 triples: 0 with g++ -O2 and with g++ -O2 -ffast-math, equal in every
/// sample, as from_euler's sparse products are only moved and negated too (its sines are odd); bit
/// for bit except the sign of zero components. clang++ -O3 -march=native -ffast-math, where
/// contraction regroups them: 0.71 eps (float), 0.79 (double), 0 (long double). All functions are
/// constexpr and noexcept; they branch on the map, never on the data.
///
/// Bad input (docs/robustness.md). A map built from three signed axes that are not a permutation
/// (axis_map(x, x, y)), from out-of-range enum values, or by a failed parse is the invalid map:
/// valid() false, index() 48, name() "invalid", determinant 0, and every conversion with it returns
/// NaN in every component (the Euler conversion NaN angles and an invalid order); inverse and
/// composition keep it invalid, to_mat3 / to_mat4 give NaN matrices. An invalid source euler_order
/// likewise gives NaN angles and an invalid order. checked_parse_axis_map reports
/// status::unknown_name for a string that is not a map.
///
/// The named maps, and the choice they make. Each system's documentation fixes two directions (up and
/// forward); the third follows from its handedness. A change of handedness is a reflection, and the
/// reflection may be composed with any of the 24 rotations of the axes: which axis "flips" is a
/// matter of what is kept. Every constant below keeps up, front (the direction a model, a character or
/// a robot faces) and so also the model's right: M = F_target F_source^T with F = [right up front]
/// of each system, as signed axes:
///
///       system      handedness  up   front  right  source
///       glTF 2.0    right       +Y   +Z     -X     glTF 2.0 specification, section 3.4 "Coordinate System
///                                                  and Units": "+Y as up, +Z as forward, and -X as right;
///                                                  the front of a glTF asset faces +Z"
///                                                  (registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
///                                                  #coordinate-system-and-units)
///       Unity       left        +Y   +Z     +X     Unity Manual, "Rotation and orientation in Unity"
///                                                  (docs.unity3d.com/Manual/QuaternionAndEulerRotationsInUnity.html):
///                                                  left-handed; Scripting API Vector3.up (0, 1, 0),
///                                                  Vector3.forward (0, 0, 1), Vector3.right (1, 0, 0)
///       Unreal      left        +Z   +X     +Y     Unreal Engine documentation, "Coordinate System and
///                                                  Spaces" (dev.epicgames.com/documentation/en-us/unreal-engine/
///                                                  coordinate-system-and-spaces-in-unreal-engine):
///                                                  left-handed, Z up; Kismet Math Library Vector_Up
///                                                  (0, 0, 1), Vector_Right (0, 1, 0), Vector_Backward (-1, 0, 0)
///       Blender     right       +Z   -Y     -X     Blender Manual, import/export "Forward / Up Axis": "Blender
///                                                  uses Y Forward, Z Up (since the front view looks along the
///                                                  +Y direction)" (docs.blender.org/manual/en/3.1/addons/
///                                                  import_export/scene_x3d.html); in that view +X is right
///                                                  and +Z up on screen, +Y away: right-handed. A model facing
///                                                  the front view faces -Y, its own right is -X
///       ROS         right       +Z   +X     -Y     REP 103 "Standard Units of Measure and Coordinate
///                                                  Conventions" (ros.org/reps/rep-0103.html): right-handed,
///                                                  "x forward, y left, z up" (body frames)
///
/// gltf_to_unity is therefore "-x,y,z" (flip X: glTF's +X is the model's left, Unity's its right), the
/// flip Khronos's UnityGLTF importer applies (a negative X scale); older importers flipped Z instead,
/// taking glTF's -Z (the camera's view) as forward. gltf_to_blender is "x,z,-y" (components (x, -z,
/// y), the swizzle of Blender's glTF importer); gltf_to_unreal "-y,z,x" (det -1); gltf_to_ros
/// "y,z,x"; the others are compositions of these, and each X_to_Y is exactly inverse(Y_to_X).
/// Cameras are a second convention on top: glTF and OpenGL cameras look along their local -Z, Unity's
/// and Direct3D's along +Z, ROS optical frames (suffix _optical) along +Z with +Y down. gltf_to_unity
/// keeps a glTF camera's viewing direction, which is then Unity's -Z: multiply the converted
/// orientation on the right by the half turn about up, q * quat{0, 0, 1, 0}, to get the Unity
/// camera's. For the view spaces themselves,
/// opengl_to_directx is "x,y,-z": the OpenGL camera looks along -Z and the Direct3D camera along +Z
/// (Microsoft Learn, "Coordinate Systems (Direct3D 9)": "Direct3D uses a left-handed coordinate
/// system", positive x right, positive y up; learn.microsoft.com/en-us/windows/win32/direct3d9/
/// coordinate-systems), both with +X right and +Y up: it flips Z where gltf_to_unity flips X, two
/// reflections that differ by the half turn about Y, because one keeps the camera's view and the
/// other the model's front. For another convention build the map with parse_axis_map, or compose a
/// constant with one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

#include "checked.hpp"
#include "config.hpp"
#include "euler.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {

/// A coordinate axis with a direction: x, y, z and their negatives; invalid marks an axis that is
/// none of those (an invalid map's image()). Unary minus flips the direction: -signed_axis::z ==
/// signed_axis::neg_z.
enum class signed_axis : std::uint8_t {
  x = 0,        ///< +x
  y = 1,        ///< +y
  z = 2,        ///< +z
  neg_x = 3,    ///< -x
  neg_y = 4,    ///< -y
  neg_z = 5,    ///< -z
  invalid = 6,  ///< not an axis (the image of an invalid map)
};

/// A signed permutation of the three axes: the change of basis between two coordinate systems whose
/// axes differ in order or direction (see the file comment). A literal value type: constexpr,
/// comparable, trivially copyable, three bytes. Build it from the images of the source axes
/// (axis_map(signed_axis::x, signed_axis::z, signed_axis::neg_y)), with parse_axis_map("x,z,-y"), or
/// use a named constant (gltf_to_unity, ...). The default is the identity. Three signed axes that do
/// not form a permutation give the invalid map (valid() false), which every conversion turns into NaN.
class axis_map {
 public:
  /// The identity (every axis to itself).
  ORIENT_FORCE_INLINE constexpr axis_map() noexcept : preimage_{0, 1, 2} {}

  /// The map taking source x to x_to, source y to y_to and source z to z_to. Invalid unless the
  /// three name different axes (any directions); enum values outside signed_axis's seven are invalid
  /// too, never narrowed into a valid axis.
  /// \param x_to, y_to, z_to the signed target axes of source x, y and z
  ORIENT_FORCE_INLINE constexpr axis_map(signed_axis x_to, signed_axis y_to, signed_axis z_to) noexcept
      : preimage_{bad, bad, bad} {
    const std::uint8_t image[3] = {static_cast<std::uint8_t>(x_to), static_cast<std::uint8_t>(y_to),
                                   static_cast<std::uint8_t>(z_to)};
    if (image[0] >= 6 || image[1] >= 6 || image[2] >= 6) return;
    const std::uint8_t a0 = image[0] % 3, a1 = image[1] % 3, a2 = image[2] % 3;
    if (a0 == a1 || a1 == a2 || a0 == a2) return;
    // Stored by target axis: the signed source axis each target component comes from (the rows of M).
    for (std::uint8_t i = 0; i < 3; ++i) preimage_[image[i] % 3] = static_cast<std::uint8_t>(i + (image[i] >= 3 ? 3 : 0));
  }

  /// The identity map.
  /// \return axis_map(), every axis to itself
  ORIENT_FORCE_INLINE static constexpr axis_map identity() noexcept { return axis_map(); }

  /// Whether the map is one of the 48 signed permutations.
  /// \return false for the invalid map
  ORIENT_FORCE_INLINE constexpr bool valid() const noexcept { return preimage_[0] < 6; }

  /// Where source axis i (0 = x, 1 = y, 2 = z) goes: column i of M is the unit vector of image(i).
  /// signed_axis::invalid for an invalid map. Precondition i in 0..2 (debug-asserted); a larger i
  /// reads axis 2.
  /// \param i the source axis, 0 = x, 1 = y, 2 = z
  /// \return the signed target axis of source axis i
  ORIENT_FORCE_INLINE constexpr signed_axis image(std::size_t i) const noexcept {
    ORIENT_ASSERT(i < 3, "axis_map::image: index must be 0, 1 or 2");
    const std::size_t a = i < 3 ? i : 2;
    for (std::size_t j = 0; j < 3; ++j)
      if (preimage_[j] < 6 && preimage_[j] % 3u == a) return static_cast<signed_axis>(j + (preimage_[j] >= 3 ? 3u : 0u));
    return signed_axis::invalid;
  }

  /// Where target axis j comes from: target component j of convert(m, v) is +-v[preimage(j) axis],
  /// row j of M. signed_axis::invalid for an invalid map. Precondition j in 0..2 (debug-asserted).
  /// \param j the target axis, 0 = x, 1 = y, 2 = z
  /// \return the signed source axis target axis j comes from
  ORIENT_FORCE_INLINE constexpr signed_axis preimage(std::size_t j) const noexcept {
    ORIENT_ASSERT(j < 3, "axis_map::preimage: index must be 0, 1 or 2");
    return static_cast<signed_axis>(preimage_[j < 3 ? j : 2]);
  }

  /// Position among the 48 maps, 0..47: 8 * (permutation of the images' axes, lexicographic: xyz xzy
  /// yxz yzx zxy zyx) + (bit i set when source axis i is negated); 48 for the invalid map.
  /// \return the index, 0..48
  ORIENT_FORCE_INLINE constexpr std::size_t index() const noexcept {
    if (!valid()) return 48;
    std::size_t axes[3] = {0, 0, 0}, signs = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      const std::uint8_t c = static_cast<std::uint8_t>(image(i));
      axes[i] = c % 3u;
      if (c >= 3) signs |= std::size_t(1) << i;
    }
    const std::size_t second = axes[1] > axes[0] ? axes[1] - 1u : axes[1];  // 0 or 1
    return 8u * (2u * axes[0] + second) + signs;
  }

  /// The text of the map, as parse_axis_map reads it ("x,z,-y", no '+'); "invalid" for the invalid
  /// map. A static string.
  /// \return the text, a static null-terminated string
  ORIENT_FORCE_INLINE constexpr const char* name() const noexcept;

  /// The same map.
  /// \param a, b the maps to compare
  /// \return true when a and b map every axis alike (all invalid maps are equal)
  friend ORIENT_FORCE_INLINE constexpr bool operator==(const axis_map& a, const axis_map& b) noexcept {
    return a.preimage_[0] == b.preimage_[0] && a.preimage_[1] == b.preimage_[1] && a.preimage_[2] == b.preimage_[2];
  }
  /// !(a == b).
  /// \param a, b the maps to compare
  /// \return true when the maps differ
  friend ORIENT_FORCE_INLINE constexpr bool operator!=(const axis_map& a, const axis_map& b) noexcept { return !(a == b); }

 private:
  static constexpr std::uint8_t bad = 6;
  /// preimage_[j]: the signed source axis (signed_axis code) target axis j comes from; all 6 when invalid.
  std::uint8_t preimage_[3];
};

/// Euler angles with their convention: what convert(map, angles, order) returns.
template <class T> struct euler_in_order {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  using value_type = T;  ///< the scalar type T
  euler<T> angles;       ///< the angles in radians, angle i about order.axis(i)
  euler_order order;     ///< their convention
};

inline namespace ORIENT_ISA_NAMESPACE {

/// The same axis in the opposite direction; invalid (and any value outside the enum) stays invalid.
/// \param a a signed axis
/// \return -a: neg_x for x, x for neg_x, ...; invalid for invalid
constexpr signed_axis operator-(signed_axis a) noexcept {
  const std::uint8_t c = static_cast<std::uint8_t>(a);
  return c < 6 ? static_cast<signed_axis>(c < 3 ? c + 3 : c - 3) : signed_axis::invalid;
}

/// det M: +1 when source and target have the same handedness, -1 when the map is a reflection
/// (a change of handedness), 0 for the invalid map.
/// \param m the map
/// \return +1, -1, or 0 for the invalid map
constexpr int determinant(const axis_map& m) noexcept {
  if (!m.valid()) return 0;
  const std::size_t p0 = static_cast<std::size_t>(m.image(0)) % 3u, p1 = static_cast<std::size_t>(m.image(1)) % 3u;
  // Even permutations are the rotations of (x, y, z): p1 follows p0 cyclically.
  int det = p1 == (p0 + 1u) % 3u ? 1 : -1;
  for (std::size_t i = 0; i < 3; ++i)
    if (static_cast<std::uint8_t>(m.image(i)) >= 3) det = -det;
  return det;
}

/// The map back: inverse(m) * m == m * inverse(m) == identity, to_mat3(inverse(m)) == transpose of
/// to_mat3(m). Invalid for the invalid map.
/// \param m the map
/// \return the inverse map
constexpr axis_map inverse(const axis_map& m) noexcept { return axis_map(m.preimage(0), m.preimage(1), m.preimage(2)); }

/// Composition: b, then a (the matrix product to_mat3(a) * to_mat3(b)). Invalid if either is.
/// \param a the map applied second
/// \param b the map applied first
/// \return the composed map a * b
constexpr axis_map operator*(const axis_map& a, const axis_map& b) noexcept {
  if (!a.valid() || !b.valid()) return axis_map(signed_axis::invalid, signed_axis::invalid, signed_axis::invalid);
  signed_axis image[3] = {signed_axis::invalid, signed_axis::invalid, signed_axis::invalid};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::uint8_t c = static_cast<std::uint8_t>(b.image(i));  // source axis i -> +-e_(c % 3) in b's target
    const signed_axis next = a.image(c % 3u);
    image[i] = c >= 3 ? -next : next;
  }
  return axis_map(image[0], image[1], image[2]);
}

/// Parses the text of the file comment: "x,z,-y" (or "+x,+z,-y", "X,Z,-Y"): three comma-separated
/// terms, each an optional sign and an axis letter, every axis once, nothing else (no spaces).
/// status::unknown_name for anything else, with the invalid map as value (so an ignored status gives
/// NaN conversions, never a plausible map). constexpr: constexpr axis_map m = parse_axis_map(...).value.
/// \param text the map's text, e.g. "x,z,-y"
/// \return the map and status::ok, or the invalid map and status::unknown_name
constexpr checked<axis_map> checked_parse_axis_map(std::string_view text) noexcept {
  const axis_map invalid(signed_axis::invalid, signed_axis::invalid, signed_axis::invalid);
  const checked<axis_map> bad{invalid, status::unknown_name};
  signed_axis image[3] = {signed_axis::invalid, signed_axis::invalid, signed_axis::invalid};
  std::size_t pos = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    if (k > 0) {
      if (pos >= text.size() || text[pos] != ',') return bad;
      ++pos;
    }
    bool negative = false;
    if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) {
      negative = text[pos] == '-';
      ++pos;
    }
    if (pos >= text.size()) return bad;
    const char c = text[pos++];
    signed_axis a = signed_axis::invalid;
    if (c == 'x' || c == 'X')
      a = signed_axis::x;
    else if (c == 'y' || c == 'Y')
      a = signed_axis::y;
    else if (c == 'z' || c == 'Z')
      a = signed_axis::z;
    else
      return bad;
    image[k] = negative ? -a : a;
  }
  if (pos != text.size()) return bad;
  const axis_map m(image[0], image[1], image[2]);
  if (!m.valid()) return bad;  // a repeated axis
  return {m, status::ok};
}

/// checked_parse_axis_map(text).value: the map, or the invalid map (every conversion then NaN).
/// \param text the map's text, e.g. "x,z,-y"
/// \return the map; the invalid map for a text checked_parse_axis_map refuses
constexpr axis_map parse_axis_map(std::string_view text) noexcept { return checked_parse_axis_map(text).value; }

/// axis_map::name(): "x,z,-y", "invalid".
/// \param m the map
/// \return m.name(), a static null-terminated string
constexpr const char* to_string(const axis_map& m) noexcept { return m.name(); }

/// The exact matrix M of the map: M(p(i), i) = s_i, zeros elsewhere (entries 0 and +-1). NaN in
/// every element for the invalid map. Call as `to_mat3<double>(m)`.
/// \param m the map
/// \return M; all NaN for the invalid map
template <class T> constexpr mat3<T> to_mat3(const axis_map& m) noexcept;

/// M as a homogeneous 4x4 matrix [M 0; 0 1]; NaN for the invalid map.
/// \param m the map
/// \return [M 0; 0 1]; all NaN for the invalid map
template <class T> constexpr mat4<T> to_mat4(const axis_map& m) noexcept;

/// M v: the coordinates in the target system of the vector or point v. Exact; NaN for the invalid map.
/// \param m the map
/// \param v a vector or point in the source system
/// \return M v
template <class T> constexpr vec3<T> convert(const axis_map& m, const vec3<T>& v) noexcept;

/// det(M) M v: an axial vector (rotation vector, angular velocity, torque, a rotation axis, the cross
/// product of two vectors) in the target system: convert_axial(m, cross(a, b)) == cross(convert(m,
/// a), convert(m, b)). Exact; NaN for the invalid map.
/// \param m the map
/// \param v an axial vector in the source system
/// \return det(M) M v
template <class T> constexpr vec3<T> convert_axial(const axis_map& m, const vec3<T>& v) noexcept;

/// The quaternion of M R(q) M^T: (q.w, det(M) M (q.x, q.y, q.z)), for any q (not only unit ones).
/// Exact; NaN for the invalid map.
/// \param m the map
/// \param q a quaternion in the source system, any (not only unit)
/// \return (q.w, det(M) M (q.x, q.y, q.z))
template <class T> constexpr quat<T> convert(const axis_map& m, const quat<T>& q) noexcept;

/// M R M^T for any 3x3 matrix R (rotation, scale, inertia tensor): element (p(i), p(j)) = s_i s_j
/// R(i, j). Exact; NaN for the invalid map.
/// \param m the map
/// \param r any 3x3 matrix in the source system
/// \return M r M^T
template <class T> constexpr mat3<T> convert(const axis_map& m, const mat3<T>& r) noexcept;

/// M4 X M4^T with M4 = [M 0; 0 1] for any 4x4 matrix X: an affine [A t; 0 1] becomes [M A M^T, M t;
/// 0 1], the last row (r, w) becomes (r M^T, w). Exact; NaN for the invalid map.
/// \param m the map
/// \param x any 4x4 matrix in the source system
/// \return M4 x M4^T
template <class T> constexpr mat4<T> convert(const axis_map& m, const mat4<T>& x) noexcept;

/// Euler angles in the target system: {angles', order'} with order' = (p(a0), p(a1), p(a2)) in the
/// same frame (a_k the axes of order) and angle k multiplied by det(M) s_(a_k) (a sign change or
/// none), so that from_euler(angles', order') is convert(m, from_euler(angles, order)) to the
/// rounding of from_euler. Exact. NaN angles and an invalid order (axes 3 3 3) for the invalid map
/// or an invalid order.
/// \param m the map
/// \param angles Euler angles in radians in the source system
/// \param order their convention
/// \return the angles and convention in the target system
template <class T>
constexpr euler_in_order<T> convert(const axis_map& m, const euler<T>& angles, const euler_order& order) noexcept;

/// convert(m, e.angles, e.order): so that convert(inverse(m), convert(m, e)) gives e back bit for bit.
/// \param m the map
/// \param e Euler angles with their convention, in the source system
/// \return the angles and convention in the target system
template <class T> constexpr euler_in_order<T> convert(const axis_map& m, const euler_in_order<T>& e) noexcept {
  return convert(m, e.angles, e.order);
}

}  // namespace ORIENT_ISA_NAMESPACE

// ---- named maps (file comment: each keeps up, front and the model's right; sources cited there) ----

/// glTF 2.0 (right-handed, +Y up, +Z front, -X right) to Unity (left-handed, +Y up, +Z forward,
/// +X right): flips X. Its own inverse.
inline constexpr axis_map gltf_to_unity = parse_axis_map("-x,y,z");
inline constexpr axis_map unity_to_gltf = parse_axis_map("-x,y,z");  ///< Unity to glTF 2.0: inverse(gltf_to_unity)
/// glTF 2.0 to Blender (right-handed, +Z up, models face -Y): components (x, -z, y).
inline constexpr axis_map gltf_to_blender = parse_axis_map("x,z,-y");
inline constexpr axis_map blender_to_gltf = parse_axis_map("x,-z,y");  ///< Blender to glTF 2.0: inverse(gltf_to_blender)
/// glTF 2.0 to Unreal Engine (left-handed, +Z up, +X forward, +Y right): components (z, -x, y).
inline constexpr axis_map gltf_to_unreal = parse_axis_map("-y,z,x");
inline constexpr axis_map unreal_to_gltf = parse_axis_map("z,-x,y");  ///< Unreal Engine to glTF 2.0: inverse(gltf_to_unreal)
/// glTF 2.0 to ROS REP 103 body frames (right-handed, x forward, y left, z up): components (z, x, y).
inline constexpr axis_map gltf_to_ros = parse_axis_map("y,z,x");
inline constexpr axis_map ros_to_gltf = parse_axis_map("z,x,y");  ///< ROS to glTF 2.0: inverse(gltf_to_ros)
/// Unity to Unreal Engine (both left-handed): components (z, x, y).
inline constexpr axis_map unity_to_unreal = parse_axis_map("y,z,x");
inline constexpr axis_map unreal_to_unity = parse_axis_map("z,x,y");  ///< Unreal Engine to Unity: inverse(unity_to_unreal)
/// Unity to Blender: components (-x, -z, y).
inline constexpr axis_map unity_to_blender = parse_axis_map("-x,z,-y");
inline constexpr axis_map blender_to_unity = parse_axis_map("-x,-z,y");  ///< Blender to Unity: inverse(unity_to_blender)
/// Unreal Engine to Blender: components (-y, -x, z).
inline constexpr axis_map unreal_to_blender = parse_axis_map("-y,-x,z");
inline constexpr axis_map blender_to_unreal = parse_axis_map("-y,-x,z");  ///< Blender to Unreal: inverse(unreal_to_blender)
/// ROS to Unity: components (-y, z, x).
inline constexpr axis_map ros_to_unity = parse_axis_map("z,-x,y");
inline constexpr axis_map unity_to_ros = parse_axis_map("-y,z,x");  ///< Unity to ROS: inverse(ros_to_unity)
/// ROS to Unreal Engine: components (x, -y, z).
inline constexpr axis_map ros_to_unreal = parse_axis_map("x,-y,z");
inline constexpr axis_map unreal_to_ros = parse_axis_map("x,-y,z");  ///< Unreal Engine to ROS: inverse(ros_to_unreal)
/// ROS to Blender: components (y, -x, z).
inline constexpr axis_map ros_to_blender = parse_axis_map("-y,x,z");
inline constexpr axis_map blender_to_ros = parse_axis_map("y,-x,z");  ///< Blender to ROS: inverse(ros_to_blender)
/// OpenGL view space (right-handed, camera looking along -Z, +Y up, +X right) to Direct3D view space
/// (left-handed, looking along +Z): flips Z. Its own inverse.
inline constexpr axis_map opengl_to_directx = parse_axis_map("x,y,-z");
inline constexpr axis_map directx_to_opengl = parse_axis_map("x,y,-z");  ///< Direct3D to OpenGL: inverse(opengl_to_directx)

inline namespace ORIENT_ISA_NAMESPACE {
namespace detail {

/// The texts of the 48 maps in index() order, and "invalid": built at compile time.
struct axis_map_name_table {
  char names[49][9];
};
constexpr axis_map_name_table make_axis_map_names() noexcept {
  axis_map_name_table t{};
  constexpr std::uint8_t permutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (std::size_t n = 0; n < 48; ++n) {
    std::size_t pos = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      if (i > 0) t.names[n][pos++] = ',';
      if ((n >> i) & 1u) t.names[n][pos++] = '-';
      t.names[n][pos++] = static_cast<char>('x' + permutations[n / 8][i]);
    }
  }
  const char invalid[] = "invalid";
  for (std::size_t i = 0; i < sizeof invalid; ++i) t.names[48][i] = invalid[i];
  return t;
}
inline constexpr axis_map_name_table axis_map_names = make_axis_map_names();

/// v's component along axis a (0, 1, 2).
template <class T> constexpr T component(const vec3<T>& v, std::uint8_t a) noexcept {
  return a == 0 ? v.x : (a == 1 ? v.y : v.z);
}

/// Component j of M v (negate == false) or of -M v: +-v[preimage axis], negated once more when the
/// preimage is a negative axis. Only a select and a negation: exact.
template <class T> constexpr T mapped_component(const axis_map& m, std::size_t j, const vec3<T>& v, bool negate) noexcept {
  const std::uint8_t c = static_cast<std::uint8_t>(m.preimage(j));
  const T x = component(v, static_cast<std::uint8_t>(c % 3u));
  return (c >= 3) != negate ? -x : x;
}

template <class T> constexpr mat3<T> handedness_nan_mat3() noexcept {
  mat3<T> r{};
  for (std::size_t i = 0; i < 9; ++i) r.elements[i] = std::numeric_limits<T>::quiet_NaN();
  return r;
}
template <class T> constexpr mat4<T> handedness_nan_mat4() noexcept {
  mat4<T> r{};
  for (std::size_t i = 0; i < 16; ++i) r.elements[i] = std::numeric_limits<T>::quiet_NaN();
  return r;
}

}  // namespace detail

// Definitions of the functions declared above.
/// \cond ORIENT_DEFINITIONS

template <class T> constexpr mat3<T> to_mat3(const axis_map& m) noexcept {
  if (!m.valid()) return detail::handedness_nan_mat3<T>();
  mat3<T> r{};
  for (std::size_t j = 0; j < 3; ++j) {
    const std::uint8_t c = static_cast<std::uint8_t>(m.preimage(j));
    r(j, c % 3u) = c >= 3 ? T(-1) : T(1);
  }
  return r;
}

template <class T> constexpr mat4<T> to_mat4(const axis_map& m) noexcept {
  if (!m.valid()) return detail::handedness_nan_mat4<T>();
  return orient::to_mat4(to_mat3<T>(m));
}

template <class T> constexpr vec3<T> convert(const axis_map& m, const vec3<T>& v) noexcept {
  if (!m.valid()) return detail::nan_vec3<T>();
  return {detail::mapped_component(m, 0, v, false), detail::mapped_component(m, 1, v, false),
          detail::mapped_component(m, 2, v, false)};
}

template <class T> constexpr vec3<T> convert_axial(const axis_map& m, const vec3<T>& v) noexcept {
  if (!m.valid()) return detail::nan_vec3<T>();
  const bool reflection = determinant(m) < 0;
  return {detail::mapped_component(m, 0, v, reflection), detail::mapped_component(m, 1, v, reflection),
          detail::mapped_component(m, 2, v, reflection)};
}

template <class T> constexpr quat<T> convert(const axis_map& m, const quat<T>& q) noexcept {
  if (!m.valid()) return detail::nan_quat<T>();
  return make_quat(q.w, convert_axial(m, q.vec()));
}

template <class T> constexpr mat3<T> convert(const axis_map& m, const mat3<T>& r) noexcept {
  if (!m.valid()) return detail::handedness_nan_mat3<T>();
  mat3<T> out{};
  for (std::size_t b = 0; b < 3; ++b) {
    const std::uint8_t cb = static_cast<std::uint8_t>(m.preimage(b));
    for (std::size_t a = 0; a < 3; ++a) {
      const std::uint8_t ca = static_cast<std::uint8_t>(m.preimage(a));
      const T x = r(ca % 3u, cb % 3u);
      out(a, b) = (ca >= 3) != (cb >= 3) ? -x : x;
    }
  }
  return out;
}

template <class T> constexpr mat4<T> convert(const axis_map& m, const mat4<T>& x) noexcept {
  if (!m.valid()) return detail::handedness_nan_mat4<T>();
  // M4 = [M 0; 0 1]: index 3 maps to itself with sign +1.
  std::uint8_t source[4] = {0, 0, 0, 3};
  bool negative[4] = {false, false, false, false};
  for (std::size_t j = 0; j < 3; ++j) {
    const std::uint8_t c = static_cast<std::uint8_t>(m.preimage(j));
    source[j] = static_cast<std::uint8_t>(c % 3u);
    negative[j] = c >= 3;
  }
  mat4<T> out{};
  for (std::size_t b = 0; b < 4; ++b)
    for (std::size_t a = 0; a < 4; ++a) {
      const T e = x(source[a], source[b]);
      out(a, b) = negative[a] != negative[b] ? -e : e;
    }
  return out;
}

template <class T>
constexpr euler_in_order<T> convert(const axis_map& m, const euler<T>& angles, const euler_order& order) noexcept {
  if (!m.valid() || !order.valid()) {
    constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    return {euler<T>{nan, nan, nan}, euler_order{3, 3, 3, euler_frame::extrinsic}};
  }
  const bool reflection = determinant(m) < 0;
  std::size_t axes[3] = {0, 0, 0};
  T out[3] = {angles.a0, angles.a1, angles.a2};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::uint8_t c = static_cast<std::uint8_t>(m.image(order.axis(k)));
    axes[k] = c % 3u;
    // The rotation about e_i by a becomes the rotation about det(M) M e_i = det(M) s e_j by a.
    if ((c >= 3) != reflection) out[k] = -out[k];
  }
  return {euler<T>{out[0], out[1], out[2]}, euler_order{axes[0], axes[1], axes[2], order.frame()}};
}

/// \endcond
}  // namespace ORIENT_ISA_NAMESPACE

ORIENT_FORCE_INLINE constexpr const char* axis_map::name() const noexcept { return detail::axis_map_names.names[index()]; }

}  // namespace orient
