// Rows for the foundation functions: matrix <-> quaternion, rotate, two vectors, exp/log maps,
// angle between, axis-angle, normalize, exp/log/pow, nearest rotation, TRS decomposition.
// Cases, references and metrics come from tests/reference/accuracy.hpp, the same code the
// accuracy-contract tests (tests/accuracy_foundation_test.cpp) assert on.
//
// Peers: GLM 0.9.9.8 (glm::quat is constructed (w, x, y, z) but stores x, y, z, w; the orient/glm.hpp
// adapters convert) and Eigen 3.4 (Quaternion(w, x, y, z)); a peer column is empty where the peer
// has no such function.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <glm/gtx/quaternion.hpp>

#include <Eigen/Geometry>

#include <orient/eigen.hpp>
#include <orient/glm.hpp>
#include <orient/orient.hpp>

#include "report.hpp"

namespace {

using accuracy::eigen_impl;
using accuracy::glm_impl;
using accuracy::orient_impl;

template <class T> using gquat = glm::qua<T, glm::defaultp>;
template <class T> using gvec3 = glm::vec<3, T, glm::defaultp>;

template <class T> void to_quat_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("to_quat(mat3)", "rotation error <= 1.5 eps against the nearest rotation of the given matrix; unit to 1 eps",
                   "GLM `quat_cast(mat3)`; Eigen `Quaternion(Matrix3)`");
  for (const auto& set : ref::to_quat_sets<T>(n)) {
    accuracy::trio rot, unit;
    rot.present[glm_impl] = rot.present[eigen_impl] = unit.present[glm_impl] = unit.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      const orient::quat<T> q[3] = {orient::to_quat(c.m), orient::from_glm(glm::quat_cast(orient::to_glm(c.m))),
                                    orient::from_eigen(Eigen::Quaternion<T>(orient::to_eigen(c.m)))};
      for (int i = 0; i < 3; ++i) {
        rot.s[i].add(c.error(q[i]));
        unit.s[i].add(ref::unit_error(q[i]));
      }
    }
    rot.record<T>(sec, set.name, "rotation");
    unit.record<T>(sec, set.name, "unit");
  }
}

template <class T> void to_mat3_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("to_mat3(q)", "<= 3.5 eps per element against the exact matrix of q/|q|, q unit to 2 eps",
                   "GLM `mat3_cast(q)`; Eigen `Quaternion::toRotationMatrix()`");
  for (const auto& set : ref::to_mat3_sets<T>(n)) {
    accuracy::trio el;
    el.present[glm_impl] = el.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      el.s[orient_impl].add(c.error(orient::to_mat3(c.q)));
      el.s[glm_impl].add(c.error(orient::from_glm(glm::mat3_cast(orient::to_glm(c.q)))));
      el.s[eigen_impl].add(c.error(orient::from_eigen(orient::to_eigen(c.q).toRotationMatrix())));
    }
    el.record<T>(sec, set.name, "element");
  }
}

template <class T> void rotate_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("rotate(q, v)", "<= 5 eps relative to |v| against the exact rotation by q/|q|, q unit to 2 eps",
                   "GLM `q * v`; Eigen `q * v` (`_transformVector`)");
  for (const auto& set : ref::rotate_sets<T>(n)) {
    accuracy::trio rel;
    rel.present[glm_impl] = rel.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      rel.s[orient_impl].add(c.error(orient::rotate(c.q, c.v)));
      rel.s[glm_impl].add(c.error(orient::from_glm(gvec3<T>(orient::to_glm(c.q) * orient::to_glm(c.v)))));
      const Eigen::Matrix<T, 3, 1> e = orient::to_eigen(c.q) * orient::to_eigen(c.v);
      rel.s[eigen_impl].add(c.error(orient::from_eigen(e)));
    }
    rel.record<T>(sec, set.name, "relative to abs(v)");
  }
}

