// orient/detail/ranges.hpp: uniform access to the contiguous ranges the estimation functions
// (mean.hpp, align_vectors.hpp) accept: anything std::data and std::size apply to (std::vector,
// std::array, C arrays, std::initializer_list, std::span), and aggregates with `data` and `size`
// data members (orient::batch::span).
#pragma once

#include <cstddef>
#include <string_view>  // std::data, std::size (also declared there; <iterator> would bring in the stream iterators)
#include <type_traits>

#include "platform.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
namespace detail {

template <class R> constexpr auto range_data(const R& r, int) noexcept -> decltype(std::data(r)) { return std::data(r); }
template <class R> constexpr auto range_data(const R& r, long) noexcept -> decltype(r.data + 0) { return r.data; }
template <class R> constexpr auto range_size(const R& r, int) noexcept -> decltype(static_cast<std::size_t>(std::size(r))) {
  return static_cast<std::size_t>(std::size(r));
}
template <class R> constexpr auto range_size(const R& r, long) noexcept -> decltype(static_cast<std::size_t>(r.size)) {
  return static_cast<std::size_t>(r.size);
}

/// A pointer to the first element of the contiguous range r, and its element count.
template <class R> constexpr auto data_of(const R& r) noexcept { return range_data(r, 0); }
template <class R> constexpr std::size_t size_of(const R& r) noexcept { return range_size(r, 0); }

/// The element type of the range R, without const.
template <class R>
using range_element_t = std::remove_cv_t<std::remove_pointer_t<decltype(range_data(std::declval<const R&>(), 0))>>;

}  // namespace detail
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
