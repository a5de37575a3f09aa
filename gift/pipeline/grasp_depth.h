// The grasp's depth along its approach taken from the demonstration.
//
// The grasp planner puts the TCP (the pads' centre) on the sampled contact
// pair, i.e. at the centre of the transferred RIF region. The demonstration
// held the object elsewhere along the approach: the D1 sponge with the TCP
// 10 mm above its pad-contact centroid (the contact patch ends at the
// sponge's top), which keeps the finger tips 12 mm above the table through
// the press. A planner grasp on a test block at the region's centre put the
// tips 4 mm above the table (blocks_04 seed 1003, TCP 24 mm up): the press
// then pushed the block up the pads until the tips stood on the table with
// 100-280 N, the block tilted in the jaws and wedged them open (slip).
//
// demo_depth_grasp moves a planned grasp X_WG along its own approach axis
// z_G so that its TCP lies at the depth of the reference grasp X_WG_ref
// (the grasp the transferred finger regions and the demonstrated TCP offset
// from the pad contacts imply, goal_pose.h: grasp_from_finger_regions):
//   d = z_G . (p_ref - p_G),  d clamped to [-max_shift_m, 0],
//   X'_WG = (p_G + d z_G, R_WG).
// Only outward (d <= 0: the pads slide back along the approach, away from the
// object and everything the planner checked the approach against), never
// deeper than the planner put them (the palm could then hit the object), and
// at most max_shift_m so that the contacts stay on the pads (40 mm long: the
// planned contacts are then at most max_shift_m from the pad centre).
#pragma once

#include "gift/core/dual_quaternion.h"

namespace gift {

struct GraspDepthShift {
  DualQuaternion X_WG;     // the shifted grasp (the input when shift_m == 0)
  double shift_m = 0.0;    // along z_G, <= 0 (outward)
  double wanted_m = 0.0;   // z_G . (p_ref - p_G) before the clamp
};

// Throws InputError when max_shift_m is negative or not finite.
GraspDepthShift demo_depth_grasp(const DualQuaternion& X_WG, const DualQuaternion& X_WG_ref, double max_shift_m);

}  // namespace gift
