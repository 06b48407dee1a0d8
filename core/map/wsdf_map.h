#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/map/cell_hash_table.h"
#include "core/map/grid_geometry.h"
#include "core/map/tiled_grid.h"
#include "core/map/wsdf_cell.h"
#include "core/matching/scan_residual_field.h"

namespace wsdf {

struct WsdfMapOptions {
  /// Cell edge length, metres.
  double resolution_m = 0.05;
  /// K: cells within this many cells (Euclidean, centre to centre) of a hit cell are updated.
  int update_radius_cells = 3;
  /// A cell's line is fitted to its own points when it has at least this many, else to the points of
  /// its 3×3 neighbourhood (paper §3.1.2); with fewer than two there, a line across the beam is used.
  int min_points_per_fit = 3;
  /// δ of the Deming regression (see FitDemingLine); 1 = orthogonal regression.
  double deming_error_variance_ratio = 1.0;
  WsdfWeightOptions weight;

  std::string Validate() const;
};

/// What one integration did.
struct WsdfIntegrationStats {
  std::size_t hit_cells = 0;           ///< Cells with at least one scan point.
  std::size_t own_fits = 0;            ///< Lines fitted to a cell's own points.
  std::size_t neighbourhood_fits = 0;  ///< Lines fitted to the 3×3 neighbourhood's points.
  std::size_t beam_normal_lines = 0;   ///< Isolated points: line across the beam.
  std::size_t cells_updated = 0;
  std::size_t updates_skipped = 0;  ///< Updates below r%·w_last_max.
};

/// Value and gradient of the field at a point.
struct WsdfSample {
  double distance_m = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  ///< dD/dp, metres per metre.
};

/// A weighted signed distance field (paper §3.1.2–3.1.3) at one resolution: each known cell holds the
/// weighted mean signed distance from its centre to the surface, positive on the sensor's side.
/// Sampled by bilinear interpolation of the four surrounding cell centres. Storage is tiled and grows
/// with the explored area. Not thread-safe: one writer, or any number of readers.
class WsdfMap final : public ScanResidualField {
 public:
  explicit WsdfMap(const WsdfMapOptions& options);

  /// Integrates one scan: `points_map` are the hits in the map frame, `ranges_m` their measured ranges
  /// (for the weight of eq. (1)), `sensor_origin_map` the sensor position in the map frame.
  WsdfIntegrationStats Integrate(std::span<const Eigen::Vector2d> points_map,
                                 std::span<const double> ranges_m, const Eigen::Vector2d& sensor_origin_map);

  /// Bilinear value and gradient; nullopt unless all four surrounding cells are known.
  std::optional<WsdfSample> Sample(const Eigen::Vector2d& point_map) const;

  bool Evaluate(const Eigen::Vector2d& point_map, double* residual, Eigen::Vector2d* gradient) const override;
  double UnknownResidual() const override { return truncation_m_; }

  /// The cell at `index`, or nullptr if its tile was never written.
  const WsdfCell* FindCell(const Eigen::Vector2i& index) const { return grid_.Find(index); }
  /// Every cell of the allocated tiles (known or not), for saving the map.
  const TiledGrid<WsdfCell>& cells() const { return grid_; }
  /// Sets one cell as saved (loading a saved map; never while integrating scans).
  void RestoreCell(const Eigen::Vector2i& index, const WsdfCell& cell) { grid_.At(index) = cell; }
  const GridGeometry& geometry() const { return geometry_; }
  const WsdfMapOptions& options() const { return options_; }
  std::size_t MemoryBytes() const { return grid_.MemoryBytes(); }
  std::size_t KnownCellCount() const;

 private:
  // The scan points that fall into one cell: a range of the points sorted by cell.
  struct HitCell {
    Eigen::Vector2i cell;
    std::size_t begin = 0;
    std::size_t end = 0;
  };
  // For a cell to update, the nearest hit cell of this scan (its line is the one used).
  struct UpdateCandidate {
    int squared_offset_cells = 0;
    std::size_t line_index = 0;
  };

  WsdfMapOptions options_;
  GridGeometry geometry_;
  double truncation_m_;                          // largest |distance| an update can write: (K + 1) cells
  std::vector<Eigen::Vector2i> update_offsets_;  // cell offsets within radius K
  TiledGrid<WsdfCell> grid_;
  // Scratch space of Integrate, kept so that a scan costs no allocation.
  std::vector<HitCell> scratch_hits_;
  CellHashTable<std::size_t> scratch_hit_of_cell_;
  CellHashTable<UpdateCandidate> scratch_candidates_;
};

}  // namespace wsdf
