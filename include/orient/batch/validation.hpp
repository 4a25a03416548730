/// \file
/// orient/batch/validation.hpp: validate(out, inputs...), the check of one batch call's views
/// (sizes and overlaps, orient/batch/views.hpp's preconditions) in every build, for views that come
/// from untrusted code; the batch operations themselves do not check (debug builds assert sizes).
#pragma once

#include <cstddef>
#include <cstdint>

#include "views.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
namespace batch {
namespace detail {

// ---- overlap check (validate) ---------------------------------------------------------------------

struct byte_range {
  std::uintptr_t begin, end;
};

template <class V> void ranges_of(const V& v, std::size_t n, byte_range* r, std::size_t& count) noexcept {
  for (std::size_t k = 0; k < access<V>::arrays; ++k) {
    const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(access<V>::array(v, k));
    r[count++] = {b, b + n * access<V>::element_bytes};
  }
}

inline bool overlaps(const byte_range& a, const byte_range& b) noexcept { return a.begin < b.end && b.begin < a.end; }
inline bool same(const byte_range& a, const byte_range& b) noexcept { return a.begin == b.begin && a.end == b.end; }

}  // namespace detail

// ---- validation -----------------------------------------------------------------------------------

/// Checks one call's views: view_error::size_mismatch unless all have out's size; view_error::overlap
/// when an output array overlaps an input array without being exactly it (same start, same size),
/// or overlaps another output array. Pass the output view(s) first, as in the call.
/// Example: `if (batch::validate(out, a, b) == batch::view_error::ok) batch::multiply(a, b, out);`
/// \param out the output view of the call
/// \param in the input views of the call
/// \return view_error::ok, view_error::size_mismatch or view_error::overlap
template <class Out, class... In> inline view_error validate(const Out& out, const In&... in) noexcept {
  const std::size_t n = out.size;
  if (!((in.size == n) && ...)) return view_error::size_mismatch;
  detail::byte_range outs[9], ins[9 * (sizeof...(In) + 1)];
  std::size_t n_out = 0, n_in = 0;
  detail::ranges_of(out, n, outs, n_out);
  (detail::ranges_of(in, n, ins, n_in), ...);
  if (n == 0) return view_error::ok;
  for (std::size_t a = 0; a < n_out; ++a) {
    for (std::size_t b = a + 1; b < n_out; ++b)
      if (detail::overlaps(outs[a], outs[b])) return view_error::overlap;
    for (std::size_t b = 0; b < n_in; ++b)
      if (detail::overlaps(outs[a], ins[b]) && !detail::same(outs[a], ins[b])) return view_error::overlap;
  }
  return view_error::ok;
}

}  // namespace batch
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
