#include "sim/backend/contact_force.h"

namespace sim {

Eigen::Vector3d environment_force_W(const mjModel* m, const mjData* d, const std::vector<char>& robot_body,
                                    int held_body) {
  const auto tool = [&](int geom) {
    const int b = m->geom_bodyid[geom];
    return (b == held_body && held_body >= 0) || robot_body[size_t(b)] != 0;
  };
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const bool t1 = tool(con.geom1), t2 = tool(con.geom2);
    if (t1 == t2) continue;  // both tool (internal) or neither
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    // Contact frame rows: normal (geom1 -> geom2), two tangents; f is the
    // force of geom1 on geom2 in that frame.
    Eigen::Vector3d on2 = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) on2 += f[k] * Eigen::Vector3d(con.frame[3 * k], con.frame[3 * k + 1], con.frame[3 * k + 2]);
    f_W += t2 ? on2 : Eigen::Vector3d(-on2);
  }
  return f_W;
}

}  // namespace sim
