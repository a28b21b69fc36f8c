// The plants' registry (docs/architecture.md, "The plant"): one line per plant,
// PMVS_PLANT(name, factory, models, threads, description). `models` lists the robot.model values
// the plant serves; "robot_list.inc" stands for every robot model of src/robot/robot_list.inc.
// `threads`: its runs may step on threads of their own (pmvs.VectorSession). The factory is
// defined in the file named in the comment.
PMVS_PLANT(mujoco, MakeMujocoPlant, "robot_list.inc", false, "the MJCF scene with a robot model, rendered off screen by MuJoCo (OSMesa or EGL), moved by MuJoCo's physics")  // mujoco_plant.cc
PMVS_PLANT(raycast, MakeRaycastPlant, "raycast", true, "the textured plane alone, ray-cast on the CPU, the camera moved exactly by the twist; no MuJoCo model, no GL")  // raycast_plant.cc
