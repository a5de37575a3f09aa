#include "sim/perception/hold_free_bodies.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace sim {

MujocoRobot::StepHook free_body_hold(const MujocoRobot& robot) {
  const mjModel* m = robot.model();
  std::vector<std::pair<int, std::vector<double>>> held;  // free joint, its qpos (7)
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) continue;
    const int a = m->jnt_qposadr[j];
    held.emplace_back(j, std::vector<double>(robot.data()->qpos + a, robot.data()->qpos + a + 7));
  }
  return [held](const mjModel* m, mjData* d) {
    for (const auto& [j, q] : held) {
      std::copy(q.begin(), q.end(), d->qpos + m->jnt_qposadr[j]);
      std::fill(d->qvel + m->jnt_dofadr[j], d->qvel + m->jnt_dofadr[j] + 6, 0.0);
    }
  };
}

void hold_free_bodies(MujocoRobot& robot) { robot.set_pre_step(free_body_hold(robot)); }

}  // namespace sim
