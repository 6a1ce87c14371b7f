#include "scene/csv_trajectory.h"

#include <gtest/gtest.h>

#include <numbers>

#include "scene/input_error.h"
#include "temp_dir.h"

namespace {

using scene::CsvTrajectory;

constexpr double kDegToRad = std::numbers::pi / 180.0;

const char* kThreeKnots =
    "# a comment line\n"
    "time_s,x_m,z_m,pitch_deg\n"
    "0.0,-0.30,0.04,0\n"
    "2.0,0.10,0.04,0\n"
    "\n"
    "4.0,0.20,0.14,30\r\n";

std::string error_of(std::string_view text) {
  try {
    CsvTrajectory::parse(text, "traj.csv");
  } catch (const scene::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTrajectory, ExactAtKnotsAndLinearBetween) {
  const auto traj = CsvTrajectory::parse(kThreeKnots, "traj.csv");
  ASSERT_EQ(traj.knots().size(), 3u);
  for (const auto& k : traj.knots()) {
    const auto p = traj.pose_at(k.time_s);
    EXPECT_EQ(p.x_m, k.pose.x_m);
    EXPECT_EQ(p.z_m, k.pose.z_m);
    EXPECT_EQ(p.pitch_rad, k.pose.pitch_rad);
  }
  const auto mid = traj.pose_at(3.0);
  EXPECT_NEAR(mid.x_m, 0.15, 1e-15);
  EXPECT_NEAR(mid.z_m, 0.09, 1e-15);
  EXPECT_NEAR(mid.pitch_rad, 15 * kDegToRad, 1e-15);
  const auto quarter = traj.pose_at(0.5);
  EXPECT_NEAR(quarter.x_m, -0.20, 1e-15);
}

TEST(CsvTrajectory, VelocityIsTheSegmentSlope) {
  const auto traj = CsvTrajectory::parse(kThreeKnots, "traj.csv");
  const auto v1 = traj.velocity_at(1.0);
  EXPECT_NEAR(v1.vx_m_s, 0.2, 1e-15);
  EXPECT_EQ(v1.vz_m_s, 0.0);
  const auto v2 = traj.velocity_at(2.0);  // a knot belongs to the segment it starts
  EXPECT_NEAR(v2.vx_m_s, 0.05, 1e-15);
  EXPECT_NEAR(v2.vz_m_s, 0.05, 1e-15);
  EXPECT_NEAR(v2.pitch_rate_rad_s, 15 * kDegToRad, 1e-15);
  // the curl rate shows as a rotation about -y
  EXPECT_NEAR(v2.angular_rad_s().y(), -15 * kDegToRad, 1e-15);
}

TEST(CsvTrajectory, HeldAtTheEnds) {
  const auto traj = CsvTrajectory::parse(kThreeKnots, "traj.csv");
  EXPECT_EQ(traj.pose_at(-5.0).x_m, -0.30);
  EXPECT_EQ(traj.pose_at(99.0).z_m, 0.14);
  EXPECT_EQ(traj.velocity_at(-1.0).vx_m_s, 0.0);
  EXPECT_EQ(traj.velocity_at(4.0).vz_m_s, 0.0);
  EXPECT_EQ(traj.velocity_at(10.0).pitch_rate_rad_s, 0.0);
}

TEST(CsvTrajectory, PoseRotatesTheCuttingEdgeUpForPositivePitch) {
  const auto traj = CsvTrajectory::parse(kThreeKnots, "traj.csv");
  const dem::Pose pose = traj.pose_at(4.0).to_pose();
  // a point ahead of the tool origin rises when the bucket curls
  const dem::Vec3 ahead = pose.orientation * dem::Vec3(1.0, 0.0, 0.0);
  EXPECT_NEAR(ahead.z(), std::sin(30 * kDegToRad), 1e-15);
  EXPECT_EQ(pose.position_m, dem::Vec3(0.20, 0.0, 0.14));
}

TEST(CsvTrajectory, BadInputNamesRowAndColumn) {
  EXPECT_EQ(error_of("time,x,z,pitch\n0,0,0,0\n"), "traj.csv:1: expected the header row time_s,x_m,z_m,pitch_deg");
  EXPECT_EQ(error_of("time_s,x_m,z_m,pitch_deg\n0,0,0,0\n1,0,abc,0\n"),
            "traj.csv:3:3: z_m: expected a number, got \"abc\"");
  EXPECT_EQ(error_of("time_s,x_m,z_m,pitch_deg\n0,0,0,0\n1,0,0\n"),
            "traj.csv:3: expected 4 values (time_s,x_m,z_m,pitch_deg), got 3");
  EXPECT_NE(error_of("time_s,x_m,z_m,pitch_deg\n1,0,0,0\n1,0,0,0\n").find("traj.csv:3:1: time_s: times must increase"),
            std::string::npos);
  EXPECT_EQ(error_of("time_s,x_m,z_m,pitch_deg\n"), "traj.csv:1: no data rows after the header");
  EXPECT_EQ(error_of("time_s,x_m,z_m,pitch_deg\n0,0,,0\n"), "traj.csv:2:3: z_m: expected a number, got \"\"");
}

// a path through the floor was accepted and drove the bucket into the floor slab
TEST(CsvTrajectory, ACuttingEdgeBelowTheFloorIsRefused) {
  EXPECT_EQ(error_of("time_s,x_m,z_m,pitch_deg\n0,0,0.01,0\n1,0.1,-0.02,0\n"),
            "traj.csv:3:3: z_m: the cutting edge at z = -0.02 m would lie below the bin's floor (z = 0)");
}

TEST(CsvTrajectory, LoadsFromFile) {
  scene_test::TempDir dir;
  const auto file = dir.write("t.csv", kThreeKnots);
  EXPECT_EQ(CsvTrajectory::load(file).end_time_s(), 4.0);
  EXPECT_THROW(CsvTrajectory::load(dir.path() / "missing.csv"), scene::InputError);
}

}  // namespace
