#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace wsdf {

/// A 2D grid of `Cell`s that grows with the explored area: cells live in square tiles of
/// `kTileSize` × `kTileSize` allocated on first write; an index of tile pointers spans the bounding box
/// of the allocated tiles (8 bytes per tile of 1024 cells), so memory is proportional to the area
/// actually touched, and a lookup is two array indexings. Cells of unallocated tiles read as `Cell{}`.
/// Not thread-safe; readers may run concurrently when nobody writes.
template <typename Cell>
class TiledGrid {
 public:
  static constexpr int kTileBits = 5;
  static constexpr int kTileSize = 1 << kTileBits;
  static constexpr int kCellsPerTile = kTileSize * kTileSize;

  /// The cell if its tile exists, else nullptr. Never allocates.
  const Cell* Find(const Eigen::Vector2i& cell) const {
    const Tile* tile = FindTile(TileOf(cell));
    return tile == nullptr ? nullptr : &(*tile)[CellOffset(cell)];
  }

  /// The four cells base + {(0,0), (1,0), (0,1), (1,1)} (nullptr where a tile is missing), with one tile
  /// lookup when the block lies inside one tile (the common case, for bilinear interpolation).
  void FindBlock2x2(const Eigen::Vector2i& base, std::array<const Cell*, 4>* cells) const {
    const int lx = base.x() & (kTileSize - 1), ly = base.y() & (kTileSize - 1);
    if (lx < kTileSize - 1 && ly < kTileSize - 1) {
      const Tile* tile = FindTile(TileOf(base));
      if (tile == nullptr) {
        cells->fill(nullptr);
        return;
      }
      const Cell* c = &(*tile)[CellOffset(base)];
      *cells = {c, c + 1, c + kTileSize, c + kTileSize + 1};
      return;
    }
    *cells = {Find(base), Find(base + Eigen::Vector2i(1, 0)), Find(base + Eigen::Vector2i(0, 1)),
              Find(base + Eigen::Vector2i(1, 1))};
  }

  /// The cell, allocating its tile (cells default-constructed) if needed.
  Cell& At(const Eigen::Vector2i& cell) {
    const Eigen::Vector2i tile_index = TileOf(cell);
    if (!Contains(tile_index)) GrowToInclude(tile_index);
    std::unique_ptr<Tile>& tile = index_[Slot(tile_index)];
    if (tile == nullptr) {
      tile = std::make_unique<Tile>();
      ++tile_count_;
    }
    return (*tile)[CellOffset(cell)];
  }

  std::size_t tile_count() const { return tile_count_; }
  /// Bytes held by tiles and the tile index.
  std::size_t MemoryBytes() const {
    return tile_count_ * sizeof(Tile) + index_.capacity() * sizeof(std::unique_ptr<Tile>);
  }

  /// Calls `visit(cell_index, cell)` for every cell of every allocated tile.
  template <typename Visitor>
  void ForEachCell(Visitor&& visit) const {
    for (int ty = 0; ty < tiles_extent_.y(); ++ty) {
      for (int tx = 0; tx < tiles_extent_.x(); ++tx) {
        const Tile* tile = index_[static_cast<std::size_t>(ty * tiles_extent_.x() + tx)].get();
        if (tile == nullptr) continue;
        const Eigen::Vector2i first = (tiles_origin_ + Eigen::Vector2i(tx, ty)) * kTileSize;
        for (int i = 0; i < kCellsPerTile; ++i) {
          visit(Eigen::Vector2i(first.x() + (i & (kTileSize - 1)), first.y() + (i >> kTileBits)),
                (*tile)[static_cast<std::size_t>(i)]);
        }
      }
    }
  }

