// OffscreenRenderer with DISPLAY unset: the picture is not blank, shows the moving body where
// the camera says it is, changes while the body moves, and the renderer refuses what it cannot
// render in full.
#include "aerobull/render/offscreen_renderer.hpp"
#include "aerobull/controller/angles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "../common/tolerances.hpp"
#include "aerobull/render/error.hpp"
#include "aerobull/render/overlays.hpp"
#include "aerobull/render/still.hpp"
#include "render_test_support.hpp"

namespace aerobull::render {
namespace {

using test::contains;
using test::differingPixels;
using test::kSliderGroup;

constexpr int kWidth = 640;
constexpr int kHeight = 360;
using controller::kPi;

// Luma variance [grey levels^2] above which a frame counts as "not blank". A blank frame (one
// clear colour) has variance exactly 0: llvmpipe is deterministic and nothing dithers. The
// slider scene's checker floor alone alternates between ~0.32 and ~0.14 grey (about 45 levels
// apart after lighting), i.e. a variance near (45/2)^2 ~ 500 where the floor fills the view,
// so 50 (a standard deviation of 7 levels) sits far from both.
constexpr double kMinLumaVariance = 50.0;

// Projected area of the slider's box on the side camera [px]: edge / distance x focal length.
double expectedBoxPixels() {
  const double focal_px = 0.5 * kHeight / std::tan(0.5 * test::kSideCameraFovy_deg * kPi / 180);
  const double edge_px = test::kSliderBoxEdge_m / test::kSideCameraDistance_m * focal_px;
  return edge_px * edge_px;
}

RenderSettings fastSettings(const CameraSpec& camera = CameraSpec::named("side")) {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.camera = camera;
  s.multisamples = 0;
  s.shadows = false;      // the body's shadow would count as "body pixels"
  s.reflections = false;  // so would its mirror image in the floor
  return s;
}

TEST(OffscreenRenderer, RendersWithoutDisplay) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  OffscreenRenderer renderer(sim->m, fastSettings());
  const Image image = renderer.render(sim->m, sim->d);
  EXPECT_EQ(image.width, kWidth);
  EXPECT_EQ(image.height, kHeight);
  EXPECT_EQ(image.rgb.size(), Image::bytesFor(kWidth, kHeight));
}

TEST(OffscreenRenderer, StillFrameIsNotBlank) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  RenderSettings settings = fastSettings();
  settings.sky = false;  // the sky gradient would make an empty frame vary, too
  OffscreenRenderer renderer(sim->m, settings);
  const Image scene = renderer.render(sim->m, sim->d);
  const double variance = test::lumaVariance(scene);
  RecordProperty("luma_variance", std::to_string(variance));
  EXPECT_GT(variance, kMinLumaVariance);

  // the measure does tell a blank frame apart: with every geom group hidden only the clear
  // colour is left
  for (auto& group : renderer.option().geomgroup) {
    group = 0;
  }
  const Image empty = renderer.render(sim->m, sim->d);
  EXPECT_LT(test::lumaVariance(empty), 1.0);
}

// the moving body is in view: hiding it changes about its projected area, and only there
TEST(OffscreenRenderer, MovingBodyIsInView) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  test::stepSliderTo(*sim, 1.0);  // slider at x = 0, in front of the side camera
  OffscreenRenderer renderer(sim->m, fastSettings());
  const Image with_body = renderer.render(sim->m, sim->d);
  renderer.option().geomgroup[kSliderGroup] = 0;
  const Image without_body = renderer.render(sim->m, sim->d);

  // the front face is the projected square; the top face adds a sliver (camera 0.2 m above
  // the top, looking down 14 deg), edges shade a few pixels either way
  const double expected = expectedBoxPixels();
  const auto changed = static_cast<double>(differingPixels(with_body, without_body));
  RecordProperty("body_pixels", std::to_string(changed));
  EXPECT_GT(changed, 0.5 * expected);
  EXPECT_LT(changed, 3.0 * expected);

  // at x = 0 the body is centred horizontally on this camera
  const auto [cx, cy] = test::differenceCentroid(with_body, without_body);
  EXPECT_NEAR(cx, 0.5 * kWidth, test::kCentroidWidthShare * kWidth);
  EXPECT_GT(cy, 0.0);
  EXPECT_LT(cy, 0.5 * kHeight);  // box centre 0.5 m up, above the optical axis at the path
}

