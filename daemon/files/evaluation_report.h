#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/evaluation/ate_metric.h"
#include "core/evaluation/relations_metric.h"

namespace wsdf {

/// Human-readable and JSON renderings of the evaluation results, for wsdf-eval and the benchmark
/// scripts. Free functions; thread-safe. Units: metres, degrees (squared: m², deg²).

/// A table of the relations metric: one block for all relations and one for the long ones, with a
/// second column for `baseline` (e.g. raw odometry) when given.
std::string FormatRelationsReport(const RelationsMetricResult& result, const RelationsMetricOptions& options,
                                  const std::optional<RelationsMetricResult>& baseline = std::nullopt);

/// JSON object {"options": {...}, "estimate": {"all": {...}, "long": {...}}, "baseline": {...}}; each
/// subset has matched, unmatched and the four error summaries (count, mean, std, rmse, median, min, max).
nlohmann::json RelationsReportToJson(const RelationsMetricResult& result,
                                     const RelationsMetricOptions& options,
                                     const std::optional<RelationsMetricResult>& baseline = std::nullopt);

/// A table of the ATE result (matched count, translational RMSE/mean/median/max, rotational RMSE).
std::string FormatAteReport(const AteResult& result, const AteOptions& options);

/// JSON object with the same content as FormatAteReport plus the alignment transform.
nlohmann::json AteReportToJson(const AteResult& result, const AteOptions& options);

}  // namespace wsdf
