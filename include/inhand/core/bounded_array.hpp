// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A small array whose capacity is fixed at compile time (inline storage, no
/// heap) or, with inhand::Dynamic, a plain std::vector.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "inhand/core/types.hpp"

namespace inhand {

/// Sequence of at most @p Capacity elements stored inline. Growing it
/// (push_back, resize) is meant for model construction, not the control cycle;
/// exceeding the capacity throws std::length_error.
template <typename T, int Capacity>
class BoundedArray {
  static_assert(Capacity >= 0, "BoundedArray: Capacity must be >= 0 or inhand::Dynamic");

 public:
  using value_type = T;             ///< Element type.
  using iterator = T*;              ///< Mutable iterator (a pointer).
  using const_iterator = const T*;  ///< Constant iterator (a pointer).

  BoundedArray() = default;
  /// Creates @p n default-constructed elements.
  explicit BoundedArray(std::size_t n) { resize(n); }

  /// Number of elements.
  std::size_t size() const { return size_; }
  /// Compile-time capacity.
  static constexpr std::size_t capacity() { return static_cast<std::size_t>(Capacity); }
  /// True when there are no elements.
  bool empty() const { return size_ == 0; }

  /// Appends an element; throws std::length_error when full.
  void push_back(const T& value) {
    if (size_ >= capacity()) throw std::length_error("inhand::BoundedArray: capacity exceeded");
    data_[size_++] = value;
  }
  /// Sets the size to @p n; new elements are copies of @p value (pass an explicit
  /// value for Eigen types, whose default constructor leaves them uninitialised).
  /// Throws when n > capacity.
  void resize(std::size_t n, const T& value = T()) {
    if (n > capacity()) throw std::length_error("inhand::BoundedArray: capacity exceeded");
    for (std::size_t i = size_; i < n; ++i) data_[i] = value;
    size_ = n;
  }
  /// Removes all elements.
  void clear() { size_ = 0; }

  /// Element @p i (unchecked; i < size()).
  T& operator[](std::size_t i) { return data_[i]; }
  /// Element @p i (unchecked; i < size()).
  const T& operator[](std::size_t i) const { return data_[i]; }
  /// The last element (unchecked; not empty()).
  T& back() { return data_[size_ - 1]; }
  /// The last element (unchecked; not empty()).
  const T& back() const { return data_[size_ - 1]; }
  /// Start of the elements.
  T* begin() { return data_.data(); }
  /// One past the last element.
  T* end() { return data_.data() + size_; }
  /// Start of the elements.
  const T* begin() const { return data_.data(); }
  /// One past the last element.
  const T* end() const { return data_.data() + size_; }

 private:
  std::array<T, static_cast<std::size_t>(Capacity)> data_{};
  std::size_t size_ = 0;
};

/// Run-time capacity: a std::vector with the same interface.
template <typename T>
class BoundedArray<T, Dynamic> : public std::vector<T> {
 public:
  using std::vector<T>::vector;
};

/// Exactly @p N elements (std::array) or, for inhand::Dynamic, a std::vector.
template <typename T, int N>
struct FixedOrDynamicArrayImpl {
  using type = std::array<T, static_cast<std::size_t>(N)>;  ///< The fixed-size array.
};
/// Run-time size: a std::vector.
template <typename T>
struct FixedOrDynamicArrayImpl<T, Dynamic> {
  using type = std::vector<T>;  ///< The run-time-sized array.
};
/// std::array<T, N> when N is a compile-time number, std::vector<T> otherwise.
template <typename T, int N>
using FixedOrDynamicArray = typename FixedOrDynamicArrayImpl<T, N>::type;

}  // namespace inhand