TEST(OffscreenRenderer, FramesOneSecondApartDifferWhileTheBodyMoves) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  OffscreenRenderer renderer(sim->m, fastSettings());
  test::stepSliderTo(*sim, 0.5);
  const Image early = renderer.render(sim->m, sim->d);
  const Image early_again = renderer.render(sim->m, sim->d);
  test::stepSliderTo(*sim, 1.5);
  const Image late = renderer.render(sim->m, sim->d);

  // same state, same picture: differences below come from the motion alone
  EXPECT_EQ(differingPixels(early, early_again, 0), 0);
  // the box moved 1 m (about 2.5 box widths): it left its old place and covers a new one
  EXPECT_GT(static_cast<double>(differingPixels(early, late)), 1.5 * expectedBoxPixels());
}

TEST(OffscreenRenderer, TrackingCameraFollowsTheBody) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  OffscreenRenderer renderer(sim->m,
                             fastSettings(CameraSpec::tracking("slider", 2.5, 90.0, -15.0)));
  for (double t : {0.2, 1.8}) {
    test::stepSliderTo(*sim, t);
    renderer.option().geomgroup[kSliderGroup] = 1;
    const Image with_body = renderer.render(sim->m, sim->d);
    renderer.option().geomgroup[kSliderGroup] = 0;
    const Image without_body = renderer.render(sim->m, sim->d);
    const auto [cx, cy] = test::differenceCentroid(with_body, without_body);
    EXPECT_NEAR(cx, 0.5 * kWidth, test::kCentroidWidthShare * kWidth) << "t = " << t;
    EXPECT_NEAR(cy, 0.5 * kHeight, test::kCentroidHeightShare * kHeight) << "t = " << t;
  }
}

TEST(OffscreenRenderer, FreeCameraLooksWhereAsked) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  // looking at the slider's start from the front: the body is centred
  OffscreenRenderer renderer(
      sim->m, fastSettings(CameraSpec::free({test::kSliderStartX_m, 0, 0.5}, 3.0, 90, -10)));
  const Image with_body = renderer.render(sim->m, sim->d);
  renderer.option().geomgroup[kSliderGroup] = 0;
  const Image without_body = renderer.render(sim->m, sim->d);
  const auto [cx, cy] = test::differenceCentroid(with_body, without_body);
  EXPECT_NEAR(cx, 0.5 * kWidth, test::kCentroidWidthShare * kWidth);
  EXPECT_NEAR(cy, 0.5 * kHeight, test::kCentroidHeightShare * kHeight);
}

// two views side by side: each column is the picture its camera gives alone at that size
TEST(OffscreenRenderer, SecondViewIsCompositedBesideTheFirst) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  RenderSettings pair = fastSettings();
  pair.more_views = {CameraSpec::free({test::kSliderStartX_m, 0, 0.5}, 3.0, 90, -10)};
  OffscreenRenderer composite(sim->m, pair);
  const Image both = composite.render(sim->m, sim->d);
  ASSERT_EQ(both.width, kWidth);

  RenderSettings half = fastSettings();
  half.width = kWidth / 2;
  OffscreenRenderer left_alone(sim->m, half);
  half.camera = pair.more_views[0];
  OffscreenRenderer right_alone(sim->m, half);
  const Image left = left_alone.render(sim->m, sim->d);
  const Image right = right_alone.render(sim->m, sim->d);
  Image both_left;
  Image both_right;
  both_left.resize(kWidth / 2, kHeight);
  both_right.resize(kWidth / 2, kHeight);
  for (int y = 0; y < kHeight; ++y) {
    std::copy_n(both.pixel(0, y), 3 * kWidth / 2, both_left.rgb.begin() + 3 * (kWidth / 2) * y);
    std::copy_n(both.pixel(kWidth / 2, y), 3 * kWidth / 2,
                both_right.rgb.begin() + 3 * (kWidth / 2) * y);
  }
  // the same GL pipeline draws the same pixels: only rasterisation at the seam may differ
  const std::int64_t seam_px = 2 * kHeight;
  EXPECT_LE(test::differingPixels(both_left, left), seam_px);
  EXPECT_LE(test::differingPixels(both_right, right), seam_px);
  EXPECT_GT(test::differingPixels(left, right), seam_px) << "the two cameras see the same";
}

