#include "plant/servo_plant.h"

#include "core/error.h"
#include "robot/robot_model.h"

namespace pmvs {

#define PMVS_PLANT(name, factory, models, threads, description) \
  std::unique_ptr<ServoPlant> factory(const Scenario& s);
#include "plant/plant_list.inc"
#undef PMVS_PLANT

const std::vector<PlantInfo>& PlantRegistry() {
  static const std::vector<PlantInfo> registry = {
#define PMVS_PLANT(name, factory, models, threads, description) \
  {#name, &factory, models, threads, description},
#include "plant/plant_list.inc"
#undef PMVS_PLANT
  };
  return registry;
}

const PlantInfo& PlantFor(const std::string& robot_model) {
  const PlantInfo* robots = nullptr;
  for (const PlantInfo& p : PlantRegistry()) {
    if (p.models == robot_model) return p;
    if (p.models == "robot_list.inc") robots = &p;
  }
  for (const RobotModelInfo& r : RobotModelRegistry()) {
    if (r.name == robot_model && robots) return *robots;
  }
  FindRobotModel(robot_model);  // throws, naming robot.model and the models
  throw InputError("robot.model: no plant serves '" + robot_model + "'");
}

std::unique_ptr<ServoPlant> MakeServoPlant(const Scenario& s) {
  return PlantFor(s.robot.model).make(s);
}

}  // namespace pmvs
