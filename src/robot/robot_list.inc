// The robot models' registry: one line per model, PMVS_ROBOT(name, factory, mjcf, description).
// `mjcf` is the file a scene's <include file="gantry.xml"/> is replaced with (models/); the
// factory is defined in the file named in the comment. scenario key robot.model selects one.
PMVS_ROBOT(gantry, MakeGantryRobot, "gantry.xml", "6-DOF Cartesian gantry: joints, limits, velocity servos, mapped through the site Jacobian")  // gantry_robot.cc
PMVS_ROBOT(free_camera, MakeFreeCameraRobot, "free_camera.xml", "kinematic camera moved exactly by the commanded twist (exponential map); no joints or limits")  // free_camera_robot.cc