TEST(OffscreenRenderer, OverlayDrawsTextTopLeftOnly) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  OffscreenRenderer renderer(sim->m, fastSettings());
  const Overlay overlay = makeScenarioOverlay("contact", 0.6, 0.18, 13.2);
  const Image plain = renderer.render(sim->m, sim->d);
  const Image text = renderer.render(sim->m, sim->d, &overlay);
  std::int64_t top_left = 0;
  std::int64_t elsewhere = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const bool differs = std::memcmp(plain.pixel(x, y), text.pixel(x, y), 3) != 0;
      (x < kWidth / 2 && y < kHeight / 2 ? top_left : elsewhere) += differs ? 1 : 0;
    }
  }
  EXPECT_GT(top_left, 500);  // five lines of text on a shaded panel
  EXPECT_EQ(elsewhere, 0);
}

TEST(OffscreenRenderer, ContactForceArrowsAreDrawn) {
  auto sim = test::loadSim(test::kContactSceneXml);
  ASSERT_TRUE(sim);
  // 5 kg resting: ~49 N, drawn 0.01 m/N = 0.49 m tall and 0.02 m wide, well above the ball
  for (int i = 0; i < 250; ++i) {
    mj_step(sim->m, sim->d);
  }
  mj_forward(sim->m, sim->d);
  ASSERT_GT(sim->d->ncon, 0);

  RenderSettings s = fastSettings(CameraSpec::named("front"));
  s.contact.arrow_m_per_N = 0.01;
  s.contact.arrow_width_m = 0.02;
  OffscreenRenderer renderer(sim->m, s);
  const Image with_arrows = renderer.render(sim->m, sim->d);
  s.contact_forces = false;
  OffscreenRenderer plain(sim->m, s);
  const Image without_arrows = plain.render(sim->m, sim->d);
  // arrow: 0.39 m above the ball at 1.5 m, 0.02 m wide -> ~110 x 5 px, and the contact
  // point marker (hidden by the ball from this camera)
  EXPECT_GT(differingPixels(with_arrows, without_arrows), 200);
}

TEST(OffscreenRenderer, RotorThrustArrowsAreDrawnWhenAsked) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  test::stepSliderTo(*sim, 1.0);
  sim->d->ctrl[0] = 10.0;  // N
  mj_forward(sim->m, sim->d);
  ASSERT_NEAR(sim->d->actuator_force[0], 10.0, test::kActuatorForceTol_N);

  RenderSettings s = fastSettings();
  OffscreenRenderer plain(sim->m, s);
  s.rotor_thrust = true;
  s.thrust.arrow_m_per_N = 0.05;  // 0.5 m for 10 N
  s.thrust.arrow_width_m = 0.03;
  OffscreenRenderer arrows(sim->m, s);
  const Image a = plain.render(sim->m, sim->d);
  const Image b = arrows.render(sim->m, sim->d);
  // 0.5 m x 0.03 m at 3.5 m: ~62 x 4 px, plus the arrow head
  EXPECT_GT(differingPixels(a, b), 150);
}

