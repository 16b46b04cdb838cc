#pragma once
/// @file
/// @brief How the marching solvers (fmm, ufmm) reach cells: two access models
/// behind one set of calls, so that each solver's loop is written once.
///
/// - GenericMarch works on any grid through its layout (cell coordinates,
///   border checks, the grid's own get/set), with a state grid of the same
///   kind: tiled problems keep memory proportional to the tiles touched.
/// - PaddedMarch is the dense fast path. It copies the problem into a flat
///   array with a one-cell border ring (arrival +inf, 1/F², state), so that a
///   neighbour is one add of a constant offset, and the border and obstacles
///   are one state (`Border`) that is never queued and never known: no
///   coordinates, divisions or border tests in the hot loop. Keys are padded
///   indices; padding keeps the lexicographic order of cells, so ties in a
///   queue ordered by (arrival, key) are broken in the same order as with
///   plain indices, and both models give bitwise the same field.
///
/// Both evaluate the upwind update through upwindGather (local_update.hpp),
/// the one gather of upwind terms, which is what makes them agree to the bit.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/stencil.hpp"
#include "eikon/solvers/cell_state.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/problem.hpp"
#include "eikon/solvers/scratch.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <type_traits>
#include <vector>

namespace eikon::solvers {

/// Whether @p GridT is a dense grid (then the marching solvers use PaddedMarch).
using engine::isDenseGrid;

/// @brief Cell access through the grid's layout; for any grid. With
/// @p SharedTilesT, the arrival and state grids are read and written through
/// getShared/setShared (TiledGrid): for a solver whose threads write cells of
/// one tile at once (pufmm's halves where the cut crosses a tile).
template <class GridT, bool SharedTilesT = false>
class GenericMarch {
  template <class G>
  static auto load(const G& grid, engine::Index i) {
    if constexpr (SharedTilesT) {
      return grid.getShared(i);
    } else {
      return grid.get(i);
    }
  }
  template <class G, class V>
  static void store(G& grid, engine::Index i, const V& v) {
    if constexpr (SharedTilesT) {
      grid.setShared(i, v);
    } else {
      grid.set(i, v);
    }
  }

 public:
  static constexpr int n = GridT::dims;
  using Key = engine::Index;
  using Layout = typename GridT::LayoutType;
  using StateGrid = typename GridT::template Rebind<CellState>;

  /// A neighbour with its coordinates, which its update needs.
  struct Neighbour {
    Key index;
    engine::Coord<n> cell;
  };

  /// Binds the problem; @p arrival holds +inf everywhere.
  void begin(const GridT& speed, GridT& arrival) {
    speed_ = &speed;
    arrival_ = &arrival;
    layout_ = &speed.layout();
    state_ = &stateScratch_.get(*layout_, CellState::Far);
    invH2_ = inverseSquaredSpacing(*layout_);
  }

  Key keyOf(engine::Index index) const { return index; }
  CellState state(Key k) const { return load(*state_, k); }
  void setState(Key k, CellState s) { store(*state_, k, s); }
  double value(Key k) const { return static_cast<double>(load(*arrival_, k)); }
  void setValue(Key k, double t) { store(*arrival_, k, static_cast<typename GridT::value_type>(t)); }

  /// Marks each source cell Fixed, once, with the value solve() seeded in the
  /// arrival grid, and calls push(key, value) for it: how every march starts.
  template <class PushT>
  void seedSources(std::span<const Source> sources, PushT&& push) {
    for (const Source& s : sources) {
      const Key k = keyOf(s.index);
      if (state(k) == CellState::Fixed) continue;  // a duplicate: the grid holds the smaller value
      const double t = static_cast<double>(load(*arrival_, s.index));
      setState(k, CellState::Fixed);
      push(k, t);
    }
  }

