#pragma once
/// @file
/// @brief A field stored in tiles allocated on first write; untouched space is one uniform value.

#include "eikon/engine/memory.hpp"
#include "eikon/engine/tiled_layout.hpp"

#include <algorithm>
#include <atomic>
#include <concepts>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace eikon::engine {

/// @brief An N-D field in tiles of B^N cells (TiledLayout). A tile is the
/// grid's uniform value until a value different from it is written there;
/// then it is allocated and dense. Memory is proportional to the tiles touched.
///
/// The same get/set-by-index interface as DenseGrid, so every solver runs on
/// it unchanged. Threads writing different cells of one tile at once use
/// getShared/setShared: a tile is allocated once, by an atomic compare-exchange.
/// fill() releases every tile.
///
/// @tparam T value type.
/// @tparam N dimensions, 2 to 4.
/// @tparam Log2T log2 of the tile side.
template <class T, int N, int Log2T = defaultTileLog2<N>>
class TiledGrid {
 public:
  using value_type = T;
  using LayoutType = TiledLayout<N, Log2T>;
  static constexpr int dims = N;
  template <class U>
  using Rebind = TiledGrid<U, N, Log2T>;

  explicit TiledGrid(const GridGeometry<N>& geometry, const T& initial = T{})
      : TiledGrid(LayoutType(geometry), initial) {}

  /// @throw eikon::ResourceError if even the tile table does not fit in memory.
  explicit TiledGrid(const LayoutType& layout, const T& initial = T{}) : layout_(layout), uniform_(initial) {
    checkAllocation(static_cast<double>(layout_.tileCount()) * sizeof(T*),
                    "the tile table of a " + shapeString<N>(layout_.shape()) + " tiled grid");
    tiles_ = std::make_unique<T*[]>(static_cast<std::size_t>(layout_.tileCount()));  // all nullptr
  }

  TiledGrid(const TiledGrid& other) : TiledGrid(other.layout_, other.uniform_) { copyTiles(other); }
  TiledGrid& operator=(const TiledGrid& other) {
    if (this != &other) {
      TiledGrid copy(other);
      swap(copy);
    }
    return *this;
  }
  TiledGrid(TiledGrid&& other) noexcept
      : layout_(other.layout_), uniform_(other.uniform_), tiles_(std::move(other.tiles_)),
        allocated_(other.allocated_.load()), chunks_(std::move(other.chunks_)),
        spareChunks_(std::move(other.spareChunks_)), chunkUsed_(other.chunkUsed_) {
    other.allocated_ = 0;
    other.chunkUsed_ = 0;
  }
  TiledGrid& operator=(TiledGrid&& other) noexcept {
    if (this != &other) {
      release();
      layout_ = other.layout_;
      uniform_ = other.uniform_;
      tiles_ = std::move(other.tiles_);
      allocated_ = other.allocated_.load();
      chunks_ = std::move(other.chunks_);
      spareChunks_ = std::move(other.spareChunks_);
      chunkUsed_ = other.chunkUsed_;
      other.allocated_ = 0;
      other.chunkUsed_ = 0;
    }
    return *this;
  }
  ~TiledGrid() = default;

  const LayoutType& layout() const { return layout_; }
  const GridGeometry<N>& geometry() const { return layout_.geometry(); }
  Index size() const { return layout_.indexSpace(); }

  /// A cell's value. Not while another thread may be allocating the cell's
  /// tile (its first write there): getShared().
  T get(Index i) const {
    const T* tile = tiles_[i >> LayoutType::tileBits];
    return tile ? tile[i & (LayoutType::tileCells - 1)] : uniform_;
  }

  /// Writes a cell. Not while another thread may be allocating the cell's
  /// tile or reading cells of it: setShared().
  void set(Index i, const T& v) {
    const Index t = i >> LayoutType::tileBits;
    T* tile = tiles_[t];
    if (!tile) {
      if constexpr (std::equality_comparable<T>) {
        if (v == uniform_) return;  // writing the uniform value changes nothing
      }
      tile = allocate(t);
    }
    tile[i & (LayoutType::tileCells - 1)] = v;
  }

