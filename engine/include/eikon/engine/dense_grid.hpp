#pragma once
/// @file
/// @brief A field stored densely, one value per cell.

#include "eikon/engine/dense_layout.hpp"
#include "eikon/engine/large_page_allocator.hpp"
#include "eikon/engine/memory.hpp"

#include <algorithm>
#include <new>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace eikon::engine {

/// @brief One value per cell of an N-D grid, in row-major order.
///
/// A grid is a single field (speed, arrival time, per-cell solver state): the
/// solver keeps its scratch in grids of its own (`Rebind<U>`), never inside the
/// grids it is given, so concurrent solves on one speed field are safe.
///
/// @tparam T value type (double for fields; solvers rebind to their state types).
/// @tparam N dimensions, 2 to 4.
template <class T, int N>
class DenseGrid {
 public:
  using value_type = T;
  using LayoutType = DenseLayout<N>;
  static constexpr int dims = N;
  template <class U>
  using Rebind = DenseGrid<U, N>;

  /// @throw eikon::ResourceError if the values do not fit in physical memory.
  explicit DenseGrid(const GridGeometry<N>& geometry, const T& initial = T{})
      : DenseGrid(LayoutType(geometry), initial) {}

  explicit DenseGrid(const LayoutType& layout, const T& initial = T{}) : layout_(layout) {
    const double bytes = static_cast<double>(layout_.indexSpace()) * sizeof(T);
    const std::string what =
        "a " + shapeString<N>(layout_.shape()) + " grid of " + std::to_string(sizeof(T)) + "-byte values";
    checkAllocation(bytes, what);
    try {
      values_.assign(static_cast<std::size_t>(layout_.indexSpace()), initial);
    } catch (const std::bad_alloc&) {
      throw ResourceError(what + " (" + formatBytes(bytes) + ") could not be allocated");
    }
    data_ = values_.data();
  }

  /// @brief A grid over values its caller owns (a NumPy array, a mapped file):
  /// no allocation, no copy, the same solver code as an owning grid.
  /// @param values layout.indexSpace() values in row-major order; they must
  ///        outlive the grid (and whatever it is moved into). Copies of a
  ///        borrowing grid own their values; a const grid over read-only
  ///        memory is the caller's to keep const.
  static DenseGrid borrow(const LayoutType& layout, T* values) { return DenseGrid(BorrowTag{}, layout, values); }

  DenseGrid(const DenseGrid& other)
      : layout_(other.layout_), values_(other.data_, other.data_ + other.size()), data_(values_.data()) {}
  DenseGrid(DenseGrid&& other) noexcept
      : layout_(std::move(other.layout_)), values_(std::move(other.values_)), data_(other.data_) {
    other.data_ = other.values_.data();
  }
  DenseGrid& operator=(const DenseGrid& other) {
    if (this != &other) *this = DenseGrid(other);
    return *this;
  }
  DenseGrid& operator=(DenseGrid&& other) noexcept {
    layout_ = std::move(other.layout_);
    values_ = std::move(other.values_);
    data_ = other.data_;
    other.data_ = other.values_.data();
    return *this;
  }
  ~DenseGrid() = default;

  /// Whether the values are the caller's (borrow) rather than the grid's own.
  bool borrowed() const { return data_ != values_.data(); }

  const LayoutType& layout() const { return layout_; }
  const GridGeometry<N>& geometry() const { return layout_.geometry(); }
  Index size() const { return layout_.indexSpace(); }
  std::size_t bytes() const { return static_cast<std::size_t>(size()) * sizeof(T); }

  T get(Index i) const { return data_[i]; }
  void set(Index i, const T& v) { data_[i] = v; }
  T& operator[](Index i) { return data_[i]; }
  const T& operator[](Index i) const { return data_[i]; }

  /// Bounds-checked access by cell.
  /// @throw eikon::InvalidArgument if @p cell is outside the grid.
  const T& at(const Coord<N>& cell) const { return data_[checkedIndex(cell)]; }
  T& at(const Coord<N>& cell) { return data_[checkedIndex(cell)]; }

  void fill(const T& v) { std::fill(data_, data_ + size(), v); }

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::span<T> values() { return {data_, static_cast<std::size_t>(size())}; }
  std::span<const T> values() const { return {data_, static_cast<std::size_t>(size())}; }

 private:
  std::size_t checkedIndex(const Coord<N>& cell) const {
    if (!layout_.geometry().contains(cell)) {
      throw InvalidArgument("cell " + toString<N>(cell) + " is outside the " +
                            shapeString<N>(layout_.shape()) + " grid");
    }
    return static_cast<std::size_t>(layout_.indexOf(cell));
  }

  struct BorrowTag {};  // keeps borrow's constructor apart from (layout, initial value 0)
  DenseGrid(BorrowTag /*tag*/, const LayoutType& layout, T* values) : layout_(layout), data_(values) {}

  LayoutType layout_;
  std::vector<T, LargePageAllocator<T>> values_;
  T* data_ = nullptr;  // values_.data(), or the borrowed values
};

using DenseGrid2d = DenseGrid<double, 2>;
using DenseGrid3d = DenseGrid<double, 3>;
using DenseGrid4d = DenseGrid<double, 4>;
using DenseGrid2f = DenseGrid<float, 2>;
using DenseGrid3f = DenseGrid<float, 3>;
using DenseGrid4f = DenseGrid<float, 4>;

/// @brief Whether @p GridT is a DenseGrid (of any value type and dimension).
/// For code that takes a dense fast path or reports tiles only for tiled grids.
template <class GridT>
inline constexpr bool isDenseGrid = std::is_same_v<GridT, DenseGrid<typename GridT::value_type, GridT::dims>>;

}  // namespace eikon::engine
