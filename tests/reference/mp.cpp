// The 113-bit reference's arithmetic (mp.hpp): each operation of ref::real forwards to
// boost::multiprecision::cpp_bin_float_quad. Compiled once, with IEEE floating-point semantics
// whatever the test build's flags (tests/CMakeLists.txt), so that every test translation unit
// shares one definition of the reference.
#include "reference/mp.hpp"

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <new>
#include <ostream>

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "the 113-bit reference must be compiled with IEEE semantics (-fno-fast-math)"
#endif

namespace ref::mp {

using impl = boost::multiprecision::cpp_bin_float_quad;

struct access {
  static_assert(sizeof(impl) <= sizeof(real::storage_), "ref::real's storage is too small");
  static_assert(alignof(real) % alignof(impl) == 0, "ref::real's storage is under-aligned");
  static_assert(std::is_trivially_destructible_v<impl>, "ref::real's destructor does nothing");

  static impl& get(real& r) noexcept { return *std::launder(reinterpret_cast<impl*>(r.storage_)); }
  static const impl& get(const real& r) noexcept { return *std::launder(reinterpret_cast<const impl*>(r.storage_)); }
  static real make(const impl& value) noexcept {
    real r{real::uninitialised{}};
    ::new (static_cast<void*>(r.storage_)) impl(value);
    return r;
  }
  static void construct(real& r, const impl& value) noexcept { ::new (static_cast<void*>(r.storage_)) impl(value); }
};

namespace {
const impl& v(const real& r) noexcept { return access::get(r); }
real make(const impl& value) noexcept { return access::make(value); }
}  // namespace

real::real() noexcept { access::construct(*this, impl(0)); }
real::real(const char* decimal) { access::construct(*this, impl(decimal)); }
real::real(const real& other) noexcept { access::construct(*this, v(other)); }
real& real::operator=(const real& other) noexcept {
  if (this != &other) access::get(*this) = v(other);
  return *this;
}
real real::from_long_double(long double value) noexcept { return make(impl(value)); }
real real::from_long_long(long long value) noexcept { return make(impl(value)); }
real real::from_unsigned_long_long(unsigned long long value) noexcept { return make(impl(value)); }

real::operator float() const { return static_cast<float>(v(*this)); }
real::operator double() const { return static_cast<double>(v(*this)); }
real::operator long double() const { return static_cast<long double>(v(*this)); }
real::operator long long() const { return static_cast<long long>(v(*this)); }

real& real::operator+=(const real& b) {
  access::get(*this) += v(b);
  return *this;
}
real& real::operator-=(const real& b) {
  access::get(*this) -= v(b);
  return *this;
}
real& real::operator*=(const real& b) {
  access::get(*this) *= v(b);
  return *this;
}
real& real::operator/=(const real& b) {
  access::get(*this) /= v(b);
  return *this;
}

real operator+(const real& a, const real& b) { return make(v(a) + v(b)); }
real operator-(const real& a, const real& b) { return make(v(a) - v(b)); }
real operator*(const real& a, const real& b) { return make(v(a) * v(b)); }
real operator/(const real& a, const real& b) { return make(v(a) / v(b)); }
real operator-(const real& a) { return make(-v(a)); }
bool operator==(const real& a, const real& b) { return v(a) == v(b); }
bool operator<(const real& a, const real& b) { return v(a) < v(b); }
std::ostream& operator<<(std::ostream& out, const real& x) {
  return out << v(x).str(std::numeric_limits<impl>::max_digits10, std::ios_base::scientific);
}

namespace bmp = boost::multiprecision;
real abs(const real& x) { return make(bmp::abs(v(x))); }
real fabs(const real& x) { return make(bmp::fabs(v(x))); }
real sqrt(const real& x) { return make(bmp::sqrt(v(x))); }
real cbrt(const real& x) { return make(bmp::cbrt(v(x))); }
real sin(const real& x) { return make(bmp::sin(v(x))); }
real cos(const real& x) { return make(bmp::cos(v(x))); }
real tan(const real& x) { return make(bmp::tan(v(x))); }
real asin(const real& x) { return make(bmp::asin(v(x))); }
real acos(const real& x) { return make(bmp::acos(v(x))); }
real atan(const real& x) { return make(bmp::atan(v(x))); }
real atan2(const real& y, const real& x) { return make(bmp::atan2(v(y), v(x))); }
real exp(const real& x) { return make(bmp::exp(v(x))); }
real log(const real& x) { return make(bmp::log(v(x))); }
real log2(const real& x) { return make(bmp::log2(v(x))); }
real log10(const real& x) { return make(bmp::log10(v(x))); }
real pow(const real& x, const real& y) { return make(bmp::pow(v(x), v(y))); }
real hypot(const real& x, const real& y) { return make(bmp::hypot(v(x), v(y))); }
real floor(const real& x) { return make(bmp::floor(v(x))); }
real ceil(const real& x) { return make(bmp::ceil(v(x))); }
real trunc(const real& x) { return make(bmp::trunc(v(x))); }
real round(const real& x) { return make(bmp::round(v(x))); }
real fmod(const real& x, const real& y) { return make(bmp::fmod(v(x), v(y))); }
real ldexp(const real& x, int e) { return make(bmp::ldexp(v(x), e)); }
real frexp(const real& x, int* e) { return make(bmp::frexp(v(x), e)); }
real copysign(const real& x, const real& y) { return make(bmp::copysign(v(x), v(y))); }
bool signbit(const real& x) { return bmp::signbit(v(x)) != 0; }
bool isnan(const real& x) { return (bmp::isnan)(v(x)); }
bool isinf(const real& x) { return (bmp::isinf)(v(x)); }
bool isfinite(const real& x) { return (bmp::isfinite)(v(x)); }

}  // namespace ref::mp

namespace ref {
// Parsed from a decimal string rather than taken from boost::math::constants: with g++ in gnu++
// mode Boost detects __float128 and builds that constant from a __float128 literal, which needs
// libquadmath at link time (undefined isnanq, frexpq, ...).
real pi() {
  static const real value("3.14159265358979323846264338327950288419716939937510582097494459");
  return value;
}
}  // namespace ref
