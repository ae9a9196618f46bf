#include "mesh_builder.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

#include "aerobull/controller/angles.hpp"

namespace aerobull::model_tools::generator {
namespace {

using controller::kPi;

/// Unit u perpendicular to the unit axis a, and v = a x u, so that (u, v, a) is right-handed.
void perpendicularPair(const Eigen::Vector3d& a, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d helper =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = a.cross(helper).normalized();
  v = a.cross(u);
}

}  // namespace

int MeshBuilder::vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  vertices_.push_back({p, n});
  return static_cast<int>(vertices_.size()) - 1;
}

void MeshBuilder::triangle(int a, int b, int c) { faces_.push_back({a, b, c}); }

void MeshBuilder::box(const Eigen::Vector3d& c, const Eigen::Vector3d& half) {
  // one quad per face, corners counter-clockwise seen from outside
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = side;
      const int i1 = (axis + 1) % 3, i2 = (axis + 2) % 3;
      Eigen::Vector3d e1 = Eigen::Vector3d::Zero(), e2 = Eigen::Vector3d::Zero();
      e1[i1] = half[i1];
      e2[i2] = half[i2];
      // e1 x e2 points along +axis: swap on the negative side to keep the winding outward
      if (side < 0) std::swap(e1, e2);
      const Eigen::Vector3d centre = c + side * half[axis] * n.cwiseAbs();
      const int a = vertex(centre - e1 - e2, n), b = vertex(centre + e1 - e2, n);
      const int d = vertex(centre + e1 + e2, n), e = vertex(centre - e1 + e2, n);
      triangle(a, b, d);
      triangle(a, d, e);
    }
  }
}

void MeshBuilder::cylinder(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r,
                           int segments) {
  const Eigen::Vector3d a = (p1 - p0).normalized();
  Eigen::Vector3d u, v;
  perpendicularPair(a, u, v);
  // sides: a ring of vertex pairs with radial normals (smooth shading)
  std::vector<int> bottom, top;
  for (int i = 0; i <= segments; ++i) {
    const double phi = 2.0 * kPi * i / segments;
    const Eigen::Vector3d radial = std::cos(phi) * u + std::sin(phi) * v;
    bottom.push_back(vertex(p0 + r * radial, radial));
    top.push_back(vertex(p1 + r * radial, radial));
  }
  for (int i = 0; i < segments; ++i) {
    triangle(bottom[i], bottom[i + 1], top[i + 1]);
    triangle(bottom[i], top[i + 1], top[i]);
  }
  // caps: fans with their own vertices, so the edges stay sharp
  for (int cap = 0; cap < 2; ++cap) {
    const Eigen::Vector3d n = cap == 0 ? Eigen::Vector3d(-a) : a;
    const Eigen::Vector3d& p = cap == 0 ? p0 : p1;
    const int centre = vertex(p, n);
    std::vector<int> ring;
    for (int i = 0; i <= segments; ++i) {
      const double phi = 2.0 * kPi * i / segments;
      ring.push_back(vertex(p + r * (std::cos(phi) * u + std::sin(phi) * v), n));
    }
    for (int i = 0; i < segments; ++i) {
      if (cap == 0) {
        triangle(centre, ring[i + 1], ring[i]);
      } else {
        triangle(centre, ring[i], ring[i + 1]);
      }
    }
  }
}

void MeshBuilder::sphere(const Eigen::Vector3d& c, double r, int rings, int segments) {
  const int first = static_cast<int>(vertices_.size());
  for (int j = 0; j <= rings; ++j) {
    const double theta = kPi * j / rings;
    for (int i = 0; i <= segments; ++i) {
      const double phi = 2.0 * kPi * i / segments;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      vertex(c + r * n, n);
    }
  }
  const auto at = [&](int j, int i) { return first + j * (segments + 1) + i; };
  // (e_theta, e_phi, e_r) is right-handed: these windings face outward; the pole rows would
  // give zero-area triangles, which are left out
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < segments; ++i) {
      if (j != rings - 1) triangle(at(j, i), at(j + 1, i), at(j + 1, i + 1));
      if (j != 0) triangle(at(j, i), at(j + 1, i + 1), at(j, i + 1));
    }
  }
}

std::string MeshBuilder::toPly(const std::string& comment) const {
  std::string out = "ply\nformat ascii 1.0\ncomment " + comment + "\n";
  out += "element vertex " + std::to_string(vertices_.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "element face " + std::to_string(faces_.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  char line[160];
  // +0.0 turns -0 into 0 so the text does not depend on the sign of a zero
  const auto z = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
  for (const Vertex& vx : vertices_) {
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.5f %.5f %.5f\n", z(vx.p.x()), z(vx.p.y()),
                  z(vx.p.z()), z(vx.n.x()), z(vx.n.y()), z(vx.n.z()));
    out += line;
  }
  for (const auto& f : faces_) {
    std::snprintf(line, sizeof line, "3 %d %d %d\n", f[0], f[1], f[2]);
    out += line;
  }
  return out;
}

}  // namespace aerobull::model_tools::generator
