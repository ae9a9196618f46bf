// `aerobull model import`: the shipped URDF becomes a model equal to the hand-written MJCF, and
// a URDF with a COLLADA and a millimetre STL mesh becomes a loadable model in metres.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../common/tolerances.hpp"
#include "aerobull/model_tools/description_check.hpp"
#include "aerobull/model_tools/model_tool_error.hpp"
#include "aerobull/model_tools/urdf_import.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "model_test_support.hpp"

namespace aerobull::model_tools {
namespace {

using namespace test;
namespace fs = std::filesystem;

ImportOptions shippedImport(const std::string& out) {
  ImportOptions o;
  o.urdf_path = shippedUrdf();
  o.out_dir = out;
  o.search.packages["aerobull_models"] = sourceDir() + "/models";
  o.mjcf.floating_base = true;
  return o;
}

TEST(Import, ShippedUrdfEqualsTheHandWrittenMjcf) {
  ScratchDir dir;
  const ImportResult r = importUrdf(shippedImport(dir.path() + "/out"));
  const sim::ModelPtr imported = sim::loadModel(r.mjcf_path);
  const sim::ModelPtr hand = sim::loadModel(shippedMjcf());
  const SummaryRequest request = vehicleCheckRequest();
  const std::vector<CheckRow> rows =
      compareDescriptions(summarizeMjcf(imported.get(), "base", request, "imported"),
                          summarizeMjcf(hand.get(), "base", request, "hand-written"));
  ASSERT_GT(rows.size(), 50u);
  for (const CheckRow& row : rows) {
    EXPECT_TRUE(row.ok) << row.quantity << ": imported " << row.urdf << " hand-written "
                        << row.mjcf;
  }
  // the public names the plant looks up
  EXPECT_EQ(imported->nbody, hand->nbody);
  EXPECT_EQ(imported->njnt, hand->njnt);
  EXPECT_GE(mj_name2id(imported.get(), mjOBJ_JOINT, "root"), 0);
  for (const char* site : {"rotor1", "rotor5", "rotor8", "ee_contact"}) {
    EXPECT_GE(mj_name2id(imported.get(), mjOBJ_SITE, site), 0) << site;
  }
  EXPECT_GE(mj_name2id(imported.get(), mjOBJ_GEOM, "ee_tip"), 0);
}

TEST(Import, ShippedVisualMeshesBecomeObjWithNormals) {
  ScratchDir dir;
  const ImportResult r = importUrdf(shippedImport(dir.path() + "/out"));
  EXPECT_EQ(r.meshes, 7);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path() + "/out/meshes")) {
    EXPECT_EQ(entry.path().extension(), ".obj");
    EXPECT_NE(readText(entry.path().string()).find("\nvn "), std::string::npos) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 7);
  // the plate mesh is the 0.2 x 0.12 x 0.04 m battery plate plus its buckle, in metres
  Eigen::Vector3d lo, hi;
  objBounds(dir.path() + "/out/meshes/plate.obj", lo, hi);
  EXPECT_NEAR(lo.x(), -0.1, kMeshVertexTol_m);
  EXPECT_NEAR(hi.x(), 0.1, kMeshVertexTol_m);
  EXPECT_NEAR(hi.z(), 0.036, kMeshVertexTol_m);
}

TEST(Import, DaeAndMillimetreStlLoadInMetres) {
  ScratchDir dir;
  ImportOptions o;
  o.urdf_path = dataDir() + "/mesh_robot.urdf";
  o.out_dir = dir.path() + "/out";
  o.search.packages["test_meshes"] = dataDir();
  const ImportResult r = importUrdf(o);
  const sim::ModelPtr m = sim::loadModel(r.mjcf_path);
  EXPECT_EQ(m->nmesh, 2);

  // COLLADA: 4 x 2 x 1 cm declared with <unit meter="0.01"/>, z-up kept
  Eigen::Vector3d lo, hi;
  objBounds(dir.path() + "/out/meshes/box_cm.obj", lo, hi);
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(-0.02, -0.01, -0.005), kMeshVertexTol_m / 0.005)) << lo;
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(0.02, 0.01, 0.005), kMeshVertexTol_m / 0.005)) << hi;
  // ASCII STL in millimetres, scale 0.001 in the URDF: 10 x 20 x 30 mm from the origin
  objBounds(dir.path() + "/out/meshes/box_mm.obj", lo, hi);
  EXPECT_NEAR(lo.norm(), 0.0, kMeshVertexTol_m);
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(0.01, 0.02, 0.03), kMeshVertexTol_m / 0.01)) << hi;

  // MuJoCo sees metres too: a mesh geom's bounding radius about its centroid is the box's
  // half diagonal
  const int visual = mj_name2id(m.get(), mjOBJ_MESH, "box_cm");
  const int collision = mj_name2id(m.get(), mjOBJ_MESH, "box_mm");
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_dataid[g] == visual) {
      EXPECT_NEAR(m->geom_rbound[g], std::sqrt(0.02 * 0.02 + 0.01 * 0.01 + 0.005 * 0.005),
                  kMeshPlacementTol_m);
    }
    if (m->geom_dataid[g] == collision) {
      EXPECT_NEAR(m->geom_rbound[g], 0.5 * std::sqrt(0.01 * 0.01 + 0.02 * 0.02 + 0.03 * 0.03),
                  kMeshPlacementTol_m);
    }
  }

  // joint data and the URDF's world as MuJoCo's world
  const int hinge = mj_name2id(m.get(), mjOBJ_JOINT, "hinge");
  ASSERT_GE(hinge, 0);
  EXPECT_EQ(m->jnt_type[hinge], mjJNT_HINGE);
  EXPECT_TRUE(m->jnt_limited[hinge]);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * hinge], -1.0);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * hinge + 1], 1.0);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[hinge]], 0.1);
  EXPECT_DOUBLE_EQ(m->dof_frictionloss[m->jnt_dofadr[hinge]], 0.05);
  const int body = mj_name2id(m.get(), mjOBJ_BODY, "body");
  EXPECT_EQ(m->body_parentid[body], 0);
  EXPECT_DOUBLE_EQ(m->body_pos[3 * body + 2], 0.5);
  EXPECT_NEAR(mj_getTotalmass(m.get()), 1.2, kTypedMassSumTol_kg);
}

TEST(Import, RefusesANonEmptyOutputUnlessReplacing) {
  ScratchDir dir;
  const std::string out = dir.path() + "/out";
  fs::create_directories(out);
  { std::ofstream(out + "/keep.txt") << "user file"; }
  EXPECT_THROW(importUrdf(shippedImport(out)), std::runtime_error);
  EXPECT_TRUE(fs::exists(out + "/keep.txt"));
  ImportOptions o = shippedImport(out);
  o.replace = true;
  EXPECT_NO_THROW(importUrdf(o));
  EXPECT_FALSE(fs::exists(out + "/keep.txt"));
  EXPECT_TRUE(fs::exists(out + "/aerobull.xml"));
  // no staging folder is left beside the output
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename(), "out");
  }
}

}  // namespace
}  // namespace aerobull::model_tools
