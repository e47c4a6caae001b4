#pragma once
// Exact hypervolume (Lebesgue measure of the region dominated by a point set and bounded by a
// reference point), minimisation, 2 or 3 objectives. docs/theory.md (T5.23)-(T5.24).
#include <cstddef>
#include <vector>

namespace vca::design {

/// HV of the points f (row-major, m = ref.size() in {2, 3}) with respect to @p ref.
/// Points that do not strictly dominate ref in every objective contribute nothing.
/// m = 2: sort by f_1 and sum rectangles, O(n log n).
/// m = 3: sweep in f_3, keeping the 2-D staircase of (f_1, f_2) and its area updated
///        incrementally (each point enters and leaves it once), O(n log n).
/// Throws std::invalid_argument for other m.
double hypervolume(const std::vector<double>& f, const std::vector<double>& ref);

}  // namespace vca::design
