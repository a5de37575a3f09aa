#include "gift/fmap/selection_score.h"

#include <algorithm>
#include <cmath>

#include "gift/core/error.h"

namespace gift {

double selection_score(const Eigen::MatrixXd& C, const SelectionScoreOptions& o) {
  if (C.size() == 0 || !C.allFinite())
    throw InputError("functional map", "is empty or contains NaN/Inf");
  if (!(o.band_fraction > 0)) throw InputError("selection option 'band_fraction'", "must be > 0");
  const double b = std::max(1.0, o.band_fraction * double(std::max(C.rows(), C.cols())));
  double on = 0.0, off = 0.0;
  for (int j = 0; j < C.cols(); ++j)
    for (int i = 0; i < C.rows(); ++i) {
      const double w = std::exp(-double(i - j) * (i - j) / (2 * b * b));
      const double a = std::abs(C(i, j));
      on += w * a;
      off += (1.0 - w) * a;
    }
  const double total = on + off;
  return total > 0 ? (on - off) / total : -1.0;
}

}  // namespace gift