template <class T> void two_vectors_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("from_two_vectors(a, b)", "residual abs(R(q) a - b) <= 3 eps for unit a, b; unit to 2 eps",
                   "GLM `rotation(a, b)` (gtx/quaternion); Eigen `Quaternion::FromTwoVectors(a, b)`");
  for (const auto& set : ref::two_vectors_sets<T>(n)) {
    accuracy::trio res, unit;
    res.present[glm_impl] = res.present[eigen_impl] = unit.present[glm_impl] = unit.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      const orient::quat<T> q[3] = {
          orient::from_two_vectors(c.a, c.b), orient::from_glm(glm::rotation(orient::to_glm(c.a), orient::to_glm(c.b))),
          orient::from_eigen(Eigen::Quaternion<T>::FromTwoVectors(orient::to_eigen(c.a), orient::to_eigen(c.b)))};
      for (int i = 0; i < 3; ++i) {
        res.s[i].add(c.residual(q[i]));
        unit.s[i].add(ref::unit_error(q[i]));
      }
    }
    res.record<T>(sec, set.name, "residual");
    unit.record<T>(sec, set.name, "unit");
  }
}

template <class T> void to_rotation_vector_rows(accuracy::report& r, std::size_t n) {
  auto& sec =
      r.at("to_rotation_vector(q)", "<= 2 eps relative, angles 1e-10 .. pi (reference: canonical rotation vector of q/|q|)",
           "GLM `axis(q) * angle(q)`; Eigen `AngleAxis(q)`, `angle() * axis()`");
  for (const auto& set : ref::to_rotation_vector_sets<T>(n)) {
    accuracy::trio rel;
    rel.present[glm_impl] = rel.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      rel.s[orient_impl].add(c.error(orient::to_rotation_vector(c.q)));
      const gquat<T> g = orient::to_glm(c.q);
      rel.s[glm_impl].add(c.error(orient::from_glm(gvec3<T>(glm::axis(g) * glm::angle(g)))));
      const Eigen::AngleAxis<T> aa(orient::to_eigen(c.q));
      const Eigen::Matrix<T, 3, 1> e = aa.angle() * aa.axis();
      rel.s[eigen_impl].add(c.error(orient::from_eigen(e)));
    }
    rel.record<T>(sec, set.name, "relative");
  }
}

template <class T> void from_rotation_vector_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("from_rotation_vector(r)", "<= 3 eps rotation error, angles 1e-10 .. pi",
                   "GLM `angleAxis(abs(r), r / abs(r))`; Eigen `Quaternion(AngleAxis(abs(r), r / abs(r)))`");
  for (const auto& set : ref::from_rotation_vector_sets<T>(n)) {
    accuracy::trio rot, unit;
    rot.present[glm_impl] = rot.present[eigen_impl] = unit.present[glm_impl] = unit.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      const T angle = orient::norm(c.r);
      const orient::vec3<T> axis = c.r / angle;
      const orient::quat<T> q[3] = {orient::from_rotation_vector(c.r),
                                    orient::from_glm(glm::angleAxis(angle, orient::to_glm(axis))),
                                    orient::from_eigen(Eigen::Quaternion<T>(Eigen::AngleAxis<T>(angle, orient::to_eigen(axis))))};
      for (int i = 0; i < 3; ++i) {
        rot.s[i].add(c.error(q[i]));
        unit.s[i].add(ref::unit_error(q[i]));
      }
    }
    rot.record<T>(sec, set.name, "rotation");
    unit.record<T>(sec, set.name, "unit");
  }
}

template <class T> void angle_between_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("angle_between(q, p)", "<= 4 eps relative, angles 1e-8 .. pi",
                   "GLM `angle(conjugate(q) * p)`; Eigen `q.angularDistance(p)`");
  for (const auto& set : ref::angle_between_sets<T>(n)) {
    accuracy::trio rel;
    rel.present[glm_impl] = rel.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      rel.s[orient_impl].add(c.error(orient::angle_between(c.q, c.p)));
      rel.s[glm_impl].add(c.error(glm::angle(glm::conjugate(orient::to_glm(c.q)) * orient::to_glm(c.p))));
      rel.s[eigen_impl].add(c.error(orient::to_eigen(c.q).angularDistance(orient::to_eigen(c.p))));
    }
    rel.record<T>(sec, set.name, "relative");
  }
}

