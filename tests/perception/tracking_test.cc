// Assignment, tracker and CLEAR-MOT tests. Oracles: brute-force enumeration of assignments, and
// hand-counted CLEAR-MOT sequences.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <random>

#include "rhap/core/error.h"
#include "rhap/perception/assignment.h"
#include "rhap/perception/clear_mot.h"
#include "rhap/perception/person_tracker.h"
#include "support/error_text.h"

namespace rhap::perception {
namespace {

// Best (most pairs, then least cost) assignment by enumerating every injective partial map.
std::pair<int, double> brute_force(const MatX& c, double gate) {
  const int n = c.rows(), m = c.cols();
  std::pair<int, double> best{0, 0.0};
  std::vector<int> pick(n, -1);
  std::function<void(int, std::vector<char>&, int, double)> rec =
      [&](int i, std::vector<char>& used, int pairs, double cost) {
        if (i == n) {
          if (pairs > best.first || (pairs == best.first && cost < best.second - 1e-12))
            best = {pairs, cost};
          return;
        }
        rec(i + 1, used, pairs, cost);
        for (int j = 0; j < m; ++j)
          if (!used[j] && c(i, j) <= gate) {
            used[j] = 1;
            rec(i + 1, used, pairs + 1, cost + c(i, j));
            used[j] = 0;
          }
      };
  std::vector<char> used(m, 0);
  rec(0, used, 0, 0.0);
  return best;
}

TEST(Assignment, MatchesBruteForceOnRandomGatedProblems) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 5, m = 1 + (trial / 5) % 6;
    MatX c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c(i, j) = u(rng) < 0.2 ? INFINITY : u(rng);
    const double gate = 0.3 + 0.7 * u(rng);
    const std::vector<int> a = assign_min_cost(c, gate);
    int pairs = 0;
    double cost = 0.0;
    std::vector<int> cols;
    for (int i = 0; i < n; ++i)
      if (a[i] >= 0) {
        ASSERT_LE(c(i, a[i]), gate);
        cols.push_back(a[i]);
        ++pairs, cost += c(i, a[i]);
      }
    std::sort(cols.begin(), cols.end());
    ASSERT_TRUE(std::adjacent_find(cols.begin(), cols.end()) == cols.end());
    const auto [bp, bc] = brute_force(c, gate);
    ASSERT_EQ(pairs, bp) << "trial " << trial;
    ASSERT_NEAR(cost, bc, 1e-9) << "trial " << trial;
  }
}

TEST(Assignment, EmptyAndNaN) {
  EXPECT_TRUE(assign_min_cost(MatX(0, 3), 1.0).empty());
  EXPECT_EQ(assign_min_cost(MatX(2, 0), 1.0), (std::vector<int>{-1, -1}));
  MatX c(1, 1);
  c(0, 0) = NAN;
  EXPECT_THROW(assign_min_cost(c, 1.0), Error);
}

TEST(PersonTracker, KeepsIdsOfTwoCrossingPeopleThroughAShortOcclusion) {
  PersonTracker tracker;
  const double dt = 0.1;
  std::vector<int> first_ids;
  for (int k = 0; k <= 60; ++k) {
    const double t = k * dt;
    // Two people walking towards each other at 1 m/s, 1 m apart laterally; both unseen for
    // 0.5 s in the middle.
    const Vec2 a(-3.0 + t, 0.5), b(3.0 - t, -0.5);
    std::vector<Vec2> z;
    if (k < 25 || k > 30) z = {a, b};
    const std::vector<int> ids = tracker.update(t, z);
    if (k == 0) first_ids = ids;
    if (!z.empty()) {
      EXPECT_EQ(ids[0], first_ids[0]) << "t = " << t;
      EXPECT_EQ(ids[1], first_ids[1]) << "t = " << t;
    }
  }
  const auto tracks = tracker.confirmed(6.0);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracker.tracks_started(), 2);
  for (const PersonTrack& tr : tracks) EXPECT_NEAR(tr.velocity_mps.norm(), 1.0, 0.1);
}

TEST(PersonTracker, ConfirmsAfterHitsAndForgetsUnseenTracks) {
  TrackerParams p;
  p.confirm_hits = 3;
  p.max_unseen_s = 1.0;
  PersonTracker tracker(p);
  tracker.update(0.0, {Vec2(1, 1)});
  tracker.update(0.1, {Vec2(1, 1)});
  EXPECT_TRUE(tracker.confirmed(0.1).empty());  // two hits: still tentative
  tracker.update(0.2, {Vec2(1, 1)});
  EXPECT_EQ(tracker.confirmed(0.2).size(), 1u);
  tracker.update(1.1, {});
  EXPECT_EQ(tracker.tracks().size(), 1u);  // unseen 0.9 s: alive
  tracker.update(1.3, {});
  EXPECT_TRUE(tracker.tracks().empty());  // unseen 1.1 s: gone
  const std::vector<int> ids = tracker.update(1.4, {Vec2(1, 1)});
  EXPECT_EQ(ids[0], 1);  // a new identity
}

