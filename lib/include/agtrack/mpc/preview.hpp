#pragma once
// Reference preview over the MPC horizon when only the current reference state is known
// (the `constant_twist` preview mode, design notes sec. 3).

#include <vector>

#include "agtrack/reference/reference.hpp"

namespace agtrack {

/// Fills out[j] with the reference at now.t + (j+1) dt, j = 0..n-1, predicted by eq. 2 with
/// (v, w) held at their current values: an exact arc (a line for w = 0) from (x, y, theta).
/// `out` is resized only when its size differs, so a reused buffer does not allocate.
void previewConstantTwist(const ReferenceSample& now, double dt, int n,
                          std::vector<ReferenceSample>& out);

}  // namespace agtrack
