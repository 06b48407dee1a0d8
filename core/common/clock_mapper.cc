#include "core/common/clock_mapper.h"

#include <cassert>
#include <cmath>

namespace wsdf {

std::string ClockMapperOptions::Validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(window_s)) return "window_s must be > 0";
  if (!std::isfinite(sample_interval_s) || sample_interval_s < 0.0) return "sample_interval_s must be >= 0";
  if (min_samples < 2) return "min_samples must be >= 2";
  if (!std::isfinite(min_span_s) || min_span_s < 0.0 || min_span_s >= window_s)
    return "min_span_s must be in [0, window_s)";
  if (!positive(jump_threshold_s)) return "jump_threshold_s must be > 0";
  if (jump_confirm_samples < 1) return "jump_confirm_samples must be >= 1";
  if (!std::isfinite(jump_confirm_span_s) || jump_confirm_span_s < 0.0 || jump_confirm_span_s >= window_s)
    return "jump_confirm_span_s must be in [0, window_s)";
  if (!positive(max_extrapolation_s)) return "max_extrapolation_s must be > 0";
  return "";
}

ClockMapper::ClockMapper(const ClockMapperOptions& options) : options_(options) {
  assert(options_.Validate().empty());
}

void ClockMapper::AddSample(SensorTime source, SensorTime target) {
  const Pair pair{source, target};
  const Pair* last = window_.empty() ? nullptr : &window_.back();
  if (last && source < last->source) {
    ++stats_.rejected;
    return;
  }
  // Thinned by the target clock, which is exact: thinning by the jittered source would favour late pairs.
  // A target older than the last kept one is no thinning case: it is checked against the fit (a step back).
  const double target_step_s = last ? ToSeconds(target - last->target) : 0.0;
  if (last && target_step_s >= 0.0 && target_step_s < options_.sample_interval_s) {
    ++stats_.thinned;
    return;
  }
  if (fit_ && std::abs(Residual(pair)) > options_.jump_threshold_s) {
    ++stats_.outliers;
    pending_outliers_.push_back(pair);
    const double span_s = ToSeconds(pending_outliers_.back().source - pending_outliers_.front().source);
    if (pending_outliers_.size() >= options_.jump_confirm_samples && span_s >= options_.jump_confirm_span_s) {
      // The target clock stepped (or the source did): the old line no longer holds.
      ++stats_.resets;
      window_.swap(pending_outliers_);
      pending_outliers_.clear();
      fit_.reset();
      Refit();
    }
    return;
  }
  pending_outliers_.clear();
  Keep(pair);
}

void ClockMapper::Keep(const Pair& pair) {
  ++stats_.kept;
  window_.push_back(pair);
  while (ToSeconds(window_.back().source - window_.front().source) > options_.window_s) window_.pop_front();
  Refit();
}

double ClockMapper::Residual(const Pair& pair) const {
  const double dx = ToSeconds(pair.source - fit_->source_ref);
  const double predicted = fit_->offset_s + fit_->rate * dx;
  return ToSeconds(pair.target - fit_->target_ref) - predicted;
}

void ClockMapper::Refit() {
  fit_.reset();
  const std::size_t n = window_.size();
  if (n < options_.min_samples) return;
  const SensorTime source_ref = window_.front().source;
  const SensorTime target_ref = window_.front().target;
  if (ToSeconds(window_.back().source - source_ref) < options_.min_span_s) return;
  double sum_x = 0.0, sum_y = 0.0;
  for (const Pair& p : window_) {
    sum_x += ToSeconds(p.source - source_ref);
    sum_y += ToSeconds(p.target - target_ref);
  }
  const double mean_x = sum_x / static_cast<double>(n);
  const double mean_y = sum_y / static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (const Pair& p : window_) {
    const double dx = ToSeconds(p.source - source_ref) - mean_x;
    const double dy = ToSeconds(p.target - target_ref) - mean_y;
    sxx += dx * dx;
    sxy += dx * dy;
  }
  if (!(sxx > 0.0)) return;
  const double rate = sxy / sxx;
  if (!std::isfinite(rate) || rate <= 0.0) return;
  fit_ = ClockFit{source_ref, target_ref, mean_y - rate * mean_x, rate, n};
}

std::optional<SensorTime> ClockMapper::Map(SensorTime source) {
  if (!fit_) {
    ++stats_.unmapped_no_fit;
    return std::nullopt;
  }
  if (ToSeconds(source - window_.back().source) > options_.max_extrapolation_s) {
    ++stats_.unmapped_stale;
    return std::nullopt;
  }
  ++stats_.mapped;
  const double dy = fit_->offset_s + fit_->rate * ToSeconds(source - fit_->source_ref);
  return fit_->target_ref + SensorDuration(std::llround(dy * 1e9));
}

}  // namespace wsdf
