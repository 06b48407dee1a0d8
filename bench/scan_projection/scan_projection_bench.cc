// A 28,800-point RS-16 frame (16 rings × 1800 azimuths, 10 Hz) → 2D scan, in both modes, with and without
// de-skew against an OdometryIntegrator filled at 100 Hz (the daemon's motion source). Target: ≤ 2 ms.
#include <cmath>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/odometry/odometry_integrator.h"
#include "core/scan_projection/scan_projector.h"

namespace wsdf {
namespace {

const SensorTime kFrameStamp = SensorTimeFromSeconds(1.7e9);

/// Points of a 20 m × 12 m room with the sensor off-centre, 0.5 m above the floor.
std::vector<TimedPoint3d> RoomFrame() {
  std::vector<TimedPoint3d> points;
  points.reserve(16 * 1800);
  for (int a = 0; a < 1800; ++a) {
    const double azimuth = a * 0.2 * std::numbers::pi / 180.0;
    const double c = std::cos(azimuth), s = std::sin(azimuth);
    const double wall_m = std::min(std::abs((c > 0 ? 12.0 : 8.0) / c), std::abs((s > 0 ? 5.0 : 7.0) / s));
    for (int ring = 0; ring < 16; ++ring) {
      const double elevation = (-15.0 + 2.0 * ring) * std::numbers::pi / 180.0;
      const double horizontal_m = elevation < 0 ? std::min(wall_m, 0.5 / std::tan(-elevation)) : wall_m;
      points.push_back(TimedPoint3d{static_cast<float>(horizontal_m * c),
                                    static_cast<float>(horizontal_m * s),
                                    static_cast<float>(horizontal_m * std::tan(elevation)),
                                    static_cast<std::uint16_t>(ring), static_cast<float>(a * 0.1 / 1800.0)});
    }
  }
  return points;
}

/// An integrator that has seen 1 s of driving at 1 m/s while turning at 1 rad/s around the frame.
odometry::OdometryIntegrator TurningIntegrator() {
  odometry::OdometryIntegrator integrator{odometry::OdometryIntegratorOptions{}};
  for (int k = 0; k <= 100; ++k) {
    integrator.AddWheelVelocity(
        kFrameStamp - std::chrono::milliseconds(500) + std::chrono::milliseconds(10 * k),
        odometry::BodyVelocity{1.0, 1.0});
  }
  return integrator;
}

void Run(benchmark::State& state, ProjectionMode mode, bool deskew) {
  ScanProjectionOptions options;
  options.mode = mode;
  options.mount.z_m = 0.5;
  const ScanProjector projector(options);
  const std::vector<TimedPoint3d> points = RoomFrame();
  const odometry::OdometryIntegrator integrator = TurningIntegrator();
  const MotionModel motion = [&integrator](SensorTime t) { return integrator.PoseAt(t); };
  ScanProjectionStats stats;
  for (auto _ : state) {
    LaserScan scan = projector.Project(points, kFrameStamp, deskew ? &motion : nullptr, &stats);
    benchmark::DoNotOptimize(scan.ranges_m.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
  state.counters["binned"] = static_cast<double>(stats.binned);
  state.counters["deskewed"] = static_cast<double>(stats.deskewed);
}

void BM_RingSelection(benchmark::State& state) { Run(state, ProjectionMode::kRingSelection, false); }
void BM_RingSelectionDeskew(benchmark::State& state) { Run(state, ProjectionMode::kRingSelection, true); }
void BM_HeightBand(benchmark::State& state) { Run(state, ProjectionMode::kHeightBand, false); }
void BM_HeightBandDeskew(benchmark::State& state) { Run(state, ProjectionMode::kHeightBand, true); }

BENCHMARK(BM_RingSelection)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RingSelectionDeskew)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HeightBand)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HeightBandDeskew)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace wsdf

BENCHMARK_MAIN();
