#include "gift/objects/generated_object.h"

#include <cmath>
#include <stdexcept>

namespace gift {

Eigen::MatrixX3d canonical_embedding(Parametrisation parametrisation, const Eigen::MatrixXd& canon) {
  constexpr double kPi = 3.14159265358979323846;
  Eigen::MatrixX3d e(canon.rows(), 3);
  if (parametrisation == Parametrisation::kRevolution) {
    if (canon.cols() != 2) throw std::invalid_argument("canonical_embedding: (s, phi) needs 2 columns");
    for (Eigen::Index i = 0; i < canon.rows(); ++i) {
      const double th = kPi * canon(i, 0), phi = canon(i, 1);
      e.row(i) << std::sin(th) * std::cos(phi), std::sin(th) * std::sin(phi), -std::cos(th);
    }
  } else {
    if (canon.cols() != 3) throw std::invalid_argument("canonical_embedding: (u, v, w) needs 3 columns");
    e = canon;
  }
  return e;
}

Eigen::MatrixX3d canonical_embedding(const GeneratedObject& object) {
  return canonical_embedding(category_info(object.category).parametrisation, object.canon);
}

}  // namespace gift