TEST(OffscreenRenderer, ShadowsAndMultisamplingChangeThePicture) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  test::stepSliderTo(*sim, 1.0);
  const RenderSettings base = fastSettings();
  RenderSettings shadows = base;
  shadows.shadows = true;
  RenderSettings msaa = base;
  msaa.multisamples = 4;

  const Image plain = renderStill(sim->m, sim->d, base);
  const Image shadowed = renderStill(sim->m, sim->d, shadows);
  OffscreenRenderer msaa_renderer(sim->m, msaa);
  EXPECT_EQ(msaa_renderer.multisamples(), 4);
  const Image smoothed = msaa_renderer.render(sim->m, sim->d);

  // the box's shadow on the floor: a patch of about its footprint
  EXPECT_GT(differingPixels(plain, shadowed), 200);
  // anti-aliasing touches edge pixels only: some, but far fewer than the image
  const std::int64_t edge_pixels = differingPixels(plain, smoothed, 0);
  EXPECT_GT(edge_pixels, 50);
  EXPECT_LT(edge_pixels, kWidth * kHeight / 10);
  EXPECT_GT(test::lumaVariance(smoothed), kMinLumaVariance);
}

// a size above the model's <visual><global offwidth offheight> still renders in full
TEST(OffscreenRenderer, SizeIsNotLimitedByTheModelsOffscreenSize) {
  auto sim = test::loadSim(test::kContactSceneXml);  // offwidth 640, offheight 480
  ASSERT_TRUE(sim);
  RenderSettings s = fastSettings(CameraSpec::named("front"));
  s.width = 1280;
  s.height = 720;
  OffscreenRenderer renderer(sim->m, s);
  EXPECT_GE(renderer.context().offWidth, 1280);
  EXPECT_GE(renderer.context().offHeight, 720);
  const Image image = renderer.render(sim->m, sim->d);

  // every row and column was drawn: the top-right and bottom-left corners, outside a
  // 640x480 buffer, hold scene colours like the rest (floor below, background above)
  const Image small = renderStill(sim->m, sim->d, fastSettings(CameraSpec::named("front")));
  const std::uint8_t* bottom_right = image.pixel(1279, 719);
  const std::uint8_t* bottom_right_small = small.pixel(kWidth - 1, kHeight - 1);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(bottom_right[c], bottom_right_small[c], test::kCornerColourTol_levels)
        << "channel " << c;
  }
}

TEST(OffscreenRenderer, RefusesWhatItCannotRenderInFull) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  RenderSettings huge = fastSettings();
  huge.width = 1 << 16;  // beyond any llvmpipe renderbuffer (16384)
  huge.height = 16;
  try {
    OffscreenRenderer renderer(sim->m, huge);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_TRUE(contains(e.what(), "exceeds the OpenGL maximum renderbuffer size")) << e.what();
  }

  RenderSettings zero = fastSettings();
  zero.width = 0;
  EXPECT_THROW(OffscreenRenderer(sim->m, zero), RenderError);

  RenderSettings too_many_samples = fastSettings();
  too_many_samples.multisamples = 1024;
  EXPECT_THROW(OffscreenRenderer(sim->m, too_many_samples), RenderError);

  RenderSettings bad_font = fastSettings();
  bad_font.font_scale = 120;
  EXPECT_THROW(OffscreenRenderer(sim->m, bad_font), RenderError);

  EXPECT_THROW(OffscreenRenderer(sim->m, fastSettings(CameraSpec::named("nope"))), RenderError);
}

TEST(OffscreenRenderer, RefusesAModelOfAnotherStructure) {
  auto slider = test::loadSim(test::kSliderSceneXml);
  auto contact = test::loadSim(test::kContactSceneXml);
  ASSERT_TRUE(slider && contact);
  OffscreenRenderer renderer(slider->m, fastSettings());
  EXPECT_THROW(renderer.render(contact->m, contact->d), RenderError);
}

}  // namespace
}  // namespace aerobull::render
