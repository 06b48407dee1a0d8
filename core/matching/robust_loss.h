#pragma once

#include <cmath>
#include <string>

namespace wsdf {

/// Robust loss ρ applied to each residual r of the scan-matching cost Σ ρ(r). Value type.
struct RobustLoss {
  enum class Kind { kNone, kHuber, kCauchy };
  Kind kind = Kind::kNone;
  /// Scale k of the loss, in the residual's unit (metres for the WSDF map).
  double scale = 0.1;

  /// ρ(r): r² (none); r² for |r| ≤ k else 2k|r| − k² (Huber); k²·ln(1 + r²/k²) (Cauchy).
  double Cost(double r) const {
    const double r2 = r * r;
    switch (kind) {
      case Kind::kHuber:
        return std::abs(r) <= scale ? r2 : 2.0 * scale * std::abs(r) - scale * scale;
      case Kind::kCauchy:
        return scale * scale * std::log1p(r2 / (scale * scale));
      case Kind::kNone:
        break;
    }
    return r2;
  }
  /// The iteratively-reweighted-least-squares weight ρ'(r) / (2r).
  double Weight(double r) const {
    switch (kind) {
      case Kind::kHuber:
        return std::abs(r) <= scale ? 1.0 : scale / std::abs(r);
      case Kind::kCauchy:
        return 1.0 / (1.0 + r * r / (scale * scale));
      case Kind::kNone:
        break;
    }
    return 1.0;
  }
};

/// "none", "huber" or "cauchy" to a kind; false for anything else.
inline bool ParseRobustLossKind(const std::string& name, RobustLoss::Kind* kind) {
  if (name == "none")
    *kind = RobustLoss::Kind::kNone;
  else if (name == "huber")
    *kind = RobustLoss::Kind::kHuber;
  else if (name == "cauchy")
    *kind = RobustLoss::Kind::kCauchy;
  else
    return false;
  return true;
}

}  // namespace wsdf
