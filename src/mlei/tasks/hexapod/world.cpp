#include "mlei/tasks/hexapod/world.hpp"

#include <algorithm>
#include <cstring>
#include <mutex>

#include "mlei/core/error.hpp"

namespace mlei::tasks::hexapod {
namespace {

// MuJoCo 2.2's XML parser keeps global parser state, so compilations are serialised; episodes
// themselves never take this lock.
std::mutex& compile_mutex() {
  static std::mutex m;
  return m;
}

mjModel* compile(const std::string& xml) {
  // Default-initialised: mj_defaultVFS clears it, and zeroing the 2 MB twice showed in profiles.
  std::unique_ptr<mjVFS> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "hexapod.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw Error("hexapod: cannot allocate MuJoCo's virtual file for the model");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard lock(compile_mutex());
    m = mj_loadXML(name, vfs.get(), error, sizeof error);
  }
  mj_deleteVFS(vfs.get());
  if (!m) throw Error(std::string("hexapod: MuJoCo refused the generated model: ") + error);
  return m;
}

}  // namespace

World::World(Environment env, const Damage& damage, const ModelOptions& options)
    : env_(env), damage_(damage), options_(options), steps_(stair_boxes(env)) {
  options_.validate();
  model_ = compile(robot_mjcf(env_, damage_, options_));
  find_indices();
  settle();
}

World::~World() { mj_deleteModel(model_); }

void World::find_indices() {
  torso_body_ = mj_name2id(model_, mjOBJ_BODY, "torso");
  for (int leg = 0; leg < kLegs; ++leg) {
    const bool gone = damage_.removed[leg];
    foot_geoms_[leg] = gone ? -1 : mj_name2id(model_, mjOBJ_GEOM, foot_geom_name(leg).c_str());
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int k = leg * kJointsPerLeg + j;
      const std::string name = joint_name(leg, j);
      actuators_[k] = gone ? -1 : mj_name2id(model_, mjOBJ_ACTUATOR, name.c_str());
      const int joint = gone ? -1 : mj_name2id(model_, mjOBJ_JOINT, name.c_str());
      joint_qpos_[k] = joint < 0 ? -1 : model_->jnt_qposadr[joint];
    }
  }
}

void World::settle() {
  DataPtr d(mj_makeData(model_));
  mj_resetData(model_, d.get());  // torso at start_height, joints at 0, ctrl 0
  const long steps = std::lround(options_.settle_time / model_->opt.timestep);
  for (long i = 0; i < steps; ++i) mj_step(model_, d.get());
  settled_qpos_.assign(d->qpos, d->qpos + model_->nq);
  settled_qvel_.assign(d->qvel, d->qvel + model_->nv);
  settled_warmstart_.assign(d->qacc_warmstart, d->qacc_warmstart + model_->nv);
  const bool finite = std::all_of(settled_qpos_.begin(), settled_qpos_.end(), [](mjtNum v) { return std::isfinite(v); });
  if (!finite) throw Error("hexapod: the robot did not settle (non-finite state); check the model options");
}

DataPtr World::make_settled_data() const {
  DataPtr d(mj_makeData(model_));
  if (!d) throw Error("hexapod: MuJoCo could not allocate the simulation state");
  std::copy(settled_qpos_.begin(), settled_qpos_.end(), d->qpos);
  std::copy(settled_qvel_.begin(), settled_qvel_.end(), d->qvel);
  std::copy(settled_warmstart_.begin(), settled_warmstart_.end(), d->qacc_warmstart);
  d->time = 0;
  mj_forward(model_, d.get());
  return d;
}

double World::terrain_height(double x, double y) const {
  double h = 0;
  for (const StepBox& s : steps_)
    if (x >= s.x_begin && x <= s.x_end && std::abs(y) <= s.width / 2) h = std::max(h, s.top);
  return h;
}

}  // namespace mlei::tasks::hexapod
