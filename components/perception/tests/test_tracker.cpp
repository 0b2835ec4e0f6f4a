#include "phri/perception/tracker.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace phri::perception;

namespace {
Detection at(double x, double y, double z, int cls = 0) {
  Detection d;
  d.cls = cls;
  d.centre_mm = {x, y, z};
  d.radius_mm = 50;
  return d;
}
int published(const Tracker& t, double now) {
  int n = 0;
  t.forEachPublished(now, [&](const Track&) { ++n; });
  return n;
}
}  // namespace

TEST(Tracker, AFlickerIsNeverPublished) {
  TrackingParams p;
  Tracker t(p);
  t.update({at(1000, 0, 0)}, 0.0);
  EXPECT_EQ(published(t, 0.0), 0);
  t.update({}, 1.0 / 30);
  EXPECT_EQ(published(t, 1.0 / 30), 0);
  t.update({at(1000, 0, 0)}, 2.0 / 30);  // not consecutive: still unconfirmed
  EXPECT_EQ(published(t, 2.0 / 30), 0);
  t.update({at(1002, 0, 0)}, 3.0 / 30);
  EXPECT_EQ(published(t, 3.0 / 30), 1);
}

TEST(Tracker, AVanishedObjectLeavesWithinThePersistence) {
  TrackingParams p;
  p.persistence_s = 0.2;
  Tracker t(p);
  double now = 0;
  for (int i = 0; i < 10; ++i, now += 1.0 / 30) t.update({at(1000, 0, 0)}, now);
  const double gone = now;
  for (; now < gone + 1.0; now += 1.0 / 30) {
    t.update({}, now);
    if (now - (gone - 1.0 / 30) > p.persistence_s + 1e-9) {
      EXPECT_EQ(published(t, now), 0) << "at " << now - gone;
    }
  }
  EXPECT_TRUE(t.tracks().empty());
}

TEST(Tracker, IdsStayAndVelocityIsEstimated) {
  TrackingParams p;
  Tracker t(p);
  std::uint32_t id_a = 0, id_b = 0;
  for (int i = 0; i < 60; ++i) {
    const double now = i / 30.0;
    t.update({at(1000 + 200 * now, 0, 0), at(0, 1500, 100 - 100 * now, 1)}, now);
    std::map<int, Track> by_cls;
    t.forEachPublished(now, [&](const Track& k) { by_cls[k.cls] = k; });
    if (i == 2) id_a = by_cls.at(0).id, id_b = by_cls.at(1).id;
    if (i > 2) {
      EXPECT_EQ(by_cls.at(0).id, id_a);
      EXPECT_EQ(by_cls.at(1).id, id_b);
    }
    if (i == 59) {
      EXPECT_NEAR(by_cls.at(0).velocity_mm_s.x(), 200, 10);
      EXPECT_NEAR(by_cls.at(1).velocity_mm_s.z(), -100, 10);
    }
  }
  EXPECT_EQ(t.tracksStarted(), 2u);
}

TEST(Tracker, ClassesNeverMix) {
  TrackingParams p;
  Tracker t(p);
  t.update({at(1000, 0, 0, 0)}, 0);
  t.update({at(1000, 0, 0, 1)}, 1.0 / 30);
  EXPECT_EQ(t.tracksStarted(), 2u);
}

TEST(Tracker, AnUnusableFrameAgesTracks) {
  TrackingParams p;
  Tracker t(p);
  t.update({at(1000, 0, 0)}, 0);
  t.update({at(1000, 0, 0)}, 1.0 / 30);
  t.age(1.0);
  EXPECT_TRUE(t.tracks().empty());
}

// Frames stamped alike (a simulator before its clock starts) still associate: one track, not one
// per frame.
TEST(Tracker, FramesWithTheSameStampAssociate) {
  TrackingParams p;
  Tracker t(p);
  for (int i = 0; i < 20; ++i) t.update({at(1000, 0, 0)}, 0.0);
  EXPECT_EQ(t.tracksStarted(), 1u);
  EXPECT_EQ(published(t, 0.0), 1);
}