  /// Calls fn(Neighbour) for each face neighbour that is neither frozen nor a
  /// source and has positive speed, in axis order, the lower side first.
  template <class FnT>
  void forEachOpenNeighbour(Key k, FnT&& fn) const {
    const engine::Coord<n> cell = layout_->cellOf(k);
    engine::forEachFaceNeighbour(*layout_, k, cell, [&](engine::Index j, const engine::Coord<n>& nbCell, int, int) {
      const CellState sj = load(*state_, j);
      if (sj == CellState::Frozen || sj == CellState::Fixed) return;
      if (!(static_cast<double>(speed_->get(j)) > 0.0)) return;
      fn(Neighbour{j, nbCell});
    });
  }
  /// Calls fn(Neighbour) for every face neighbour inside the grid, in axis
  /// order, the lower side first, whatever its state (see open()).
  template <class FnT>
  void forEachNeighbour(Key k, FnT&& fn) const {
    const engine::Coord<n> cell = layout_->cellOf(k);
    engine::forEachFaceNeighbour(*layout_, k, cell, [&](engine::Index j, const engine::Coord<n>& nbCell, int, int) {
      fn(Neighbour{j, nbCell});
    });
  }
  /// Whether forEachOpenNeighbour would pass @p nb.
  bool open(const Neighbour& nb) const {
    const CellState sj = load(*state_, nb.index);
    return sj != CellState::Frozen && sj != CellState::Fixed && static_cast<double>(speed_->get(nb.index)) > 0.0;
  }
  /// The cell's coordinate on the first (outermost) axis.
  std::int64_t outerCoord(Key k) const { return layout_->cellOf(k)[0]; }
  static Key neighbourKey(const Neighbour& nb) { return nb.index; }
  /// A hint that @p k will be accepted soon (nothing here).
  void prefetch(Key /*k*/) const {}

  /// The upwind update at @p nb from its frozen neighbours.
  double update(const Neighbour& nb, int order) const {
    auto value = [&](engine::Index j) { return static_cast<double>(load(*arrival_, j)); };
    auto known = [&](engine::Index j) { return load(*state_, j) == CellState::Frozen; };
    return upwindUpdate(*layout_, nb.index, nb.cell, static_cast<double>(speed_->get(nb.index)), invH2_, order,
                        value, known);
  }

  /// Leaves frozen cells and sources in the arrival grid; with @p clearQueued,
  /// sets queued (tentative) cells back to +inf. @p forEachQueued(fn) calls
  /// fn(key) for every key still queued (so an early stop costs the queue's
  /// size, not the grid's).
  template <class ForEachQueuedT>
  void finish(bool clearQueued, ForEachQueuedT&& forEachQueued) {
    if (!clearQueued) return;
    constexpr auto inf = std::numeric_limits<typename GridT::value_type>::infinity();
    forEachQueued([&](Key j) {
      if (load(*state_, j) == CellState::Narrow) store(*arrival_, j, inf);
    });
  }

  std::size_t bytes() const { return stateScratch_.bytes(); }

 private:
  const GridT* speed_ = nullptr;
  GridT* arrival_ = nullptr;
  const Layout* layout_ = nullptr;
  StateGrid* state_ = nullptr;
  std::array<double, n> invH2_{};
  Scratch<StateGrid> stateScratch_;
};

/// @brief Dense fast path: one flat padded array of cells (see the file comment).
///
/// A cell is 16 bytes, its arrival and 1/F² side by side, so that reading a
/// neighbour is one cache line, which matters most in 4-D, where neighbours
/// along the outer axes are far apart in memory. The state is encoded in the
/// second word: 1/F² > 0 while the cell can still be updated (Far while its
/// arrival is +inf, Narrow once finite); negative codes once it never will
/// be (frozen and source cells no longer need their speed; border and
/// obstacle cells never had one).
///
/// Periodic axes: the ring is two cells wide there, and its cells mirror the
/// cells one period away (the last two layers before the first, the first two
/// after the last) once those are frozen: the upwind gather reads a frozen
/// neighbour across the border where it reads any other, at no cost. Until
/// then a ring cell says `wrapCode`, and the listing of open neighbours,
/// finding it, steps on by one period (a branch taken only where the step
/// did not find an open cell). A cell of those layers is mirrored when it is
/// frozen; which layers a cell is in, per periodic axis, is a bit mask
/// computed from the key (layerMask: its padded coordinates by multiplication,
/// no division and no table, so freezing a cell reads no memory but its own).
template <class GridT>
class PaddedMarch {
 public:
  static constexpr int n = GridT::dims;
  using Key = engine::Index;
  using Neighbour = Key;

