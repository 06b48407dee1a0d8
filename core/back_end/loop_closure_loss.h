#pragma once

namespace wsdf {

/// The robust loss on loop-closure residuals of the pose graph (PoseGraph2D, SlamBackEnd): Huber grows
/// linearly beyond its scale (a false closure keeps a bounded pull), Cauchy's pull fades beyond it (a closure
/// far off is nearly ignored).
enum class LoopClosureLoss { kHuber, kCauchy };

}  // namespace wsdf
