// The selection rule (gift::select_match) on figures copied from camera trial
// records (gift run ... --out DIR: each record's "matches", this session's
// sweeps in /work/runs/select), and its properties.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/pipeline/imitation.h"

namespace {

struct Figures {
  const char* placed;
  double score, aligned_score, chamfer_m;
};

std::vector<gift::ObjectMatch> matches_of(const std::vector<Figures>& figures) {
  std::vector<gift::ObjectMatch> out;
  for (const Figures& f : figures) {
    gift::ObjectMatch m;
    m.object = int(out.size());
    m.score = f.score;
    m.aligned_score = f.aligned_score;
    m.chamfer_m = f.chamfer_m;
    out.push_back(m);
  }
  return out;
}

std::string picked(const std::vector<Figures>& figures, const std::string& rule) {
  const int i = gift::select_match(matches_of(figures), rule);
  return i < 0 ? "" : figures[size_t(i)].placed;
}

// d4_button.yaml, button_boxes_01 seed 4: every rule finds the button box.
const std::vector<Figures> kD4Seed4 = {{"boxes_04", 0.7193909546957215, -0.5070954405226028, 0.0038530660401213624},
                                       {"cups_01", 0.7016860726911831, -0.7254811530529736, 0.005783789943839587},
                                       {"button_boxes_01", 0.8811018985777834, -0.4270357084988933, 0.0028316009387389257}};
// d4_button.yaml, button_boxes_02 seed 1005: the button box was reconstructed
// with a corner missing (chamfer 5.5 mm, twice its usual), so aligned_score
// and chamfer rank the cube boxes_04 first; the paper's score does not.
const std::vector<Figures> kD4Seed1005 = {{"boxes_04", 0.717, -0.493, 0.00286},
                                          {"cups_01", 0.701, -0.695, 0.00644},
                                          {"button_boxes_02", 0.776, -0.578, 0.00549}};
// d1_wipe.yaml, blocks_03 seed 2: the paper's score prefers the can cans_06
// (the box-like objects' descriptor fit is a patchwork of symmetric copies).
const std::vector<Figures> kD1Seed2 = {{"cups_03", 0.547, -0.686, 0.00448},
                                       {"cans_06", 0.831, -0.627, 0.00263},
                                       {"blocks_03", 0.873, -0.505, 0.00172}};
// d2_draw.yaml, markers_01 seed 2 (the drawing board is scanned as an
// object too, nearest to cans_02): score picks the board, chamfer and
// aligned_score the marker.
const std::vector<Figures> kD2Seed2 = {{"cans_02", 0.640, -0.748, 0.00533},
                                       {"cans_02", 0.626, -0.748, 0.00411},
                                       {"markers_01", 0.152, -0.375, 0.00125}};
// d3_stir.yaml, bottles_01 seed 3.
const std::vector<Figures> kD3Seed3 = {{"boxes_01", 0.216, -0.731, 0.00551},
                                       {"bottles_01", -0.023, -0.356, 0.00233},
                                       {"cups_02", 0.281, -0.729, 0.00604}};

TEST(SelectMatch, RecordedTrialsUnderEachRule) {
  EXPECT_EQ(picked(kD4Seed4, "aligned_score"), "button_boxes_01");
  EXPECT_EQ(picked(kD4Seed4, "score"), "button_boxes_01");
  EXPECT_EQ(picked(kD4Seed4, "chamfer"), "button_boxes_01");
  EXPECT_EQ(picked(kD4Seed1005, "aligned_score"), "boxes_04");  // the recorded miss
  EXPECT_EQ(picked(kD4Seed1005, "chamfer"), "boxes_04");
  EXPECT_EQ(picked(kD4Seed1005, "score"), "button_boxes_02");
  EXPECT_EQ(picked(kD1Seed2, "aligned_score"), "blocks_03");
  EXPECT_EQ(picked(kD1Seed2, "score"), "blocks_03");
  EXPECT_EQ(picked(kD2Seed2, "aligned_score"), "markers_01");
  EXPECT_EQ(picked(kD2Seed2, "chamfer"), "markers_01");
  EXPECT_EQ(picked(kD2Seed2, "score"), "cans_02");
  EXPECT_EQ(picked(kD3Seed3, "aligned_score"), "bottles_01");
  EXPECT_EQ(picked(kD3Seed3, "score"), "cups_02");
}

TEST(SelectMatch, TheKeyIsTheRulesFigureHigherIsBetter) {
  gift::ObjectMatch m;
  m.score = 0.8;
  m.aligned_score = -0.4;
  m.chamfer_m = 0.003;
  EXPECT_EQ(gift::selection_key(m, "score"), 0.8);
  EXPECT_EQ(gift::selection_key(m, "aligned_score"), -0.4);
  EXPECT_EQ(gift::selection_key(m, "chamfer"), -0.003);
  EXPECT_THROW(gift::selection_key(m, "best"), gift::InputError);
  EXPECT_THROW(gift::select_match({}, "best"), gift::InputError);
}

// The selection does not depend on the order the matches come in, and it is
// the best by the key among the matches without an error.
TEST(SelectMatch, OrderDoesNotMatterAndErrorsAreSkipped) {
  std::mt19937 rng(8);
  for (const auto* figures : {&kD4Seed4, &kD4Seed1005, &kD1Seed2, &kD2Seed2, &kD3Seed3})
    for (const char* rule : {"aligned_score", "score", "chamfer"}) {
      const std::vector<gift::ObjectMatch> base = matches_of(*figures);
      const int expected = base[size_t(gift::select_match(base, rule))].object;
      for (int trial = 0; trial < 6; ++trial) {
        std::vector<gift::ObjectMatch> shuffled = base;
        std::shuffle(shuffled.begin(), shuffled.end(), rng);
        const int i = gift::select_match(shuffled, rule);
        ASSERT_GE(i, 0);
        EXPECT_EQ(shuffled[size_t(i)].object, expected) << rule;
        for (const gift::ObjectMatch& m : shuffled)
          if (m.error.empty()) {
            EXPECT_LE(gift::selection_key(m, rule), gift::selection_key(shuffled[size_t(i)], rule));
          }
        // The winner failing to map hands the selection to the next best.
        shuffled[size_t(i)].error = "mesh too small";
        const int j = gift::select_match(shuffled, rule);
        ASSERT_GE(j, 0);
        EXPECT_NE(shuffled[size_t(j)].object, expected);
        for (const gift::ObjectMatch& m : shuffled)
          if (m.error.empty()) {
            EXPECT_LE(gift::selection_key(m, rule), gift::selection_key(shuffled[size_t(j)], rule));
          }
      }
    }
}

TEST(SelectMatch, NoneLeftTiesAndNaN) {
  std::vector<gift::ObjectMatch> all = matches_of(kD4Seed4);
  for (gift::ObjectMatch& m : all) m.error = "no basis";
  EXPECT_EQ(gift::select_match(all, "aligned_score"), -1);
  EXPECT_EQ(gift::select_match({}, "score"), -1);
  // A tie goes to the lower scan index, wherever it sits in the list.
  std::vector<gift::ObjectMatch> tie = matches_of({{"a", 0.5, -0.5, 0.003}, {"b", 0.5, -0.5, 0.003}});
  std::swap(tie[0], tie[1]);
  EXPECT_EQ(tie[size_t(gift::select_match(tie, "aligned_score"))].object, 0);
  // A NaN figure is never selected.
  std::vector<gift::ObjectMatch> nan = matches_of(kD4Seed4);
  nan[2].aligned_score = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(gift::select_match(nan, "aligned_score"), 0);  // boxes_04, the best of the rest
}

}  // namespace
