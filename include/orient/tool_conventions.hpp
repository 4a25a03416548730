/// \file
/// orient: the Euler conventions of the tools people export from, by the tool's own names, in
/// namespace orient::tools (tools::maya::xyz, tools::unity::order, ...).
///
///       maya::xyz ... maya::zyx            Maya rotateOrder                     extrinsic, same letters
///       blender::XYZ ... blender::ZYX      Blender rotation_mode 'XYZ' ...      extrinsic, same letters
///       fbx::eOrderXYZ ... fbx::eOrderZYX  FBX SDK FbxEuler::EOrder             extrinsic, same letters
///       max3ds::XYZ ... max3ds::ZYX        3ds Max Euler XYZ controller axisOrder 1-6  extrinsic
///       houdini::xyz ... houdini::zyx      Houdini Rotate Order (rOrd)          extrinsic, same letters
///       threejs::XYZ ... threejs::ZYX      three.js Euler.order                 INTRINSIC, same letters
///       unity::order                       Quaternion.Euler, Transform.eulerAngles: extrinsic zxy
///       unreal::order, from_rotator, to_rotator   FRotator: intrinsic ZYX of (Yaw, -Pitch, -Roll)
///       ros::rpy                           tf2 setRPY / getRPY, REP 103 "fixed axis roll, pitch, yaw": extrinsic xyz
///       BVH CHANNELS "Zrotation Xrotation Yrotation": parse_euler_order("ZXY"), intrinsic, the channel letters
///       from_per_axis(v, order), to_per_axis(e, order)   a tool's (rotateX, rotateY, rotateZ) <-> orient's triple
///
/// THE TRAP. Maya, Blender, FBX, 3ds Max and Houdini all write "XYZ" for the order in which the
/// rotations are APPLIED about the parent's (fixed) axes: R = R_z R_y R_x (column vectors), orient's
/// extrinsic::xyz, parse_euler_order("xyz") in LOWER case. three.js and orient's upper case "XYZ" mean
/// the product in the order written, R = R_x R_y R_z (intrinsic). The two readings of one key differ
/// by a large rotation: Maya rotateOrder xyz with rotate (55, -40, 115) degrees read as
/// parse_euler_order("XYZ") is 113.08 degrees from the pose Maya shows (tests/tool_conventions_test.cpp,
/// MayaKeyReadAsIntrinsicIsOff113Degrees). A tool's letters say which axes, never which frame: take
/// the order from the constants below, not from the letters.
///
/// Angles. orient's triple e = {a0, a1, a2} holds the angle about order.axis(i) in e[i] (the sequence
/// order), in radians. Tools store one angle per axis (rotateX, rotateY, rotateZ; Vector3 x, y, z)
/// and the order separately: from_per_axis(v, order) gives e[i] = v[order.axis(i)], to_per_axis the
/// inverse. Unity's Quaternion.Euler(x, y, z) is therefore from_euler(from_per_axis({x, y, z},
/// unity::order), unity::order) = from_euler({z, x, y}, extrinsic::zxy). Tools show degrees (Maya,
/// Blender's UI, FBX files, 3ds Max's UI, Houdini, Unity, Unreal, BVH): deg_to_rad first. Blender's
/// Python API, three.js and ROS use radians.
///
/// Handedness. orient's formulas are coordinate algebra (handedness.hpp): from_euler computes the
/// product of the coordinate matrices R_x, R_y, R_z of transform.hpp in whatever system the numbers
/// are in. Every tool here except Unity and Unreal is right-handed with counter-clockwise positive
/// angles, so its numbers go in unchanged. Unity is left-handed with clockwise positive angles (looking
/// along the axis towards the origin), which gives the same coordinate matrices: the triple above is
/// Unity's rotation in Unity's axes; convert(unity_to_gltf, e, order) re-expresses it in glTF's
/// right-handed axes (extrinsic zxy with (-z, x, -y)). Unreal is left-handed with yaw clockwise seen from
/// above but pitch ("nose up") and roll ("clockwise looking along +X") the other way round in
/// coordinates, so tools::from_rotator negates them: {Yaw, -Pitch, -Roll} with intrinsic::zyx in
/// Unreal's axes; convert(unreal_to_ros, e, order) gives the right-handed ROS body frame (x forward,
/// y left, z up): intrinsic zyx with (-Yaw, -Pitch, Roll).
///
/// Sources (each tool's own documentation; docs/euler.md has the table with addresses):
///
///       Maya: Maya Node Reference, "transform": matrices post-multiplied (p' = p M), R = RX * RY * RZ with
///         the order given by rotateOrder, RX = [1 0 0; 0 cx sx; 0 -sx cx] ... (row-vector form of the
///         right-handed rotations): the first letter acts first, about the parent's axes.
///       Blender: Blender Manual, "Rotation Modes": modes are named from the axis at the bottom of the gimbal
///         hierarchy to the one on top (so the first letter acts first, the last is fixed to the parent);
///         positive angles counter-clockwise.
///       FBX: FBX SDK Developer Help, "Computing Transformation Matrices": V' = M V, and for rotation
///         order XYZ, R = Rz * Ry * Rx. (eOrderSphericXYZ is not an Euler order and has no constant.)
///       3ds Max: 3ds Max SDK, "Euler Angles": for XYZ the first rotation is about X, then Y, then Z;
///         internally static (world) frames. axisOrder 7-9 (XYX, YZY, ZXZ) have no constant: the pages do
///         not say which track feeds the repeated axis.
///       Houdini: Houdini help, Object node "Transform Order": the right menu chooses the order in which to
///         rotate about X, Y and Z. The frame is not stated there; the constants take the parent's (fixed)
///         axes, as Maya and FBX do (an assumption, marked in docs/euler.md).
///       three.js: Euler.order: intrinsic Tait-Bryan angles, for 'XYZ' first about local X, then local Y,
///         then local Z.
///       Unity: Scripting API Quaternion.Euler: z degrees about z, x about x, y about y, "applied in that
///         order"; Unity.Mathematics math.RotationOrder.Default: extrinsic z, then x, then y; angles
///         clockwise looking along the rotation axis towards the origin (RigidTransform.EulerZXY).
///       Unreal: API reference, TRotator: intrinsic yaw, then pitch, then roll; yaw about up, clockwise from
///         above; pitch about the new right axis, positive nose up; roll about the final forward axis,
///         clockwise looking along +X; "Rotator treats yaw as left-handed but pitch and roll as
///         right-handed". FRotator(Pitch, Yaw, Roll), degrees.
///       ROS: REP 103, rotation representation 3: "fixed axis roll, pitch, yaw about X, Y, Z axes
///         respectively"; tf2::Quaternion::setRPY "fixed axis RPY". Radians.
///       BVH: Biovision's own specification is not available. The format notes of the University of
///         Wisconsin CS 838 course (1999, research.cs.wisc.edu/graphics/Courses/cs-838-1999/Jeff/BVH.html),
///         as quoted by users converting BVH, compose the rotation channels in the order listed: for
///         Zrotation Xrotation Yrotation, v' = v Y X Z with row vectors, i.e. R = R_z R_x R_y with column
///         vectors: intrinsic ZXY, the channel letters in upper case. Degrees.
///
/// Exactness. The constants are values; from_per_axis / to_per_axis and from_rotator / to_rotator only move and negate components: exact for every input (NaN moves with its component).
/// The rotation then has from_euler's accuracy (<= 4 eps, docs/euler.md): measured against each
/// tool's matrix built from its documentation in 113-bit arithmetic (every row, 425 angle triples
/// each), worst 1.97 eps (float), 2.25 (double), 2.03 (long double) of rotation angle, bound 4; the
/// round trip tool angles -> quaternion -> to_euler -> tool angles reproduces the rotation to 2.97 /
/// 3.09 / 3.14 eps, bound 8 (tests/tool_conventions_test.cpp).
///
/// Bad input. An invalid order, and a proper-Euler order (its axis repeats, so one angle per axis is not
/// a triple), give NaN in every component of from_per_axis / to_per_axis.
#pragma once

