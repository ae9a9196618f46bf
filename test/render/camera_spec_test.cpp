// CameraSpec: the --camera syntax and its resolution against a model.
#include "aerobull/render/camera_spec.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "../common/tolerances.hpp"
#include "aerobull/render/error.hpp"
#include "render_test_support.hpp"

namespace aerobull::render {
namespace {

using test::contains;

TEST(CameraSpec, ParsesEveryForm) {
  EXPECT_EQ(parseCameraSpec("").mode, CameraSpec::Mode::kDefaultFree);
  EXPECT_EQ(parseCameraSpec("free").mode, CameraSpec::Mode::kDefaultFree);

  const CameraSpec free = parseCameraSpec("free:1,2,0.5,3,90,-20");
  EXPECT_EQ(free.mode, CameraSpec::Mode::kFree);
  EXPECT_DOUBLE_EQ(free.lookat_m[0], 1.0);
  EXPECT_DOUBLE_EQ(free.lookat_m[1], 2.0);
  EXPECT_DOUBLE_EQ(free.lookat_m[2], 0.5);
  EXPECT_DOUBLE_EQ(free.distance_m, 3.0);
  EXPECT_DOUBLE_EQ(free.azimuth_deg, 90.0);
  EXPECT_DOUBLE_EQ(free.elevation_deg, -20.0);

  const CameraSpec track = parseCameraSpec("track:base");
  EXPECT_EQ(track.mode, CameraSpec::Mode::kTracking);
  EXPECT_EQ(track.name, "base");
  const CameraSpec track_pose = parseCameraSpec("track:base,2.5,120,-10");
  EXPECT_DOUBLE_EQ(track_pose.distance_m, 2.5);
  EXPECT_DOUBLE_EQ(track_pose.azimuth_deg, 120.0);
  EXPECT_DOUBLE_EQ(track_pose.elevation_deg, -10.0);

  const CameraSpec side = parseCameraSpec("side");
  EXPECT_EQ(side.mode, CameraSpec::Mode::kNamed);
  EXPECT_EQ(side.name, "side");
  EXPECT_EQ(parseCameraSpec("camera:free").name, "free");  // a model camera called "free"
}

TEST(CameraSpec, AListGivesOneViewPerValue) {
  const std::vector<CameraSpec> two = parseCameraViews("tracking,side");
  ASSERT_EQ(two.size(), 2U);
  EXPECT_EQ(two[0].name, "tracking");
  EXPECT_EQ(two[1].name, "side");
  // the commas of free: and track: parameters stay with their value
  const std::vector<CameraSpec> mixed =
      parseCameraViews("free:1,2,0.5,3,90,-20,track:base,2.5,120,-10");
  ASSERT_EQ(mixed.size(), 2U);
  EXPECT_EQ(mixed[0].mode, CameraSpec::Mode::kFree);
  EXPECT_DOUBLE_EQ(mixed[0].elevation_deg, -20.0);
  EXPECT_EQ(mixed[1].mode, CameraSpec::Mode::kTracking);
  EXPECT_DOUBLE_EQ(mixed[1].distance_m, 2.5);
  EXPECT_EQ(parseCameraViews("side").size(), 1U);
  EXPECT_THROW(parseCameraViews("side,,tracking"), std::invalid_argument);
  EXPECT_THROW(parseCameraViews("side,"), std::invalid_argument);
}

TEST(CameraSpec, RejectsMalformedValues) {
  for (const char* bad : {"free:1,2,3", "free:1,2,3,4,5,x", "free:1,2,3,4,5,nan",
                          "track:", "track:base,1,2", "camera:", "free:1,,3,4,5,6"}) {
    EXPECT_THROW(parseCameraSpec(bad), std::invalid_argument) << bad;
  }
}

TEST(CameraSpec, ResolvesAgainstTheModel) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  const mjvCamera side = resolveCamera(sim->m, CameraSpec::named("side"));
  EXPECT_EQ(side.type, mjCAMERA_FIXED);
  EXPECT_EQ(side.fixedcamid, mj_name2id(sim->m, mjOBJ_CAMERA, "side"));

  const mjvCamera track = resolveCamera(sim->m, CameraSpec::tracking("slider", 2.0, 90, -15));
  EXPECT_EQ(track.type, mjCAMERA_TRACKING);
  EXPECT_EQ(track.trackbodyid, mj_name2id(sim->m, mjOBJ_BODY, "slider"));
  EXPECT_DOUBLE_EQ(track.distance, 2.0);

  const mjvCamera free = resolveCamera(sim->m, CameraSpec::free({0, 0, 0}, 0.0, 45, -30));
  EXPECT_EQ(free.type, mjCAMERA_FREE);
  // a distance <= 0 asks for MuJoCo's default
  EXPECT_NEAR(free.distance, 1.5 * sim->m->stat.extent, test::kFreeCameraDistanceTol_m);
}

TEST(CameraSpec, MissingNamesAreClearErrors) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  try {
    resolveCamera(sim->m, CameraSpec::named("tracking"));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_TRUE(contains(e.what(), "camera 'tracking' not found")) << e.what();
    EXPECT_TRUE(contains(e.what(), "side")) << "lists the model's cameras: " << e.what();
  }
  EXPECT_THROW(resolveCamera(sim->m, CameraSpec::tracking("base")), RenderError);
}

}  // namespace
}  // namespace aerobull::render