template <class T> void from_axis_angle_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("from_axis_angle(axis, angle)", "tested: rotation <= 2 eps, unit <= 2 eps (no DESIGN row)",
                   "GLM `angleAxis(angle, axis)`; Eigen `Quaternion(AngleAxis(angle, axis))`");
  for (const auto& set : ref::from_axis_angle_sets<T>(n)) {
    accuracy::trio rot, unit;
    rot.present[glm_impl] = rot.present[eigen_impl] = unit.present[glm_impl] = unit.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      const orient::quat<T> q[3] = {
          orient::from_axis_angle(c.axis, c.angle), orient::from_glm(glm::angleAxis(c.angle, orient::to_glm(c.axis))),
          orient::from_eigen(Eigen::Quaternion<T>(Eigen::AngleAxis<T>(c.angle, orient::to_eigen(c.axis))))};
      for (int i = 0; i < 3; ++i) {
        rot.s[i].add(c.error(q[i]));
        unit.s[i].add(ref::unit_error(q[i]));
      }
    }
    rot.record<T>(sec, set.name, "rotation");
    unit.record<T>(sec, set.name, "unit");
  }
}

template <class T> void normalize_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("normalize(q)", "tested: unit <= 1.5 eps, direction <= 2 eps (no DESIGN row)",
                   "GLM `normalize(q)`; Eigen `q.normalized()`");
  for (const auto& set : ref::normalize_sets<T>(n)) {
    accuracy::trio dir, unit;
    dir.present[glm_impl] = dir.present[eigen_impl] = unit.present[glm_impl] = unit.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      const orient::quat<T> q[3] = {orient::normalize(c.q), orient::from_glm(glm::normalize(orient::to_glm(c.q))),
                                    orient::from_eigen(orient::to_eigen(c.q).normalized())};
      for (int i = 0; i < 3; ++i) {
        dir.s[i].add(c.error(q[i]));
        unit.s[i].add(ref::unit_error(q[i]));
      }
    }
    dir.record<T>(sec, set.name, "direction");
    unit.record<T>(sec, set.name, "unit");
  }
}

template <class T> void exp_log_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("log(q), exp(log(q)), pow(q, t)",
                   "tested: log <= 2 eps (vector part relative, scalar absolute), exp(log q) <= 7.5 eps per component, "
                   "pow <= 3.5 eps relative to max(1, abs(t) angle), t in [-2, 2] (no DESIGN row)",
                   "GLM `log(q)`, `exp(log(q))`, `pow(q, t)`; Eigen has no quaternion log/pow");
  for (const auto& set : ref::exp_log_sets<T>(n)) {
    accuracy::trio lg, rt, pw;
    lg.present[glm_impl] = rt.present[glm_impl] = pw.present[glm_impl] = true;
    for (const auto& c : set.cases) {
      const gquat<T> g = orient::to_glm(c.q);
      lg.s[orient_impl].add(c.log_error(orient::log(c.q)));
      lg.s[glm_impl].add(c.log_error(orient::from_glm(glm::log(g))));
      rt.s[orient_impl].add(c.round_trip_error(orient::exp(orient::log(c.q))));
      rt.s[glm_impl].add(c.round_trip_error(orient::from_glm(glm::exp(glm::log(g)))));
      pw.s[orient_impl].add(c.pow_error(orient::pow(c.q, c.t)));
      pw.s[glm_impl].add(c.pow_error(orient::from_glm(glm::pow(g, c.t))));
    }
    lg.record<T>(sec, set.name, "log");
    rt.record<T>(sec, set.name, "exp(log q)");
    pw.record<T>(sec, set.name, "pow");
  }
}

