// The model loads without warnings and carries the names and joints other tools rely on
// (sim/model_names.hpp); loading problems give one clear line naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "aerobull/controller/angles.hpp"
#include "aerobull/controller/parameters.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "aerobull/sim/model_names.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#include "sim_test_support.hpp"

namespace aerobull::sim {
namespace {

using controller::kPi;
using test::kGeometryTolerance;

TEST(Model, VehicleAndSceneLoadWithoutWarnings) {
  // loadModel throws on any compiler message or MuJoCo warning
  EXPECT_NO_THROW(loadModel(vehicleModelPath()));
  ModelPtr scene;
  ASSERT_NO_THROW(scene = loadModel(defaultScenePath()));
  DataPtr data = makeData(scene.get());
  mj_forward(scene.get(), data.get());
  EXPECT_NO_THROW(throwIfMujocoWarning(data.get(), "forward"));
}

TEST(Model, PublicNamesExist) {
  ModelPtr m = loadModel(defaultScenePath());
  for (const char* name : names::kRotors) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, name), 0) << "site " << name;
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_ACTUATOR, name), 0) << "actuator " << name;
  }
  for (const char* joint :
       {names::kTiltJoint, names::kShiftJoint, names::kRootJoint, names::kEeJoint}) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_JOINT, joint), 0) << "joint " << joint;
  }
  for (const char* actuator : {names::kTiltServo, names::kShiftServo}) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_ACTUATOR, actuator), 0) << "actuator " << actuator;
  }
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, names::kBaseBody), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, names::kEeTipGeom), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, names::kWallGeom), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, names::kSideCamera), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, names::kTrackingCamera), 0);
  // a renderer needs at least 1280x720 offscreen
  EXPECT_GE(m->vis.global.offwidth, 1280);
  EXPECT_GE(m->vis.global.offheight, 720);
}

TEST(Model, JointsMatchThePaper) {
  const controller::VehicleGeometry geometry;
  ModelPtr m = loadModel(defaultScenePath());
  const int base = mj_name2id(m.get(), mjOBJ_BODY, names::kBaseBody);
  const int root = mj_name2id(m.get(), mjOBJ_JOINT, names::kRootJoint);
  EXPECT_EQ(m->jnt_type[root], mjJNT_FREE);
  EXPECT_EQ(m->jnt_bodyid[root], base);
  EXPECT_EQ(m->body_parentid[base], 0);

  // tilt: hinge about y_B through the back rotor centres (x = -L), +-90 deg
  const int tilt = mj_name2id(m.get(), mjOBJ_JOINT, names::kTiltJoint);
  const int tilt_body = m->jnt_bodyid[tilt];
  EXPECT_EQ(m->jnt_type[tilt], mjJNT_HINGE);
  EXPECT_EQ(m->body_parentid[tilt_body], base);
  EXPECT_NEAR(m->body_pos[3 * tilt_body], -geometry.L_m, kGeometryTolerance);
  EXPECT_NEAR(m->body_pos[3 * tilt_body + 1], 0.0, kGeometryTolerance);
  EXPECT_NEAR(m->body_pos[3 * tilt_body + 2], 0.0, kGeometryTolerance);
  EXPECT_NEAR(m->jnt_axis[3 * tilt + 1], 1.0, kGeometryTolerance);
  EXPECT_TRUE(m->jnt_limited[tilt]);
  EXPECT_NEAR(m->jnt_range[2 * tilt], -kPi / 2.0, kGeometryTolerance);
  EXPECT_NEAR(m->jnt_range[2 * tilt + 1], kPi / 2.0, kGeometryTolerance);

  // shift: slide along x_B over l in [0, L + L0 - l_S / 2] (the 0.18 m experiment limit is a
  // parameter of the controller, not the joint range)
  const int shift = mj_name2id(m.get(), mjOBJ_JOINT, names::kShiftJoint);
  EXPECT_EQ(m->jnt_type[shift], mjJNT_SLIDE);
  EXPECT_EQ(m->body_parentid[m->jnt_bodyid[shift]], base);
  EXPECT_NEAR(m->jnt_axis[3 * shift], 1.0, kGeometryTolerance);
  EXPECT_TRUE(m->jnt_limited[shift]);
  EXPECT_NEAR(m->jnt_range[2 * shift], 0.0, kGeometryTolerance);
  EXPECT_NEAR(m->jnt_range[2 * shift + 1], geometry.plateTravelMax_m(), kGeometryTolerance);
}