  /// Inclusive cell bounds of the allocated tiles; false when the grid is empty.
  bool Bounds(Eigen::Vector2i* min_cell, Eigen::Vector2i* max_cell) const {
    if (tile_count_ == 0) return false;
    Eigen::Vector2i min_tile = Eigen::Vector2i::Constant(std::numeric_limits<int>::max());
    Eigen::Vector2i max_tile = Eigen::Vector2i::Constant(std::numeric_limits<int>::min());
    for (int ty = 0; ty < tiles_extent_.y(); ++ty) {
      for (int tx = 0; tx < tiles_extent_.x(); ++tx) {
        if (index_[static_cast<std::size_t>(ty * tiles_extent_.x() + tx)] == nullptr) continue;
        const Eigen::Vector2i tile = tiles_origin_ + Eigen::Vector2i(tx, ty);
        min_tile = min_tile.cwiseMin(tile);
        max_tile = max_tile.cwiseMax(tile);
      }
    }
    *min_cell = min_tile * kTileSize;
    *max_cell = (max_tile + Eigen::Vector2i::Ones()) * kTileSize - Eigen::Vector2i::Ones();
    return true;
  }

 private:
  using Tile = std::array<Cell, kCellsPerTile>;

  static Eigen::Vector2i TileOf(const Eigen::Vector2i& cell) {
    return Eigen::Vector2i(cell.x() >> kTileBits, cell.y() >> kTileBits);  // arithmetic shift = floor
  }
  static std::size_t CellOffset(const Eigen::Vector2i& cell) {
    return static_cast<std::size_t>(((cell.y() & (kTileSize - 1)) << kTileBits) |
                                    (cell.x() & (kTileSize - 1)));
  }
  bool Contains(const Eigen::Vector2i& tile) const {
    const Eigen::Vector2i local = tile - tiles_origin_;
    return local.x() >= 0 && local.y() >= 0 && local.x() < tiles_extent_.x() && local.y() < tiles_extent_.y();
  }
  std::size_t Slot(const Eigen::Vector2i& tile) const {
    const Eigen::Vector2i local = tile - tiles_origin_;
    return static_cast<std::size_t>(local.y() * tiles_extent_.x() + local.x());
  }
  const Tile* FindTile(const Eigen::Vector2i& tile) const {
    return Contains(tile) ? index_[Slot(tile)].get() : nullptr;
  }

  // Re-lays the index over a box that includes `tile`, with slack so that growth is amortised.
  void GrowToInclude(const Eigen::Vector2i& tile) {
    constexpr int kSlackTiles = 4;
    Eigen::Vector2i new_min = tile, new_max = tile;
    if (tiles_extent_.x() > 0) {
      new_min = new_min.cwiseMin(tiles_origin_);
      new_max = new_max.cwiseMax(tiles_origin_ + tiles_extent_ - Eigen::Vector2i::Ones());
    }
    new_min -= Eigen::Vector2i::Constant(kSlackTiles);
    new_max += Eigen::Vector2i::Constant(kSlackTiles);
    const Eigen::Vector2i new_extent = new_max - new_min + Eigen::Vector2i::Ones();
    std::vector<std::unique_ptr<Tile>> new_index(static_cast<std::size_t>(new_extent.x() * new_extent.y()));
    for (int ty = 0; ty < tiles_extent_.y(); ++ty) {
      for (int tx = 0; tx < tiles_extent_.x(); ++tx) {
        const Eigen::Vector2i local = tiles_origin_ + Eigen::Vector2i(tx, ty) - new_min;
        new_index[static_cast<std::size_t>(local.y() * new_extent.x() + local.x())] =
            std::move(index_[static_cast<std::size_t>(ty * tiles_extent_.x() + tx)]);
      }
    }
    index_ = std::move(new_index);
    tiles_origin_ = new_min;
    tiles_extent_ = new_extent;
    assert(Contains(tile));
  }

  std::vector<std::unique_ptr<Tile>> index_;
  Eigen::Vector2i tiles_origin_ = Eigen::Vector2i::Zero();
  Eigen::Vector2i tiles_extent_ = Eigen::Vector2i::Zero();
  std::size_t tile_count_ = 0;
};

}  // namespace wsdf
