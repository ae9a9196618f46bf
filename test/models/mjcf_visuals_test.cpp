// The hand-written MJCF draws the URDF's visual meshes (their OBJ conversions) in the same body,
// at the same place and in the same colour, as visual-only geoms. MuJoCo 2.2 recentres every
// mesh on its centroid and moves the geom by the offset: the check is on the vertices as drawn.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "../common/tolerances.hpp"
#include "aerobull/model_tools/urdf_reader.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "model_test_support.hpp"

namespace aerobull::model_tools {
namespace {

using namespace test;

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = -Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  void add(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

/// Vertices of a mesh geom as MuJoCo draws them, in the frame of the geom's body [m].
Box drawnBounds(const mjModel* m, int geom) {
  const int mesh = m->geom_dataid[geom];
  const Eigen::Vector3d pos(m->geom_pos + 3 * geom);
  const Eigen::Quaterniond q(m->geom_quat[4 * geom], m->geom_quat[4 * geom + 1],
                             m->geom_quat[4 * geom + 2], m->geom_quat[4 * geom + 3]);
  Box box;
  for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
    const float* v = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + i);
    box.add(pos + q * Eigen::Vector3d(v[0], v[1], v[2]));
  }
  return box;
}

/// The committed OBJ's vertices placed by the URDF visual's origin, in the link frame [m].
Box expectedBounds(const std::string& obj, const urdf::Pose& origin) {
  Eigen::Vector3d lo, hi;
  objBounds(obj, lo, hi);
  const Eigen::Matrix3d R = rotationMatrix(origin.rotation);
  const Eigen::Vector3d t = translation(origin);
  Box box;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                            (corner & 4) ? hi.z() : lo.z());
    box.add(R * p + t);
  }
  return box;
}

TEST(ShippedVisuals, MjcfDrawsEveryUrdfMeshWhereTheUrdfPutsIt) {
  const urdf::ModelInterfaceSharedPtr urdf = readUrdf(shippedUrdf());
  const sim::ModelPtr model = sim::loadModel(shippedMjcf());
  const mjModel* m = model.get();
  const std::string obj_dir = sourceDir() + "/models/meshes/obj/";

  std::vector<bool> matched(m->ngeom, false);
  int urdf_meshes = 0;
  for (const auto& [name, link] : urdf->links_) {
    const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    for (const urdf::VisualSharedPtr& visual : link->visual_array) {
      if (!visual->geometry || visual->geometry->type != urdf::Geometry::MESH) continue;
      ++urdf_meshes;
      const auto& mesh = static_cast<const urdf::Mesh&>(*visual->geometry);
      const std::string stem = std::filesystem::path(mesh.filename).stem().string();
      ASSERT_GE(body, 0) << "no MJCF body for link " << name;
      const Box want = expectedBounds(obj_dir + stem + ".obj", visual->origin);
      int found = -1;
      for (int g = 0; g < m->ngeom && found < 0; ++g) {
        if (matched[g] || m->geom_bodyid[g] != body || m->geom_type[g] != mjGEOM_MESH) continue;
        if (stem != mj_id2name(m, mjOBJ_MESH, m->geom_dataid[g])) continue;
        const Box got = drawnBounds(m, g);
        if ((got.min - want.min).cwiseAbs().maxCoeff() < kMeshPlacementTol_m &&
            (got.max - want.max).cwiseAbs().maxCoeff() < kMeshPlacementTol_m) {
          found = g;
        }
      }
      ASSERT_GE(found, 0) << "link " << name << ": no mesh geom '" << stem << "' in body " << name
                          << " at the URDF origin (" << visual->origin.position.x << " "
                          << visual->origin.position.y << " " << visual->origin.position.z << ")";
      matched[found] = true;
      EXPECT_EQ(m->geom_contype[found], 0) << stem << " on " << name;
      EXPECT_EQ(m->geom_conaffinity[found], 0) << stem << " on " << name;
      EXPECT_EQ(m->geom_group[found], 2) << stem << " on " << name;
      if (visual->material) {
        const urdf::Color& c = visual->material->color;
        const float* rgba = m->geom_rgba + 4 * found;
        EXPECT_NEAR(rgba[0], c.r, kFloat32ColourTol) << stem << " on " << name;
        EXPECT_NEAR(rgba[1], c.g, kFloat32ColourTol) << stem << " on " << name;
        EXPECT_NEAR(rgba[2], c.b, kFloat32ColourTol) << stem << " on " << name;
        EXPECT_NEAR(rgba[3], c.a, kFloat32ColourTol) << stem << " on " << name;
      }
    }
  }
  EXPECT_GT(urdf_meshes, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_TRUE(m->geom_type[g] != mjGEOM_MESH || matched[g])
        << "mesh geom " << g << " (" << mj_id2name(m, mjOBJ_MESH, m->geom_dataid[g])
        << ") has no URDF visual";
  }
}

}  // namespace
}  // namespace aerobull::model_tools