  /// get() and set() for cells of tiles that other threads write at the same
  /// time (different cells, as parallel solvers do where their parts share a
  /// tile): the tile pointer is loaded with acquire, so the first writer's
  /// allocation is seen with the tile's uniform fill. get() and set() load it
  /// plainly, which single-threaded solvers keep (measured: the acquire load
  /// made tiled fmm and ufmm 10-40 % slower against dense, being a barrier to
  /// the compiler).
  T getShared(Index i) const {
    const T* tile = tileAt(i >> LayoutType::tileBits);
    return tile ? tile[i & (LayoutType::tileCells - 1)] : uniform_;
  }
  void setShared(Index i, const T& v) {
    const Index t = i >> LayoutType::tileBits;
    T* tile = tileAt(t);
    if (!tile) {
      if constexpr (std::equality_comparable<T>) {
        if (v == uniform_) return;  // writing the uniform value changes nothing
      }
      tile = allocate(t);
    }
    tile[i & (LayoutType::tileCells - 1)] = v;
  }

  /// get() and set() as relaxed atomic accesses to the cell (std::atomic_ref),
  /// for a cell that several threads of one parallel loop read and write; a
  /// tile is still allocated once, as by set(). T must suit std::atomic_ref.
  T getRelaxed(Index i) const {
    T* tile = tileAt(i >> LayoutType::tileBits);
    return tile ? std::atomic_ref<T>(tile[i & (LayoutType::tileCells - 1)]).load(std::memory_order_relaxed) : uniform_;
  }
  void setRelaxed(Index i, const T& v) {
    const Index t = i >> LayoutType::tileBits;
    T* tile = tileAt(t);
    if (!tile) {
      if (v == uniform_) return;
      tile = allocate(t);
    }
    std::atomic_ref<T>(tile[i & (LayoutType::tileCells - 1)]).store(v, std::memory_order_relaxed);
  }

  T get(const Coord<N>& cell) const { return get(layout_.indexOf(cell)); }
  void set(const Coord<N>& cell, const T& v) { set(layout_.indexOf(cell), v); }

  /// Every cell becomes @p v; every tile is released. The memory of released
  /// tiles is kept for the tiles allocated next (a solver's scratch grid is
  /// filled before every solve), and freed with the grid.
  void fill(const T& v) {
    if (tiles_) std::fill(tiles_.get(), tiles_.get() + layout_.tileCount(), nullptr);
    allocated_ = 0;
    spareChunks_.insert(spareChunks_.end(), std::make_move_iterator(chunks_.begin()), std::make_move_iterator(chunks_.end()));
    chunks_.clear();
    chunkUsed_ = 0;
    uniform_ = v;
  }

  /// The value of every unallocated tile.
  const T& uniformValue() const { return uniform_; }
  Index tileCount() const { return layout_.tileCount(); }
  Index allocatedTiles() const { return allocated_.load(std::memory_order_relaxed); }
  bool isAllocated(Index tile) const { return tileAt(tile) != nullptr; }
  /// The allocated tiles, in index order: the work list of a parallel loop.
  std::vector<Index> allocatedTileList() const {
    std::vector<Index> list;
    for (Index t = 0; t < layout_.tileCount(); ++t) {
      if (isAllocated(t)) list.push_back(t);
    }
    return list;
  }
  /// Values of an allocated tile (B^N, row-major inside the tile), or nullptr.
  const T* tileData(Index tile) const { return tileAt(tile); }

  /// Bytes held: the allocated tiles' chunks and the tile table.
  std::size_t bytes() const {
    return (chunks_.size() + spareChunks_.size()) * static_cast<std::size_t>(chunkTiles * LayoutType::tileCells) * sizeof(T) +
           static_cast<std::size_t>(layout_.tileCount()) * sizeof(T*);
  }

