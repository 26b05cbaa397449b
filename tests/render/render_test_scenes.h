#pragma once
// Small scenes shared by the render tests.
#include <cmath>
#include <utility>

#include "helix/core/math.h"
#include "helix/render/description.h"

namespace helix::render::test {

/// Straight round wire along the cable (z) axis, cut at z0 and z1, radius r, as a
/// uniform B-spline whose control points extend two spacings past both cuts.
inline geometry::RoundBSpline straight_wire(double z0, double z1, double r, double x = 0, double y = 0) {
  geometry::RoundBSpline c;
  const int n = 8;
  const double h = (z1 - z0) / n;
  for (int k = -3; k <= n + 3; ++k)
    c.control_points.push_back({float(x), float(y), float(z0 + k * h), float(r)});
  c.z_begin = z0;
  c.z_end = z1;
  return c;
}

/// UV sphere, outward normals, counter-clockwise from outside.
inline geometry::TriangleMesh uv_sphere(const Vec3f& center, float radius, int rings = 24, int segments = 48) {
  geometry::TriangleMesh m;
  for (int i = 0; i <= rings; ++i) {
    const double theta = kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = kTwoPi * j / segments;
      const Vec3f n{float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)), float(std::cos(theta))};
      m.positions.push_back(center + n * radius);
      m.normals.push_back(n);
    }
  }
  const auto v = [&](int i, int j) { return std::uint32_t(i * segments + (j % segments)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i != 0) m.triangles.push_back({v(i, j), v(i + 1, j), v(i, j + 1)});
      if (i + 1 != rings) m.triangles.push_back({v(i, j + 1), v(i + 1, j), v(i + 1, j + 1)});
    }
  return m;
}

inline MaterialDesc white_diffuse() {
  MaterialDesc m;
  m.name = "white";
  m.model = MaterialModel::Diffuse;
  m.base_color = {1, 1, 1};
  return m;
}

/// A tiny scene: `wires` straight wires (curves) around the axis as instances of one
/// prototype, a sphere mesh prototype, a white material, uniform environment.
/// One white wire and nothing else, cable space = world space (axis +z, up +y).
inline SceneDescription one_curve_scene(geometry::RoundBSpline curve, bool curves_as_meshes = false) {
  SceneDescription s;
  s.materials.push_back(white_diffuse());
  PrototypeDesc p;
  ShapeDesc shape;
  shape.curve = std::move(curve);
  p.shapes.push_back(shape);
  s.prototypes.push_back(p);
  s.instances.push_back({});
  s.placements.at(0).axis = {0, 0, 1};
  s.placements.at(0).up = {0, 1, 0};
  s.settings.curves_as_meshes = curves_as_meshes;
  return s;
}

inline SceneDescription small_scene(int size = 32, int spp = 4) {
  SceneDescription s;
  s.materials.push_back(white_diffuse());
  MaterialDesc metal;
  metal.name = "mirrorish";
  metal.model = MaterialModel::Conductor;
  metal.eta = {{400, 700}, {0.2f, 0.3f}};
  metal.k = {{400, 700}, {3.0f, 4.0f}};
  metal.alpha_along = 0.05f;
  metal.alpha_across = 0.2f;
  s.materials.push_back(metal);
  PrototypeDesc wire;
  ShapeDesc shape;
  shape.curve = straight_wire(-20, 20, 1.5, 3.0, 0);
  shape.material = 1;
  wire.shapes.push_back(shape);
  s.prototypes.push_back(wire);
  PrototypeDesc core;
  ShapeDesc ball;
  ball.mesh = uv_sphere({0, 0, 0}, 2.0f, 12, 24);
  ball.material = 0;
  core.shapes.push_back(ball);
  s.prototypes.push_back(core);
  for (int i = 0; i < 6; ++i) {
    InstanceDesc inst;
    inst.prototype = 0;
    inst.rotation_about_axis_deg = 60.0f * i;
    inst.element_id = std::uint32_t(i + 1);
    inst.layer_id = 1;
    s.instances.push_back(inst);
  }
  InstanceDesc c;
  c.prototype = 1;
  s.instances.push_back(c);
  s.camera.orbit = Orbit{};
  EnvironmentDesc env;
  env.color = {0.8f, 0.9f, 1.0f};
  s.environment = env;
  AreaLightDesc key;
  key.position = {-40, -60, 60};
  key.target = {0, 0, 0};
  key.width = key.height = 20;
  key.intensity = 5;
  s.area_lights.push_back(key);
  DistantLightDesc sun;
  sun.direction = {0.3, -0.5, 1};
  sun.irradiance = 2;
  s.distant_lights.push_back(sun);
  s.settings.width = size;
  s.settings.height = size;
  s.settings.samples_per_pixel = spp;
  s.settings.min_samples = spp;
  s.settings.max_depth = 6;
  s.settings.threads = 1;
  return s;
}

}  // namespace helix::render::test
