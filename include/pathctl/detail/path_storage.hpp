// SPDX-License-Identifier: MIT
// pathctl::detail - where a BasicPolyline keeps its arrays: on the heap
// (std::vector, Polyline) or inline with a fixed capacity (StaticPolyline,
// firmware: no heap).
#pragma once

#include <vector>

#include "pathctl/core/types.hpp"

namespace pathctl {
namespace detail {

/// A vector-like array of fixed capacity Cap stored inline (no heap). Only
/// the members that BasicPolyline uses; callers check capacity() first.
template <class T, Index Cap>
class FixedArray {
 public:
  /// Number of elements.
  Index size() const noexcept { return n_; }
  /// Fixed capacity.
  static constexpr Index capacity() noexcept { return Cap; }
  /// True when there is no element.
  bool empty() const noexcept { return n_ == 0; }
  /// Remove every element.
  void clear() noexcept { n_ = 0; }
  /// No-op: the capacity is fixed.
  void reserve(Index) noexcept {}
  /// Set the size to n (<= Cap; larger values are cut to Cap).
  void resize(Index n) noexcept { n_ = n < Cap ? n : Cap; }
  /// Append; ignored when full (callers check the capacity first).
  void push_back(const T& v) noexcept {
    if (n_ < Cap) data_[n_++] = v;
  }
  /// Element i.
  T& operator[](Index i) noexcept { return data_[i]; }
  /// Element i.
  const T& operator[](Index i) const noexcept { return data_[i]; }
  /// Last element. Requires !empty().
  T& back() noexcept { return data_[n_ - 1]; }
  /// Last element. Requires !empty().
  const T& back() const noexcept { return data_[n_ - 1]; }
  /// First element.
  const T* begin() const noexcept { return data_; }
  /// One past the last element.
  const T* end() const noexcept { return data_ + n_; }

 private:
  T data_[Cap > 0 ? Cap : 1]{};
  Index n_{0};
};

/// Storage of Polyline: growable std::vector arrays (unbounded capacity).
struct HeapStorage {
  /// Array type for elements T; the capacity hint is unused.
  template <class T, Index Cap>
  using array = std::vector<T>;
  /// 0: no fixed capacity.
  static constexpr Index capacity = 0;
};

/// Storage of StaticPolyline: inline arrays for at most N vertices.
template <Index N>
struct FixedStorage {
  static_assert(N >= 2, "pathctl: a StaticPolyline needs room for at least two vertices");
  /// Array type for elements T with capacity Cap.
  template <class T, Index Cap>
  using array = FixedArray<T, Cap>;
  /// Most vertices a path can hold.
  static constexpr Index capacity = N;
};

}  // namespace detail
}  // namespace pathctl
