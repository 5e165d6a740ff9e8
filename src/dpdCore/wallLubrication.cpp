#include "wallLubrication.h"

namespace dpd {

void vertexAreas(const std::vector<Triangle>& tri, const Points& x,
                 Eigen::VectorXd& area) {
  area.setZero();
  const int n = static_cast<int>(area.size());
  for (const Triangle& t : tri) {
    const Vec3 a = x.col(t[0]);
    const double third = (x.col(t[1]) - a).cross(x.col(t[2]) - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) {
      if (t[k] < n) area[t[k]] += third;
    }
  }
}

}  // namespace dpd