  void begin(const GridT& speed, GridT& arrival) {
    arrival_ = &arrival;
    shape_ = speed.layout().shape();
    std::int64_t total = 1;
    for (int a = n - 1; a >= 0; --a) {
      ring_[a] = speed.geometry().periodic(a) ? 2 : 1;
      stride_[a] = total;
      period_[a] = shape_[a] * total;
      total *= shape_[a] + 2 * ring_[a];
    }
    invH2_ = inverseSquaredSpacing(speed.layout());
    for (int a = 0; a + 1 < n; ++a) divider_[a] = Divider::of(stride_[a], total);
    cells_.assign(static_cast<std::size_t>(total), Cell{inf, borderCode});
    const auto* f = speed.data();
    Cell* cells = cells_.data();
    forEachRow([&](std::int64_t plain, std::int64_t padded, std::int64_t length) {
      for (std::int64_t x = 0; x < length; ++x) {
        const double fx = static_cast<double>(f[plain + x]);
        // The same expression as upwindUpdate's right-hand side, so the bits agree.
        if (fx > 0.0) cells[padded + x].rhs = 1.0 / (fx * fx);
      }
    });
    markWrapRing();
  }

  Key keyOf(engine::Index index) const {
    Key k = 0;
    std::int64_t plainStride = 1;
    for (int a = 1; a < n; ++a) plainStride *= shape_[a];
    for (int a = 0; a < n - 1; ++a) {
      const std::int64_t c = index / plainStride;
      index -= c * plainStride;
      k += (c + ring_[a]) * stride_[a];
      plainStride /= shape_[a + 1];
    }
    return k + index + ring_[n - 1];
  }

  CellState state(Key k) const {
    const Cell& c = cells_[static_cast<std::size_t>(k)];
    if (c.rhs > 0.0) return c.t < inf ? CellState::Narrow : CellState::Far;
    if (c.rhs == frozenCode) return CellState::Frozen;
    if (c.rhs == fixedCode) return CellState::Fixed;
    return borderState;
  }
  /// Narrow is implied by a finite arrival; Frozen and Fixed are written.
  void setState(Key k, CellState s) {
    if (s == CellState::Frozen) {
      cells_[static_cast<std::size_t>(k)].rhs = frozenCode;
      if (periodic_) [[unlikely]] mirror(k);
    }
    if (s == CellState::Fixed) cells_[static_cast<std::size_t>(k)].rhs = fixedCode;
  }
  double value(Key k) const { return cells_[static_cast<std::size_t>(k)].t; }
  void setValue(Key k, double t) { cells_[static_cast<std::size_t>(k)].t = t; }

  /// As GenericMarch::seedSources: sources Fixed with the seeded values, pushed once each.
  template <class PushT>
  void seedSources(std::span<const Source> sources, PushT&& push) {
    for (const Source& s : sources) {
      const Key k = keyOf(s.index);
      if (state(k) == CellState::Fixed) continue;
      const double t = static_cast<double>(arrival_->get(s.index));
      setValue(k, t);
      setState(k, CellState::Fixed);
      push(k, t);
    }
  }

  template <class FnT>
  void forEachOpenNeighbour(Key k, FnT&& fn) const {
    const Cell* c = cells_.data();
    for (int a = 0; a < n; ++a) {
      // A wrap cell (never open) sends the step on by a period: a branch
      // taken on periodic borders only, no load waiting on another.
      const Key lo = k - stride_[a];
      if (c[lo].rhs > 0.0) {
        fn(lo);
      } else if (c[lo].rhs == wrapCode) [[unlikely]] {
        if (c[lo + period_[a]].rhs > 0.0) fn(lo + period_[a]);
      }
      const Key hi = k + stride_[a];
      if (c[hi].rhs > 0.0) {
        fn(hi);
      } else if (c[hi].rhs == wrapCode) [[unlikely]] {
        if (c[hi - period_[a]].rhs > 0.0) fn(hi - period_[a]);
      }
    }
  }
  /// Calls fn(key) for all 2N face neighbours, border ring included (open() is false there).
  template <class FnT>
  void forEachNeighbour(Key k, FnT&& fn) const {
    // From the layer mask, not the ring cells, which another thread may be mirroring into.
    const unsigned m = periodic_ ? layerMask(k) : 0u;
    for (int a = 0; a < n; ++a) {
      fn(k - stride_[a] + ((m >> (4 * a)) & firstLayer ? period_[a] : 0));
      fn(k + stride_[a] - ((m >> (4 * a)) & lastLayer ? period_[a] : 0));
    }
  }
  /// Whether forEachOpenNeighbour would pass @p nb.
  bool open(Neighbour nb) const { return cells_[static_cast<std::size_t>(nb)].rhs > 0.0; }
  /// The first key of the cells at coordinate @p c0 (0 ≤ c0 ≤ extent) on the
  /// first axis: keys are ordered by that coordinate first.
  Key outerKey(std::int64_t c0) const { return (c0 + ring_[0]) * stride_[0]; }
  static Key neighbourKey(Neighbour nb) { return nb; }
  /// A hint that @p k will be accepted soon: fetches the lines of its face
  /// neighbours, which its acceptance updates. In 4-D these are far apart and
  /// the march is bound by memory latency; a queue that knows its next
  /// entries (ufmm's FIFO buckets) overlaps the misses this way.
  void prefetch(Key k) const {
    const Cell* c = cells_.data();
    for (int a = 0; a < n; ++a) {
      __builtin_prefetch(c + k - stride_[a], 1);
      __builtin_prefetch(c + k + stride_[a], 1);
    }
  }
  /// Keys run over [0, keyCount()).
  std::size_t keyCount() const { return cells_.size(); }

