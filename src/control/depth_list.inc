// The depth models of servo.depth (control/depth_model.h; docs/domain.md, "Depth"): one line
// each, PMVS_DEPTH(name, desired, current, map_at_teach, map_per_frame, description).
// `desired` and `current` give the depth that the desired image's and the current image's
// interaction matrix take, from that image's plane model and its own depth map (null when not
// rendered); map_at_teach / map_per_frame: the model reads the desired view's / the frame's map,
// which the loop then renders. The first line is the default. The functions are defined in the
// file named in the comment.
PMVS_DEPTH(plane, PlaneModelDepth, PlaneModelDepth, false, false, "the taught plane at Z* for the desired image, the simulator's plane of the true pose for the current one (the paper's assumption)")  // depth_choice.cc
PMVS_DEPTH(desired, MeasuredDepth, PlaneModelDepth, true, false, "the desired view's depth map for the desired image, the plane for the current one")  // depth_choice.cc
PMVS_DEPTH(current, PlaneModelDepth, MeasuredDepth, false, true, "the plane for the desired image, each frame's depth map (an RGB-D camera) for the current one")  // depth_choice.cc
PMVS_DEPTH(mean, MeasuredDepth, MeasuredDepth, true, true, "each image its own depth map")  // depth_choice.cc
