// The canonical s of a profile of revolution: each part ends at the knot
// between two parts (within the corner rounding), also after a long edge,
// and the smoothing moves no point when the boundaries move (only s).
#include <gtest/gtest.h>

#include <cmath>

#include "gift/objects/object_category.h"
#include "gift/objects/revolution_mesher.h"

namespace {

const double mm = 1e-3;

// A bottle-like profile (bottles' parts: bottom, body, shoulder, neck,
// top): a long body edge (4 -> 185 mm), a short shoulder start, the
// knots between parts not sharp (rounded by the corner cutting).
gift::RevolutionProfile long_body_profile() {
  gift::RevolutionProfile p;
  p.knots = {{0, 0, true},           {30 * mm, 0, true},     {32.5 * mm, 4 * mm, false}, {32.5 * mm, 185 * mm, false},
             {31 * mm, 200 * mm, false}, {15 * mm, 240 * mm, false}, {14 * mm, 250 * mm, false}, {14 * mm, 290 * mm, false},
             {0, 300 * mm, true}};
  p.edge_part = {0, 1, 1, 2, 2, 2, 3, 4};
  return p;
}

// z (m) where the dense profile's s first reaches s0.
double z_at_s(const gift::DenseProfile& d, double s0) {
  for (size_t i = 0; i + 1 < d.s.size(); ++i)
    if (d.s[i + 1] >= s0) {
      const double t = d.s[i + 1] > d.s[i] ? (s0 - d.s[i]) / (d.s[i + 1] - d.s[i]) : 0.0;
      return d.z[i] + t * (d.z[i + 1] - d.z[i]);
    }
  return d.z.back();
}

TEST(RevolutionMesher, PartsEndAtTheirKnots) {
  const auto& parts = gift::category_info(gift::ObjectCategory::kBottles).parts;
  const gift::DenseProfile d = gift::densify_profile(long_body_profile(), parts);
  // body -> shoulder at the knot z 185 mm, shoulder -> neck at 250, neck -> top at 290.
  EXPECT_NEAR(z_at_s(d, gift::profile_part(gift::ObjectCategory::kBottles, "body").s_end), 185 * mm, 2 * mm);
  EXPECT_NEAR(z_at_s(d, gift::profile_part(gift::ObjectCategory::kBottles, "shoulder").s_end), 250 * mm, 2 * mm);
  EXPECT_NEAR(z_at_s(d, gift::profile_part(gift::ObjectCategory::kBottles, "neck").s_end), 290 * mm, 2 * mm);
  // The middle of the body is the middle of its arc (4.7 mm of rounded foot + 181 mm): z ~ 90 mm.
  const gift::ProfilePart& body = gift::profile_part(gift::ObjectCategory::kBottles, "body");
  EXPECT_NEAR(z_at_s(d, 0.5 * (body.s_begin + body.s_end)), 90 * mm, 4 * mm);
  for (size_t i = 1; i < d.s.size(); ++i) EXPECT_GE(d.s[i], d.s[i - 1]);
  EXPECT_DOUBLE_EQ(d.s.front(), 0.0);
  EXPECT_DOUBLE_EQ(d.s.back(), 1.0);
}

TEST(RevolutionMesher, TheBoundariesDoNotDependOnTheSmoothingPasses) {
  const auto& parts = gift::category_info(gift::ObjectCategory::kBottles).parts;
  const double body_end = gift::profile_part(gift::ObjectCategory::kBottles, "body").s_end;
  gift::RevolutionProfile p = long_body_profile();
  for (int passes : {1, 2, 4, 6}) {
    p.smoothing_iterations = passes;
    EXPECT_NEAR(z_at_s(gift::densify_profile(p, parts), body_end), 185 * mm, 2 * mm) << passes << " passes";
  }
}

}  // namespace