  /// The upwind update at @p j from its frozen neighbours (upwindGather).
  double update(Key j, int order) const {
    return upwindGather(Upwind{cells_.data(), j, stride_, invH2_}, order);
  }

  /// Copies the working values back; with @p clearQueued, queued cells become +inf.
  template <class ForEachQueuedT>
  void finish(bool clearQueued, ForEachQueuedT&& /*forEachQueued*/) {
    auto* out = arrival_->data();
    const Cell* cells = cells_.data();
    forEachRow([&](std::int64_t plain, std::int64_t padded, std::int64_t length) {
      for (std::int64_t x = 0; x < length; ++x) {
        const Cell& c = cells[padded + x];
        const bool queued = c.rhs > 0.0 && c.t < inf;
        out[plain + x] = static_cast<typename GridT::value_type>(clearQueued && queued ? inf : c.t);
      }
    });
  }

  std::size_t bytes() const {
    return cells_.capacity() * sizeof(Cell);
  }

 private:
  static constexpr double inf = std::numeric_limits<double>::infinity();
  static constexpr double frozenCode = -1.0;
  static constexpr double fixedCode = -2.0;
  static constexpr double borderCode = -inf;
  static constexpr double wrapCode = -3.0;  // a ring cell on a periodic axis: step on by one period
  /// What state() reports for border and obstacle cells: none of the solvers' states.
  static constexpr CellState borderState = static_cast<CellState>(4);

  struct Cell {
    double t;
    double rhs;
  };

  // The UpwindAccess of cell j: neighbours a stride away, frozen ones known;
  // the border ring makes every step inside the array (the second cell of a
  // side lies in it too, its first being a grid cell).
  struct Upwind {
    static constexpr int dims = n;
    const Cell* c;
    Key j;
    const std::array<std::int64_t, n>& stride;
    const std::array<double, n>& h2;
    double rhs() const { return c[j].rhs; }
    double invH2(int a) const { return h2[a]; }
    bool known(int a, int side, int steps) const { return c[j + steps * side * stride[a]].rhs == frozenCode; }
    double value(int a, int side, int steps) const { return c[j + steps * side * stride[a]].t; }
  };

  // Per periodic axis a, bits 4a.. of a cell's layer mask: in layer 0, 1, extent - 2, extent - 1.
  static constexpr unsigned firstLayer = 1, secondLayer = 2, secondLastLayer = 4, lastLayer = 8;

  // ⌊k / d⌋ for one padded stride d, by a multiplication: with m = ⌊(2⁶⁴ − 1)/d⌋ + 1,
  // ⌊k·m / 2⁶⁴⌋ = ⌊k/d⌋ while k·d < 2⁶⁴ (k·m/2⁶⁴ exceeds k/d by less than
  // k/2⁶⁴ < 1/d, and the fraction of k/d is at most 1 − 1/d). Keys and strides are
  // below the padded cell count, so that holds below 2³² cells; beyond, a plain division.
  struct Divider {
    __extension__ using Wide = unsigned __int128;
    std::uint64_t m = 0;
    std::int64_t d = 1;
    bool exact = false;
    static Divider of(std::int64_t d, std::int64_t total) {
      const auto ud = static_cast<std::uint64_t>(d);
      return {~std::uint64_t{0} / ud + 1, d, total < (std::int64_t{1} << 32)};
    }
    std::int64_t quotient(std::int64_t k) const {
      if (!exact) [[unlikely]] return k / d;
      return static_cast<std::int64_t>((static_cast<Wide>(static_cast<std::uint64_t>(k)) * m) >> 64);
    }
  };

