// Rows for Euler angles (include/orient/euler.hpp): from_euler and to_euler over all 24
// conventions, random and at / near gimbal lock, against the exact rotations of
// tests/reference/euler_ref.hpp on the sets of accuracy_euler.hpp.
//
// Peers. Both only have intrinsic sequences; an extrinsic (i, j, k) triple (a0, a1, a2) is the
// intrinsic (k, j, i) triple (a2, a1, a0), which is how the 12 extrinsic conventions are measured.
//   GLM 0.9.9.8 (gtx/euler_angles): eulerAngleXYZ(t1, t2, t3) = R_X(t1) R_Y(t2) R_Z(t3) (a mat4; judged
//     as the rotation nearest to its 3x3 block) and extractEulerAngleXYZ(M, t1, t2, t3) on mat4_cast(q),
//     for the 12 sequences.
//   Eigen 3.4: Matrix3::eulerAngles(i, j, k) on toRotationMatrix() (intrinsic, ranges [0, pi] x [-pi, pi]^2,
//     so its angles are not canonical but its rotation is judged the same way). Eigen has no
//     from-Euler function (users multiply AngleAxis objects): that column is empty.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <Eigen/Geometry>

#include <orient/eigen.hpp>
#include <orient/euler.hpp>
#include <orient/glm.hpp>
#include <orient/orient.hpp>

#include "reference/accuracy_euler.hpp"
#include "report.hpp"