#include <limits>

#include "config.hpp"
#include "euler.hpp"
#include "vector.hpp"

namespace orient {

/// The tools' conventions, one namespace per tool (orient::tools::maya::xyz, ...): inside tools so that
/// `using namespace orient;` does not bring a `ros` or `unity` namespace next to the user's own.
namespace tools {

/// Maya rotateOrder (transform node attribute, values xyz yzx zxy xzy yxz zyx): the first letter is applied first, about the parent's axes. Angles rotateX, rotateY, rotateZ (degrees
/// in the UI): from_per_axis.
namespace maya {
inline constexpr euler_order xyz = extrinsic::xyz;  ///< rotateOrder xyz: extrinsic::xyz
inline constexpr euler_order yzx = extrinsic::yzx;  ///< rotateOrder yzx: extrinsic::yzx
inline constexpr euler_order zxy = extrinsic::zxy;  ///< rotateOrder zxy: extrinsic::zxy
inline constexpr euler_order xzy = extrinsic::xzy;  ///< rotateOrder xzy: extrinsic::xzy
inline constexpr euler_order yxz = extrinsic::yxz;  ///< rotateOrder yxz: extrinsic::yxz
inline constexpr euler_order zyx = extrinsic::zyx;  ///< rotateOrder zyx: extrinsic::zyx
}  // namespace maya

/// Blender Object.rotation_mode / PoseBone.rotation_mode Euler modes and mathutils.Euler.order.
/// rotation_euler is (x, y, z) in radians: from_per_axis.
namespace blender {
inline constexpr euler_order XYZ = extrinsic::xyz;  ///< rotation_mode 'XYZ': extrinsic::xyz
inline constexpr euler_order XZY = extrinsic::xzy;  ///< rotation_mode 'XZY': extrinsic::xzy
inline constexpr euler_order YXZ = extrinsic::yxz;  ///< rotation_mode 'YXZ': extrinsic::yxz
inline constexpr euler_order YZX = extrinsic::yzx;  ///< rotation_mode 'YZX': extrinsic::yzx
inline constexpr euler_order ZXY = extrinsic::zxy;  ///< rotation_mode 'ZXY': extrinsic::zxy
inline constexpr euler_order ZYX = extrinsic::zyx;  ///< rotation_mode 'ZYX': extrinsic::zyx
}  // namespace blender

/// FBX SDK FbxEuler::EOrder (the node's RotationOrder property); Lcl Rotation is (x, y, z) in degrees.
namespace fbx {
inline constexpr euler_order eOrderXYZ = extrinsic::xyz;  ///< FbxEuler::eOrderXYZ: extrinsic::xyz
inline constexpr euler_order eOrderXZY = extrinsic::xzy;  ///< FbxEuler::eOrderXZY: extrinsic::xzy
inline constexpr euler_order eOrderYZX = extrinsic::yzx;  ///< FbxEuler::eOrderYZX: extrinsic::yzx
inline constexpr euler_order eOrderYXZ = extrinsic::yxz;  ///< FbxEuler::eOrderYXZ: extrinsic::yxz
inline constexpr euler_order eOrderZXY = extrinsic::zxy;  ///< FbxEuler::eOrderZXY: extrinsic::zxy
inline constexpr euler_order eOrderZYX = extrinsic::zyx;  ///< FbxEuler::eOrderZYX: extrinsic::zyx
}  // namespace fbx

/// 3ds Max Euler XYZ rotation controller, axisOrder 1-6 (EULERTYPE_XYZ ... in the SDK); x_rotation,
/// y_rotation, z_rotation: from_per_axis.
namespace max3ds {
inline constexpr euler_order XYZ = extrinsic::xyz;  ///< axis order XYZ: extrinsic::xyz
inline constexpr euler_order XZY = extrinsic::xzy;  ///< axis order XZY: extrinsic::xzy
inline constexpr euler_order YZX = extrinsic::yzx;  ///< axis order YZX: extrinsic::yzx
inline constexpr euler_order YXZ = extrinsic::yxz;  ///< axis order YXZ: extrinsic::yxz
inline constexpr euler_order ZXY = extrinsic::zxy;  ///< axis order ZXY: extrinsic::zxy
inline constexpr euler_order ZYX = extrinsic::zyx;  ///< axis order ZYX: extrinsic::zyx
}  // namespace max3ds

/// Houdini Rotate Order (rOrd: xyz, xzy, yxz, yzx, zxy, zyx); Rotate (rx, ry, rz) in degrees.
namespace houdini {
inline constexpr euler_order xyz = extrinsic::xyz;  ///< Rotate Order xyz: extrinsic::xyz
inline constexpr euler_order xzy = extrinsic::xzy;  ///< Rotate Order xzy: extrinsic::xzy
inline constexpr euler_order yxz = extrinsic::yxz;  ///< Rotate Order yxz: extrinsic::yxz
inline constexpr euler_order yzx = extrinsic::yzx;  ///< Rotate Order yzx: extrinsic::yzx
inline constexpr euler_order zxy = extrinsic::zxy;  ///< Rotate Order zxy: extrinsic::zxy
inline constexpr euler_order zyx = extrinsic::zyx;  ///< Rotate Order zyx: extrinsic::zyx
}  // namespace houdini

/// three.js Euler.order: intrinsic, the letters in the order of the product (R = R_X R_Y R_Z for
/// 'XYZ'), as orient's upper case. Euler (x, y, z) in radians: from_per_axis.
namespace threejs {
inline constexpr euler_order XYZ = intrinsic::xyz;  ///< Euler.order 'XYZ': intrinsic::xyz
inline constexpr euler_order XZY = intrinsic::xzy;  ///< Euler.order 'XZY': intrinsic::xzy
inline constexpr euler_order YXZ = intrinsic::yxz;  ///< Euler.order 'YXZ': intrinsic::yxz
inline constexpr euler_order YZX = intrinsic::yzx;  ///< Euler.order 'YZX': intrinsic::yzx
inline constexpr euler_order ZXY = intrinsic::zxy;  ///< Euler.order 'ZXY': intrinsic::zxy
inline constexpr euler_order ZYX = intrinsic::zyx;  ///< Euler.order 'ZYX': intrinsic::zyx
}  // namespace threejs

/// Unity Quaternion.Euler(x, y, z), Transform.eulerAngles, Quaternion.eulerAngles: z, then x, then y
/// about the fixed axes, in Unity's left-handed axes; from_per_axis({x, y, z}, unity::order) is the
/// triple {z, x, y}. Degrees; eulerAngles returns each angle in [0, 360), to_euler in [-180, 180].
namespace unity {
inline constexpr euler_order order = extrinsic::zxy;  ///< Unity's order: extrinsic::zxy (z, then x, then y)
}  // namespace unity

/// ROS: tf2::Quaternion::setRPY(roll, pitch, yaw) and Matrix3x3::getRPY: {roll, pitch, yaw} with
/// extrinsic::xyz, radians (REP 103).
namespace ros {
inline constexpr euler_order rpy = extrinsic::xyz;  ///< fixed-axis roll, pitch, yaw: extrinsic::xyz
}  // namespace ros

/// Unreal Engine FRotator (Pitch, Yaw, Roll), degrees: tools::from_rotator gives the triple for
/// unreal::order in Unreal's own (left-handed, X forward, Y right, Z up) axes.
namespace unreal {
inline constexpr euler_order order = intrinsic::zyx;  ///< FRotator's order: intrinsic::zyx of {yaw, -pitch, -roll}

/// The angles of an FRotator, in orient's unit (radians: deg_to_rad of FRotator's degrees).
template <class T> struct rotator { T pitch, yaw, roll; };
/// \var rotator::pitch
/// FRotator's Pitch in radians, positive nose up (+X towards +Z).
//
/// \var rotator::yaw
/// FRotator's Yaw in radians, positive +X towards +Y (clockwise seen from above).
//
/// \var rotator::roll
/// FRotator's Roll in radians, positive +Z towards +Y (clockwise looking along +X).
}  // namespace unreal

inline namespace ORIENT_ISA_NAMESPACE {

/// The triple in the sequence order of `order` from one angle per axis: e[i] = v[order.axis(i)]
/// (v = (rotateX, rotateY, rotateZ), Unity's Vector3, Blender's rotation_euler, FBX Lcl Rotation, ...).
/// Exact. NaN for an invalid or proper-Euler order (one angle per axis does not fill a repeated axis).
/// \param v one angle per axis: v.x about x, v.y about y, v.z about z
/// \param order the tool's convention (a Tait-Bryan order)
/// \return the triple e with e[i] = v[order.axis(i)]; all NaN for an invalid or proper-Euler order
template <class T> constexpr euler<T> from_per_axis(const vec3<T>& v, const euler_order& order) noexcept {
  if (!order.valid() || order.is_proper_euler()) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan};
  }
  return {v[order.axis(0)], v[order.axis(1)], v[order.axis(2)]};
}

/// The inverse of from_per_axis: v[order.axis(i)] = e[i]. Exact. NaN for an invalid or proper-Euler order.
/// \param e the triple in the sequence order of `order`
/// \param order the tool's convention (a Tait-Bryan order)
/// \return one angle per axis (x, y, z); all NaN for an invalid or proper-Euler order
template <class T> constexpr vec3<T> to_per_axis(const euler<T>& e, const euler_order& order) noexcept {
  const T nan = std::numeric_limits<T>::quiet_NaN();
  vec3<T> v{nan, nan, nan};
  if (!order.valid() || order.is_proper_euler()) return v;
  for (std::size_t i = 0; i < 3; ++i) v[order.axis(i)] = e[i];
  return v;
}

/// FRotator (pitch, yaw, roll) as orient's triple for unreal::order in Unreal's axes: {yaw, -pitch,
/// -roll}. Pitch and roll change sign because Unreal's positive pitch (nose up: +X towards +Z) and
/// positive roll (+Z towards +Y) are the coordinate rotations R_y(-pitch), R_x(-roll), while its yaw
/// (+X towards +Y) is R_z(+yaw). Exact.
/// \param r the rotator's angles (radians)
/// \return {r.yaw, -r.pitch, -r.roll}, the triple for unreal::order
template <class T> constexpr euler<T> from_rotator(const unreal::rotator<T>& r) noexcept { return {r.yaw, -r.pitch, -r.roll}; }

/// The inverse of from_rotator: {pitch, yaw, roll} = {-e.a1, e.a0, -e.a2}. Exact.
/// \param e a triple for unreal::order in Unreal's axes
/// \return the rotator {-e.a1, e.a0, -e.a2} (radians)
template <class T> constexpr unreal::rotator<T> to_rotator(const euler<T>& e) noexcept { return {-e.a1, e.a0, -e.a2}; }

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace tools
}  // namespace orient
