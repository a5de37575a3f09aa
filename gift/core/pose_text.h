// Poses as text: the command-line and file format shared by every tool.
//
// A pose is seven numbers "x y z qw qx qy qz": position in metres, then a
// unit quaternion in the Hamilton convention, world frame. A quaternion
// whose norm differs from 1 by more than kUnitQuaternionTolerance is
// rejected, never normalised into a different motion; within it, it is
// renormalised (the motion changes by at most that much).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "gift/core/dual_quaternion.h"

namespace gift {

constexpr double kUnitQuaternionTolerance = 1e-4;

// Parses "x y z qw qx qy qz" (whitespace separated, nothing else).
// input_name names the text in errors ("pose '--from'").
// Throws InputError on a wrong count, a non-number, NaN/Inf, or a
// quaternion that is zero or not unit within kUnitQuaternionTolerance.
DualQuaternion parse_pose(const std::string& text, const std::string& input_name);

// Same checks on seven numbers already split.
DualQuaternion pose_from_numbers(const std::vector<double>& numbers,
                                 const std::string& input_name);

// "x y z qw qx qy qz" with 9 significant digits (round-trips to ~1e-9).
std::string format_pose(const DualQuaternion& X);

// Splits on whitespace and parses each token as a finite double; throws
// InputError naming input_name and the offending token.
std::vector<double> parse_numbers(const std::string& text, const std::string& input_name);

}  // namespace gift