  // Which periodic layers padded cell k lies in (see the layer bits above); 0 outside them.
  unsigned layerMask(Key k) const {
    unsigned m = 0;
    std::int64_t rest = k;
    for (int a = 0; a < n; ++a) {
      const std::int64_t c = a + 1 < n ? divider_[a].quotient(rest) : rest;  // padded coordinate
      rest -= c * stride_[a];
      if (ring_[a] != 2) continue;
      const std::int64_t g = c - 2, e = shape_[a];
      const unsigned bits = (g == 0 ? firstLayer : 0u) | (g == 1 ? secondLayer : 0u) |
                            (g == e - 2 ? secondLastLayer : 0u) | (g == e - 1 ? lastLayer : 0u);
      m |= bits << (4 * a);
    }
    return m;
  }

  // Copies frozen cell k into the ring cells that stand for it.
  void mirror(Key k) {
    const unsigned m = layerMask(k);
    if (m == 0) return;
    const Cell frozen = cells_[static_cast<std::size_t>(k)];
    for (int a = 0; a < n; ++a) {
      const unsigned bits = (m >> (4 * a)) & 15u;
      if (bits & (firstLayer | secondLayer)) cells_[static_cast<std::size_t>(k + period_[a])] = frozen;
      if (bits & (secondLastLayer | lastLayer)) cells_[static_cast<std::size_t>(k - period_[a])] = frozen;
    }
  }

  // The ring cells of periodic axes: those a step or two from a grid cell along that axis.
  void markWrapRing() {
    periodic_ = false;
    for (int a = 0; a < n; ++a) {
      if (ring_[a] == 1) continue;
      periodic_ = true;
      engine::Coord<n> c{};
      while (true) {  // every grid cell with c[a] == 0: its ring cells at -1, -2 and extent, extent + 1
        Key k = 0;
        for (int b = 0; b < n; ++b) k += (c[b] + ring_[b]) * stride_[b];
        for (const std::int64_t off : {-1, -2}) cells_[static_cast<std::size_t>(k + off * stride_[a])].rhs = wrapCode;
        for (const std::int64_t off : {0, 1}) cells_[static_cast<std::size_t>(k + period_[a] + off * stride_[a])].rhs = wrapCode;
        int b = n - 1;
        while (b >= 0 && (b == a || ++c[b] == shape_[b])) {
          if (b != a) c[b] = 0;
          --b;
        }
        if (b < 0) break;
      }
    }
  }

  // fn(first plain index, first padded index, length) for every row along the last axis.
  template <class FnT>
  void forEachRow(FnT&& fn) const {
    engine::Coord<n> c{};
    const std::int64_t length = shape_[n - 1];
    std::int64_t plain = 0;
    while (true) {
      std::int64_t padded = ring_[n - 1];
      for (int a = 0; a < n - 1; ++a) padded += (c[a] + ring_[a]) * stride_[a];
      fn(plain, padded, length);
      plain += length;
      int a = n - 2;
      while (a >= 0 && ++c[a] == shape_[a]) c[a--] = 0;
      if (a < 0) break;
    }
  }

  GridT* arrival_ = nullptr;
  engine::Coord<n> shape_{};
  std::array<std::int64_t, n> stride_{};
  std::array<std::int64_t, n> period_{};  // extent × stride: a step across a periodic border
  std::array<std::int64_t, n> ring_{};    // the ring's width: 2 on periodic axes, else 1
  std::array<Divider, n> divider_{};      // by stride_[a], a < n - 1 (layerMask)
  bool periodic_ = false;                 // any axis periodic: frozen cells of its layers are mirrored
  std::array<double, n> invH2_{};
  std::vector<Cell, engine::LargePageAllocator<Cell>> cells_;
};

/// The access model the marching solvers use for @p GridT.
template <class GridT, bool SharedTilesT = false>
using MarchAccess = std::conditional_t<isDenseGrid<GridT>, PaddedMarch<GridT>, GenericMarch<GridT, SharedTilesT>>;

}  // namespace eikon::solvers