TEST(PersonTracker, RefinedMeasurementsUseTheMatchedTracksVelocity) {
  PersonTracker tracker;
  std::vector<Vec2> velocities;
  int calls = 0;
  // Matched detections are refined with the track's predicted velocity; births are not.
  const PersonTracker::Refine shift = [&](int j, const Vec2& v) {
    ++calls;
    velocities.push_back(v);
    EXPECT_EQ(j, 0);
    return Vec2(0.1 * tracker.tracks().size(), 5.0);  // far outside the gate: used anyway
  };
  tracker.update(0.0, {Vec2(0, 0)}, shift);
  EXPECT_EQ(calls, 0);  // a birth
  for (int k = 1; k <= 10; ++k) tracker.update(0.1 * k, {Vec2(0.1 * k, 0)});
  tracker.update(1.1, {Vec2(1.1, 0)}, shift);
  ASSERT_EQ(calls, 1);
  EXPECT_NEAR(velocities[0].x(), 1.0, 0.1);
  EXPECT_NEAR(velocities[0].y(), 0.0, 0.1);
  // The update moved towards the refined measurement (y = 5), not the raw one (y = 0).
  EXPECT_GT(tracker.tracks()[0].position_m.y(), 1.0);
  EXPECT_EQ(tracker.tracks_started(), 1);
  const PersonTracker::Refine nan = [](int, const Vec2&) { return Vec2(NAN, 0); };
  const Vec2 near = tracker.tracks()[0].position_m;
  EXPECT_ERROR_HAS(tracker.update(1.2, {near}, nan), "refined detection 0");
}

TEST(PersonTracker, RejectsBadInput) {
  PersonTracker tracker;
  tracker.update(1.0, {});
  EXPECT_THROW(tracker.update(0.5, {}), Error);
  EXPECT_THROW(tracker.update(2.0, {Vec2(NAN, 0)}), Error);
  TrackerParams p;
  p.gate_m = 0.0;
  EXPECT_THROW(PersonTracker{p}, Error);
}

TEST(ClearMot, CountsMatchesMissesFalsePositivesAndSwitches) {
  ClearMot mot;
  // Frame 1: both people found, 0.1 and 0.2 m off.
  mot.add_frame({{0, Vec2(0, 0)}, {1, Vec2(2, 0)}}, {{10, Vec2(0.1, 0)}, {11, Vec2(2, 0.2)}});
  // Frame 2: person 1 missed, a false positive far away.
  mot.add_frame({{0, Vec2(0, 0)}, {1, Vec2(2, 0)}}, {{10, Vec2(0, 0)}, {12, Vec2(5, 5)}});
  // Frame 3: person 0 now matched by hypothesis 13: an identity switch.
  mot.add_frame({{0, Vec2(0, 0)}, {1, Vec2(2, 0)}}, {{13, Vec2(0, 0.3)}, {11, Vec2(2, 0)}});
  const ClearMotResult& r = mot.result();
  EXPECT_EQ(r.ground_truth, 6);
  EXPECT_EQ(r.matches, 5);
  EXPECT_EQ(r.false_negatives, 1);
  EXPECT_EQ(r.false_positives, 1);
  EXPECT_EQ(r.id_switches, 1);
  EXPECT_NEAR(r.motp_m(), (0.1 + 0.2 + 0.0 + 0.3 + 0.0) / 5, 1e-12);
  EXPECT_NEAR(r.mota(), 1.0 - 3.0 / 6.0, 1e-12);
}

TEST(ClearMot, KeepsAValidCorrespondenceOverACloserNewcomer) {
  ClearMot mot;
  mot.add_frame({{0, Vec2(0, 0)}}, {{5, Vec2(0.3, 0)}});
  // Hypothesis 6 is closer, but 5 is still within the threshold: no switch, 6 is a FP.
  mot.add_frame({{0, Vec2(0, 0)}}, {{5, Vec2(0.3, 0)}, {6, Vec2(0.05, 0)}});
  EXPECT_EQ(mot.result().id_switches, 0);
  EXPECT_EQ(mot.result().false_positives, 1);
  EXPECT_NEAR(mot.result().motp_m(), 0.3, 1e-12);
}

TEST(ClearMot, DetectionsWithoutIdsCountNoSwitches) {
  ClearMot mot;
  for (int k = 0; k < 5; ++k) mot.add_frame({{0, Vec2(k, 0)}}, {{-1, Vec2(k, 0.1)}});
  EXPECT_EQ(mot.result().id_switches, 0);
  EXPECT_NEAR(mot.result().mota(), 1.0, 1e-12);
  EXPECT_THROW(mot.add_frame({{0, Vec2(0, 0)}, {0, Vec2(1, 0)}}, {}), Error);
  EXPECT_THROW(mot.add_frame({{0, Vec2(NAN, 0)}}, {}), Error);
}

}  // namespace
}  // namespace rhap::perception
