#include "sim/remote/remote_scene_truth.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "gift/remote/protocol.h"

namespace sim {

using gift::remote::Message;
using gift::remote::MessageType;
using nlohmann::json;

void sync_free_bodies(gift::remote::RemoteRobot& robot, const mjModel* m, mjData* d) {
  Message req, reply;
  req.type = uint16_t(MessageType::kSimPlaced);
  gift::Status s = robot.call(req, reply, robot.options().link_timeout_s);
  if (s.ok()) s = gift::remote::get_status(reply.header);
  if (!s.ok()) throw std::runtime_error("sim.placed: " + s.message());
  std::map<std::string, json> served;
  for (const json& o : reply.header.value("objects", json::array()))
    if (o.is_object() && o.contains("name") && o["name"].is_string()) served[o["name"].get<std::string>()] = o;
  int matched = 0;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, m->jnt_bodyid[j]);
    const auto it = served.find(name ? name : "");
    if (it == served.end()) throw std::runtime_error(std::string("the server's scene has no free body '") +
                                                     (name ? name : "?") + "': not the same scene");
    const json& q = it->second.value("qpos", json());
    if (!q.is_array() || q.size() != 7) throw std::runtime_error("sim.placed: no qpos [7] for " + it->first);
    for (int k = 0; k < 7; ++k) {
      if (!q[size_t(k)].is_number() || !std::isfinite(q[size_t(k)].get<double>()))
        throw std::runtime_error("sim.placed: qpos of " + it->first + " is not finite");
      d->qpos[m->jnt_qposadr[j] + k] = q[size_t(k)].get<double>();
    }
    for (int k = 0; k < 6; ++k) d->qvel[m->jnt_dofadr[j] + k] = 0.0;
    ++matched;
  }
  if (size_t(matched) != served.size())
    throw std::runtime_error("the server's scene has " + std::to_string(served.size()) + " free bodies, ours " +
                             std::to_string(matched) + ": not the same scene");
  mj_forward(m, d);
}

gift::Status remote_hold_objects(gift::remote::RemoteRobot& robot, bool on) {
  Message req, reply;
  req.type = uint16_t(MessageType::kSimHoldObjects);
  req.header = {{"on", on}};
  const gift::Status s = robot.call(req, reply, robot.options().link_timeout_s);
  return s.ok() ? gift::remote::get_status(reply.header) : s;
}

}  // namespace sim