template <class T> void nearest_rows(accuracy::report& r, std::size_t n) {
  auto& sec = r.at("nearest_rotation(M), to_quat_nearest(M)",
                   "tested: matrix <= 4 eps per element, quaternion <= 4 eps rotation, unit 1 eps, against the exact polar "
                   "factor of the given M (no DESIGN row)",
                   "no direct GLM or Eigen function (Eigen: SVD by hand)");
  for (const auto& set : ref::nearest_sets<T>(n)) {
    accuracy::trio el, rot, unit;
    for (const auto& c : set.cases) {
      el.s[orient_impl].add(c.matrix_error(orient::nearest_rotation(c.m)));
      const orient::quat<T> q = orient::to_quat_nearest(c.m);
      rot.s[orient_impl].add(c.error(q));
      unit.s[orient_impl].add(ref::unit_error(q));
    }
    el.record<T>(sec, set.name, "nearest_rotation element");
    rot.record<T>(sec, set.name, "to_quat_nearest rotation");
    unit.record<T>(sec, set.name, "to_quat_nearest unit");
  }
}

template <class T> void decompose_rows(accuracy::report& r, std::size_t n) {
  auto& sec =
      r.at("checked_decompose_trs(M)", "tested: rotation <= 4 eps, scale <= 1.5 eps relative, translation exact (no DESIGN row)",
           "GLM `decompose(M, scale, orientation, translation, skew, perspective)` (gtx/matrix_decompose; a refused "
           "decomposition counts as inf); Eigen has "
           "no TRS split");
  for (const auto& set : ref::decompose_sets<T>(n)) {
    accuracy::trio rot, sc;
    rot.present[glm_impl] = sc.present[glm_impl] = true;
    for (const auto& c : set.cases) {
      const auto d = orient::checked_decompose_trs(c.m);
      rot.s[orient_impl].add(d.ok() ? c.rotation(d.value.rotation) : std::numeric_limits<double>::infinity());
      sc.s[orient_impl].add(d.ok() ? c.scale(d.value.scale) : std::numeric_limits<double>::infinity());
      gvec3<T> scale, translation, skew;
      glm::vec<4, T, glm::defaultp> perspective;
      gquat<T> orientation;
      if (glm::decompose(orient::to_glm(c.m), scale, orientation, translation, skew, perspective)) {
        rot.s[glm_impl].add(c.rotation(orient::from_glm(orientation)));
        sc.s[glm_impl].add(c.scale(orient::from_glm(scale)));
      } else {
        rot.s[glm_impl].add(std::numeric_limits<double>::infinity());
        sc.s[glm_impl].add(std::numeric_limits<double>::infinity());
      }
    }
    rot.record<T>(sec, set.name, "rotation");
    sc.record<T>(sec, set.name, "scale (relative)");
  }
}

void foundation_rows(accuracy::report& r, std::size_t n) {
  to_quat_rows<float>(r, n), to_quat_rows<double>(r, n);
  to_mat3_rows<float>(r, n), to_mat3_rows<double>(r, n);
  rotate_rows<float>(r, n), rotate_rows<double>(r, n);
  two_vectors_rows<float>(r, n), two_vectors_rows<double>(r, n);
  to_rotation_vector_rows<float>(r, n), to_rotation_vector_rows<double>(r, n);
  from_rotation_vector_rows<float>(r, n), from_rotation_vector_rows<double>(r, n);
  angle_between_rows<float>(r, n), angle_between_rows<double>(r, n);
  from_axis_angle_rows<float>(r, n), from_axis_angle_rows<double>(r, n);
  normalize_rows<float>(r, n), normalize_rows<double>(r, n);
  exp_log_rows<float>(r, n), exp_log_rows<double>(r, n);
  // The polar-decomposition references iterate in 113-bit arithmetic: fewer samples keep the run short.
  nearest_rows<float>(r, n / 4), nearest_rows<double>(r, n / 4);
  decompose_rows<float>(r, n / 4), decompose_rows<double>(r, n / 4);
}

}  // namespace

ORIENT_ACCURACY_FAMILY(foundation_rows, 10, "Foundation: matrices, rotate, two vectors, exp/log, angles");