namespace {

using accuracy::eigen_impl;
using accuracy::glm_impl;
using accuracy::orient_impl;

template <class T> using gmat4 = glm::mat<4, 4, T, glm::defaultp>;

/// The intrinsic axes and angles that describe the same rotation as (e, order).
struct intrinsic_form {
  std::size_t axes[3];
  bool reversed;
};
inline intrinsic_form as_intrinsic(const orient::euler_order& order) {
  if (order.is_intrinsic()) return {{order.axis(0), order.axis(1), order.axis(2)}, false};
  return {{order.axis(2), order.axis(1), order.axis(0)}, true};
}

/// 3 * 3 * 3 code of an axis triple, for dispatching to GLM's 12 named functions.
constexpr int code(std::size_t i, std::size_t j, std::size_t k) { return static_cast<int>(i * 9 + j * 3 + k); }

template <class T> gmat4<T> glm_euler_matrix(const intrinsic_form& f, T t1, T t2, T t3) {
  switch (code(f.axes[0], f.axes[1], f.axes[2])) {
    case code(0, 1, 2):
      return glm::eulerAngleXYZ(t1, t2, t3);
    case code(0, 2, 1):
      return glm::eulerAngleXZY(t1, t2, t3);
    case code(1, 0, 2):
      return glm::eulerAngleYXZ(t1, t2, t3);
    case code(1, 2, 0):
      return glm::eulerAngleYZX(t1, t2, t3);
    case code(2, 0, 1):
      return glm::eulerAngleZXY(t1, t2, t3);
    case code(2, 1, 0):
      return glm::eulerAngleZYX(t1, t2, t3);
    case code(0, 1, 0):
      return glm::eulerAngleXYX(t1, t2, t3);
    case code(0, 2, 0):
      return glm::eulerAngleXZX(t1, t2, t3);
    case code(1, 0, 1):
      return glm::eulerAngleYXY(t1, t2, t3);
    case code(1, 2, 1):
      return glm::eulerAngleYZY(t1, t2, t3);
    case code(2, 0, 2):
      return glm::eulerAngleZXZ(t1, t2, t3);
    default:
      return glm::eulerAngleZYZ(t1, t2, t3);
  }
}

template <class T> void glm_extract(const intrinsic_form& f, const gmat4<T>& m, T& t1, T& t2, T& t3) {
  switch (code(f.axes[0], f.axes[1], f.axes[2])) {
    case code(0, 1, 2):
      glm::extractEulerAngleXYZ(m, t1, t2, t3);
      break;
    case code(0, 2, 1):
      glm::extractEulerAngleXZY(m, t1, t2, t3);
      break;
    case code(1, 0, 2):
      glm::extractEulerAngleYXZ(m, t1, t2, t3);
      break;
    case code(1, 2, 0):
      glm::extractEulerAngleYZX(m, t1, t2, t3);
      break;
    case code(2, 0, 1):
      glm::extractEulerAngleZXY(m, t1, t2, t3);
      break;
    case code(2, 1, 0):
      glm::extractEulerAngleZYX(m, t1, t2, t3);
      break;
    case code(0, 1, 0):
      glm::extractEulerAngleXYX(m, t1, t2, t3);
      break;
    case code(0, 2, 0):
      glm::extractEulerAngleXZX(m, t1, t2, t3);
      break;
    case code(1, 0, 1):
      glm::extractEulerAngleYXY(m, t1, t2, t3);
      break;
    case code(1, 2, 1):
      glm::extractEulerAngleYZY(m, t1, t2, t3);
      break;
    case code(2, 0, 2):
      glm::extractEulerAngleZXZ(m, t1, t2, t3);
      break;
    default:
      glm::extractEulerAngleZYZ(m, t1, t2, t3);
      break;
  }
}

template <class T> orient::mat3<T> upper3(const gmat4<T>& m) { return orient::upper_left(orient::from_glm(m)); }

template <class T> void euler_family(accuracy::report& r, std::size_t per_order) {
  auto& from = r.at("from_euler(e, order)", "<= 4 eps rotation error, all 24 conventions",
                    "GLM `eulerAngleXYZ` ... `eulerAngleZYZ` (gtx/euler_angles; it returns a matrix, judged as the rotation "
                    "nearest to it, which hides its non-orthogonal part); extrinsic conventions through the reversed intrinsic "
                    "sequence; Eigen has no from-Euler function");
  for (const auto& set : ref::from_euler_sets<T>(per_order)) {
    accuracy::trio rot;
    rot.present[glm_impl] = true;
    for (const auto& c : set.cases) {
      rot.s[orient_impl].add(c.error(orient::from_euler(c.e, c.order)));
      const intrinsic_form f = as_intrinsic(c.order);
      const gmat4<T> g = f.reversed ? glm_euler_matrix(f, c.e.a2, c.e.a1, c.e.a0) : glm_euler_matrix(f, c.e.a0, c.e.a1, c.e.a2);
      rot.s[glm_impl].add(c.matrix_error(upper3(g)));
    }
    rot.record<T>(from, set.name, "rotation");
  }
  auto& to =
      r.at("to_euler(q, order)",
           "<= 4 eps error of the rotation the returned angles describe, all 24 conventions, incl. exact gimbal lock",
           "GLM `extractEulerAngleXYZ` ... `ZYZ` on `mat4_cast(q)`; Eigen `toRotationMatrix().eulerAngles(i, j, k)` "
           "(non-canonical ranges, judged by rotation only); extrinsic conventions through the reversed intrinsic sequence");
  for (const auto& set : ref::to_euler_sets<T>(per_order)) {
    accuracy::trio rot;
    rot.present[glm_impl] = rot.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      rot.s[orient_impl].add(c.error(orient::to_euler(c.q, c.order)));
      const intrinsic_form f = as_intrinsic(c.order);
      T t1 = 0, t2 = 0, t3 = 0;
      glm_extract(f, glm::mat4_cast(orient::to_glm(c.q)), t1, t2, t3);
      rot.s[glm_impl].add(c.error(f.reversed ? orient::euler<T>{t3, t2, t1} : orient::euler<T>{t1, t2, t3}));
      const Eigen::Matrix<T, 3, 1> ea = orient::to_eigen(c.q).toRotationMatrix().eulerAngles(
          static_cast<Eigen::Index>(f.axes[0]), static_cast<Eigen::Index>(f.axes[1]), static_cast<Eigen::Index>(f.axes[2]));
      rot.s[eigen_impl].add(c.error(f.reversed ? orient::euler<T>{ea[2], ea[1], ea[0]} : orient::euler<T>{ea[0], ea[1], ea[2]}));
    }
    rot.record<T>(to, set.name, "rotation");
  }
}

void euler_rows(accuracy::report& r, std::size_t samples) {
  // samples / 8 per convention: 24 conventions give 3 samples-worth per set.
  const std::size_t per_order = samples / 8 > 0 ? samples / 8 : 1;
  euler_family<float>(r, per_order);
  euler_family<double>(r, per_order);
}

}  // namespace

ORIENT_ACCURACY_FAMILY(euler_rows, 30, "Euler angles: from_euler, to_euler (24 conventions)");