TEST(Model, EeTipIsAtTheGuidingFrameTip) {
  const controller::VehicleGeometry geometry;
  ModelPtr m = loadModel(vehicleModelPath());
  DataPtr d = makeData(m.get());
  // base at the origin, level, spring unloaded
  for (int k = 0; k < 3; ++k) d->qpos[k] = 0.0;
  mj_forward(m.get(), d.get());
  const int site = mj_name2id(m.get(), mjOBJ_SITE, names::kEeContactSite);
  const int tip = mj_name2id(m.get(), mjOBJ_GEOM, names::kEeTipGeom);
  ASSERT_GE(site, 0);
  EXPECT_NEAR(d->site_xpos[3 * site], geometry.eeTipX_m(), kGeometryTolerance);
  // the foremost point of the tip sphere is that site
  EXPECT_NEAR(d->geom_xpos[3 * tip] + m->geom_size[3 * tip], geometry.eeTipX_m(),
              kGeometryTolerance);
  EXPECT_NEAR(d->site_xpos[3 * site + 1], 0.0, kGeometryTolerance);
  EXPECT_NEAR(d->site_xpos[3 * site + 2], 0.0, kGeometryTolerance);
}

TEST(Model, OnlyTheContactsThatMatterAreEnabled) {
  ModelPtr m = loadModel(defaultScenePath());
  // nothing collides dynamically: every contact is an explicit pair
  EXPECT_EQ(m->opt.collision, mjCOL_PAIR);
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_contype[g], 0) << "geom " << g;
    EXPECT_EQ(m->geom_conaffinity[g], 0) << "geom " << g;
  }
  const int floor = mj_name2id(m.get(), mjOBJ_GEOM, "floor");
  const int wall = mj_name2id(m.get(), mjOBJ_GEOM, names::kWallGeom);
  const int tip = mj_name2id(m.get(), mjOBJ_GEOM, names::kEeTipGeom);
  const int base = mj_name2id(m.get(), mjOBJ_BODY, names::kBaseBody);
  auto onVehicle = [&](int g) {
    int body = m->geom_bodyid[g];
    while (body > 0 && body != base) body = m->body_parentid[body];
    return body == base;
  };
  auto nameOf = [&](int g) { return std::string(mj_id2name(m.get(), mjOBJ_GEOM, g)); };
  int tip_wall = 0, feet_floor = 0, crash_wall = 0;
  for (int p = 0; p < m->npair; ++p) {
    int vehicle = m->pair_geom1[p], other = m->pair_geom2[p];
    if (!onVehicle(vehicle)) std::swap(vehicle, other);
    ASSERT_TRUE(onVehicle(vehicle)) << "pair " << p << " does not involve the vehicle";
    ASSERT_FALSE(onVehicle(other)) << "pair " << p << " is a vehicle self-contact";
    if (vehicle == tip && other == wall) {
      ++tip_wall;
    } else if (other == floor && nameOf(vehicle).rfind("foot_", 0) == 0) {
      ++feet_floor;
    } else if (other == wall && nameOf(vehicle).rfind("crash_", 0) == 0) {
      ++crash_wall;
    } else {
      ADD_FAILURE() << "unexpected pair " << nameOf(vehicle) << " - " << nameOf(other);
    }
  }
  EXPECT_EQ(tip_wall, 1);
  EXPECT_EQ(feet_floor, 4);
  EXPECT_GE(crash_wall, 4);  // at least the four rotor pairs
}

/// Loading `path` throws ModelLoadError with a one-line message that names the file.
void expectOneLineErrorNaming(const std::string& path) {
  try {
    loadModel(path);
    FAIL() << "no exception";
  } catch (const ModelLoadError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ModelLoading, MissingFileGivesOneLineNamingTheFile) {
  const std::string path = "/nonexistent/dir/no_such_model.xml";
  expectOneLineErrorNaming(path);
}

TEST(ModelLoading, BrokenXmlGivesOneLineNamingTheFile) {
  const std::string path =
      test::writeTempFile("broken.xml", "<mujoco><worldbody><body name='a'></worldbody>");
  expectOneLineErrorNaming(path);
}

TEST(ModelLoading, SchemaErrorIsReported) {
  // 2.2: a range without limited="true" or autolimits is an error, and must say so
  try {
    loadModelFromString(
        "<mujoco><worldbody><body><joint type='slide' range='0 1'/><geom size='0.1'/>"
        "</body></worldbody></mujoco>",
        "no_autolimits.xml");
    FAIL() << "no exception";
  } catch (const ModelLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("no_autolimits.xml"), std::string::npos) << e.what();
  }
}

TEST(MujocoErrors, ErrorHandlerThrowsInsteadOfWaitingOnStdin) {
  installMujocoHandlers();
  EXPECT_THROW(mju_error("deliberate test error"), SimulationError);
}

TEST(MujocoErrors, WarningsAreRecordedAndRaised) {
  installMujocoHandlers();
  clearMujocoWarnings();
  mju_warning("deliberate test warning");
  try {
    throwIfMujocoWarning(nullptr, "unit test");
    FAIL() << "no exception";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("deliberate test warning"), std::string::npos);
  }
  // raised once, then forgotten
  EXPECT_NO_THROW(throwIfMujocoWarning(nullptr, "unit test"));
}

TEST(MujocoErrors, OneLine) {
  EXPECT_EQ(oneLine("XML Error: x\nElement 'a', line 3\n"), "XML Error: x; Element 'a', line 3");
}

}  // namespace
}  // namespace aerobull::sim
