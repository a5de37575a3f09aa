#include "sim/pipeline/imitation_run.h"

#include <chrono>
#include <ctime>
#include <exception>
#include <filesystem>
#include <memory>

#include "gift/core/error.h"
#include "gift/pipeline/imitation.h"
#include "gift/pipeline/planner_grasps.h"
#include "gift/skill/skill_file.h"
#include "sim/perception/scene_loader.h"
#include "sim/pipeline/pipeline_scan.h"
#include "sim/pipeline/trial_world.h"
#include "sim/remote/remote_trial_world.h"
#include "sim/remote/robot_factory.h"
#include "sim/scenario/scene_builder.h"

namespace sim {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double process_cpu_s() { return double(std::clock()) / CLOCKS_PER_SEC; }  // all threads of the process

nlohmann::json pose_json(const gift::DualQuaternion& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond& q = X.rotation();
  return {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
}

ImitationResult fresh_result(const ImitationRequest& req) {
  ImitationResult res;
  res.stage_s = nlohmann::json::object();
  res.details = nlohmann::json::object();
  res.details["perception"] = req.perception;
  res.details["seed"] = req.seed;
  res.details["object"] = req.object_name;
  return res;
}

ImitationResult failed_result(ImitationResult res, const std::string& reason) {
  res.verdict.success = false;
  res.verdict.failure_reason = reason;
  return res;
}

}  // namespace

ImitationResult run_imitation(const ImitationRequest& req) {
  ImitationResult res = fresh_result(req);
  try {
    const auto t0 = Clock::now();
    gift::load_skill(req.skill_path);  // a bad skill file fails before any scene is built
    ImitationResult out;
    if (req.backend == "sim") {
      MujocoTrial trial(req.scenario, req.object_name, req.seed, req.objects_dir);
      nlohmann::json placed = nlohmann::json::array();
      for (const PlacedObject& p : trial.scene.objects)
        placed.push_back({{"name", p.name}, {"X_WO", pose_json(p.X_WO)}});
      const double build_s = since(t0);
      TrialWorld& world = req.observer ? req.observer->observe(trial.world, &trial) : trial.world;
      out = run_imitation_in(world, req, placed);
      out.stage_s["scene"] = build_s + out.stage_s.value("scene", 0.0);
    } else if (is_remote_backend(req.backend)) {
      gift::remote::ClientOptions co;
      co.keys_dir = req.keys_dir;
      gift::remote::RemoteRobot robot(req.backend, co);
      RemoteTrialWorld world(robot, req.scenario, req.object_name, req.seed);
      const double build_s = since(t0);
      TrialWorld& observed = req.observer ? req.observer->observe(world, nullptr) : world;
      out = run_imitation_in(observed, req, world.resting_poses());
      out.stage_s["scene"] = build_s + out.stage_s.value("scene", 0.0);
    } else {
      throw gift::InputError("--backend '" + req.backend + "'", "is neither sim nor a ZeroMQ endpoint",
                             "give sim or tcp://HOST:PORT of a `gift sim serve --scenarios DIR --objects DIR`");
    }
    out.details["backend"] = req.backend;
    return out;
  } catch (const gift::InputError& e) {
    return failed_result(res, std::string("input: ") + e.what());
  } catch (const std::exception& e) {
    return failed_result(res, std::string("error: ") + e.what());
  }
}

ImitationResult run_imitation_in(TrialWorld& world, const ImitationRequest& req,
                                 const nlohmann::json& placed_at_rest) {
  ImitationResult res = fresh_result(req);
  const auto failed = [&](const std::string& reason) { return failed_result(res, reason); };
  try {
    auto t0 = Clock::now();
    const gift::Skill skill = gift::load_skill(req.skill_path);
    gift::RobotInterface& robot = world.robot();
    gift::Status s = robot.start();
    res.stage_s["scene"] = since(t0);
    if (!s.ok()) return failed("robot start: " + s.message());
    res.details["placed"] = placed_at_rest;

    t0 = Clock::now();
    const double t_start = world.time_s();
    PipelineScanOptions camera;
    camera.kinematics = bench_arm_kinematics(req.scenario.demo_scene);
    const double scan_c0 = process_cpu_s();
    const gift::SceneObjects scan = scan_for_pipeline(world, req.perception, req.objects_dir, camera);
    res.stage_s["scan"] = since(t0);
    // Timings apart from the deterministic details (one key to drop when
    // comparing runs): process CPU s of the scan and of the imitation, the
    // scan's own times (SceneObjects::timing_s), each object's map CPU s.
    nlohmann::json profile = {{"scan_cpu_s", process_cpu_s() - scan_c0}, {"scan_s", nlohmann::json::object()}};
    for (const auto& [name, seconds] : scan.timing_s) profile["scan_s"][name] = seconds;
    res.details["scan_objects"] = scan.objects.size();
    res.details["scan_warnings"] = scan.warnings;
    // Which placed object each scanned one is, from the poses at the scan (they move later).
    std::vector<std::string> placed_name;
    {
      const std::vector<PlacedPose> at_scan = world.placed();
      for (const gift::SceneObject& o : scan.objects) placed_name.push_back(nearest_placed_object(at_scan, o));
    }

    gift::ImitationOptions opt;
    opt.match.init = req.map_init;
    opt.select = req.select;
    opt.task_rebuild = req.task_rebuild;
    res.details["grasp_method"] = req.grasp;
    // The bench's robot: the URDF beside the scenes (models/, scenes/README.md);
    // its base is the world origin. Reachability of grasps and the joint-space
    // moves to each part's start (ImitationOptions::kinematics) use it.
    const std::string urdf =
        (std::filesystem::path(req.scenario.demo_scene).parent_path() / ".." / "models" / "iiwa14_pg70.urdf").string();
    opt.kinematics = std::make_shared<const gift::UrdfKinematics>(
        gift::UrdfKinematics::from_file(urdf, "iiwa_link0", "pg70_tcp"));
    if (req.grasp == "planner") {
      gift::PlannerProposerOptions po;
      po.table_plane_W = scan.table_plane_W;
      po.kinematics = opt.kinematics;
      gift::RobotState st;
      if (robot.read_state(st).ok()) po.reachability.q_seed = st.joints.q;
      opt.grasp_proposer = gift::planner_grasp_proposer(po);
    } else if (req.grasp != "fingers") {
      return failed("input: grasp '" + req.grasp + "' is not planner or fingers");
    }
    res.details["select"] = req.select;
    res.details["map_init"] = req.map_init;
    res.details["task_rebuild"] = req.task_rebuild;
    const double imitate_c0 = process_cpu_s();
    const gift::ImitationOutcome out = gift::imitate(robot, skill, scan, opt);
    profile["imitate_cpu_s"] = process_cpu_s() - imitate_c0;  // map + grasp + plan + execute
    if (req.observer) req.observer->imitated(skill, scan, out);
    for (const auto& [name, s_wall] : out.stage_s) res.stage_s[name] = s_wall;
    res.imitation_time_sim_s = world.time_s() - t_start;
    nlohmann::json matches = nlohmann::json::array();
    for (const gift::ObjectMatch& m : out.matches) {
      nlohmann::json j = {{"label", scan.objects[size_t(m.object)].label},
                          {"placed", placed_name[size_t(m.object)]},
                          {"map_s", m.timings.total_s}, {"chamfer_m", m.chamfer_m}, {"warped", m.warped},
                          {"aligned_score", m.aligned_score}};
      // process CPU s (all threads) of this object's map: basis, descriptor fit
      // (+ its point map or ZoomOut), aligned map; total
      profile["map_cpu_s"].push_back({{"basis", m.timings.basis_cpu_s},
                                      {"fit", m.timings.descriptors_cpu_s + m.timings.fit_cpu_s},
                                      {"fit_point_map", m.timings.zoomout_cpu_s},
                                      {"aligned", m.aligned_cpu_s},
                                      {"total", m.timings.total_cpu_s}});
      if (m.error.empty()) j["score"] = m.score; else j["error"] = m.error;
      if (scan.objects[size_t(m.object)].mesh_W.V.rows() > 0) {  // the scanned mesh's extents along its pose frame's axes (m): selection studies
        const gift::SceneObject& so = scan.objects[size_t(m.object)];
        const Eigen::Matrix3d R = so.X_WO.rotation().toRotationMatrix();
        const Eigen::MatrixXd V_O = (so.mesh_W.V.rowwise() - so.X_WO.translation().transpose()) * R;  // nV x 3
        const Eigen::Vector3d size = V_O.colwise().maxCoeff() - V_O.colwise().minCoeff();
        j["size_m"] = {size.x(), size.y(), size.z()};
      }
      matches.push_back(j);
    }
    res.details["matches"] = matches;
    res.details["profile"] = profile;
    if (out.selected >= 0)
      res.selected_object = placed_name[size_t(out.selected)];
    res.details["goal_X_WG"] = pose_json(out.X_WG_goal);
    if (skill.shape == gift::SkillShape::kGrasp) {
      res.details["task_goal_X_WG"] = pose_json(out.X_WG_task_goal);
      res.details["T_end"] = pose_json(out.T_end);
      res.details["icp_rms_m"] = out.icp_rms_m;
      res.details["grasp_width_m"] = out.grasp_width_m;
    }
    res.details["region_vertices"] = out.region_vertices;
    res.details["execute_robot_s"] = out.execute_robot_s;
    res.details["notes"] = out.notes;
    res.details["pipeline_status"] = out.status.message();
    if (!out.failure_stage.empty()) res.details["failure_stage"] = out.failure_stage;

    t0 = Clock::now();
    res.verdict = world.verdict();
    res.stage_s["judge"] = since(t0);
    // After the verdict (read_state runs forward kinematics): the robot where the trial left it (same seed, same numbers in process and remote).
    {
      gift::RobotState st;
      if (robot.read_state(st).ok()) {
        nlohmann::json q = nlohmann::json::array();
        for (int i = 0; i < st.joints.q.size(); ++i) q.push_back(st.joints.q[i]);
        res.details["final_state"] = {{"t_s", st.t_s}, {"q", q}, {"X_WG", pose_json(st.X_WG)},
                                      {"gripper_width_m", st.gripper_width_m}};
      }
    }
    if (!out.status.ok()) {
      // The physics verdict stands in the figures; the trial failed in the pipeline.
      res.verdict.success = false;
      const std::string why = out.failure_stage + ": " + out.status.message();
      res.verdict.failure_reason = res.verdict.failure_reason.empty() ? why : why + "; judge: " + res.verdict.failure_reason;
    }
    if (res.verdict.success && res.selected_object != req.object_name) {
      res.verdict.success = false;
      res.verdict.failure_reason = "selected '" + res.selected_object + "', not the test object";
    }
    return res;
  } catch (const gift::InputError& e) {
    return failed(std::string("input: ") + e.what());
  } catch (const std::exception& e) {
    return failed(std::string("error: ") + e.what());
  }
}

}  // namespace sim
