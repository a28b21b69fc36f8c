// The perturbations, one line each, in the order the engine calls their mechanisms:
//   PMVS_PERTURBATION(key, Type, fields, make)   // file
// perturbations.<key> holds a Type (declared in <file>.h); fields(FieldVisitor&, key, Type&)
// describes its keys (docs/schema.md) and make(const Perturbations&, const PerturbationContext&,
// PerturbedWorld*) builds its mechanism (perturbation.h; nullptr when it has nothing to do), both
// defined in <file>.cc. The recipe is in the README, "Adding ...".
PMVS_PERTURBATION(lighting, std::vector<LightingEvent>, LightingFields, MakeLighting)  // lighting_schedule
PMVS_PERTURBATION(teach_lighting, std::vector<LightingEvent>, TeachLightingFields, NoMechanism)  // lighting_schedule (lighting's mechanism reads it)
PMVS_PERTURBATION(material, std::optional<MaterialPerturbation>, MaterialFields, MakeMaterial)  // material
PMVS_PERTURBATION(occluders, std::vector<Occluder>, OccluderFields, MakeOccluders)  // occluders
PMVS_PERTURBATION(static_occlusion, std::vector<StaticOcclusion>, StaticOcclusionFields, MakeStaticOcclusion)  // static_occlusion
PMVS_PERTURBATION(exposure, ExposurePerturbation, ExposureFields, MakeExposure)  // exposure
PMVS_PERTURBATION(sensor, SensorPerturbation, SensorFields, MakeSensor)  // sensor_model
PMVS_PERTURBATION(depth_sensor, DepthSensorPerturbation, DepthSensorFields, MakeDepthSensor)  // depth_sensor
PMVS_PERTURBATION(calibration, CalibrationPerturbation, CalibrationFields, MakeCalibration)  // calibration
PMVS_PERTURBATION(robot, RobotPerturbation, RobotPerturbationFields, MakeRobotPerturbation)  // robot_perturbation