  void swap(TiledGrid& other) noexcept {
    std::swap(layout_, other.layout_);
    std::swap(uniform_, other.uniform_);
    std::swap(tiles_, other.tiles_);
    std::swap(chunks_, other.chunks_);
    std::swap(spareChunks_, other.spareChunks_);
    std::swap(chunkUsed_, other.chunkUsed_);
    const Index a = allocated_.load();
    allocated_ = other.allocated_.load();
    other.allocated_ = a;
  }

 private:
  // The tile's pointer, loaded with acquire: another thread may be allocating
  // it this moment (two blocks of a sweep, or pufmm's two halves, share a
  // tile), and a thread that sees the pointer must also see the tile filled
  // with the uniform value, cells of its own included. A plain load racing
  // with allocate()'s compare-exchange is a data race (ThreadSanitizer reports
  // it).
  T* tileAt(Index t) const { return std::atomic_ref<T*>(tiles_[t]).load(std::memory_order_acquire); }

  // Tiles come from chunks of several tiles: one malloc per chunk instead of
  // one per tile, and neighbouring tiles allocated together sit together.
  static constexpr Index chunkTiles = LayoutType::tileCells >= 4096 ? 4 : 4096 / LayoutType::tileCells * 4;

  T* takeSlot() {
    std::lock_guard<std::mutex> lock(chunkMutex_);
    if (chunkUsed_ == chunkTiles || chunks_.empty()) {
      if (!spareChunks_.empty()) {
        chunks_.push_back(std::move(spareChunks_.back()));
        spareChunks_.pop_back();
      } else {
        chunks_.emplace_back(new T[static_cast<std::size_t>(chunkTiles * LayoutType::tileCells)]);  // filled per tile
      }
      chunkUsed_ = 0;
    }
    return chunks_.back().get() + (chunkUsed_++) * LayoutType::tileCells;
  }

  T* allocate(Index t) {
    T* fresh = takeSlot();
    std::fill(fresh, fresh + LayoutType::tileCells, uniform_);
    T* expected = nullptr;
    if (std::atomic_ref<T*>(tiles_[t]).compare_exchange_strong(expected, fresh, std::memory_order_acq_rel)) {
      allocated_.fetch_add(1, std::memory_order_relaxed);
      return fresh;
    }
    return expected;  // another thread allocated it first; the slot stays unused
  }

  void copyTiles(const TiledGrid& other) {
    for (Index t = 0; t < layout_.tileCount(); ++t) {
      if (const T* src = other.tileData(t)) {
        T* dst = allocate(t);
        std::copy(src, src + LayoutType::tileCells, dst);
      }
    }
  }

  void release() {
    if (tiles_) {
      std::fill(tiles_.get(), tiles_.get() + layout_.tileCount(), nullptr);
    }
    chunks_.clear();
    spareChunks_.clear();
    chunkUsed_ = 0;
    allocated_ = 0;
  }

  LayoutType layout_;
  T uniform_;
  // Plain pointers: get/set load them plainly (the hot path of the serial
  // solvers), the shared variants with acquire (tileAt), and allocation
  // publishes a tile by compare-exchange through std::atomic_ref. A parallel
  // solver reads a cell another thread wrote only after a barrier; the shared
  // variants cover a tile that one thread allocates while others use it.
  std::unique_ptr<T*[]> tiles_;
  std::atomic<Index> allocated_{0};
  std::mutex chunkMutex_;
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::vector<std::unique_ptr<T[]>> spareChunks_;  // released by fill(), reused first
  Index chunkUsed_ = 0;
};

using TiledGrid2d = TiledGrid<double, 2>;
using TiledGrid3d = TiledGrid<double, 3>;
using TiledGrid4d = TiledGrid<double, 4>;
using TiledGrid2f = TiledGrid<float, 2>;
using TiledGrid3f = TiledGrid<float, 3>;
using TiledGrid4f = TiledGrid<float, 4>;

}  // namespace eikon::engine
