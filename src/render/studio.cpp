#include "studio.h"

#include <algorithm>
#include <cmath>

#include "helix/core/math.h"

namespace helix::render {

geometry::TriangleMesh cyclorama_mesh(const Vec3d& center, const Vec3d& back, double floor_z, double back_distance,
                                      double front_distance, double half_width, double curve_radius,
                                      double wall_height) {
  const Vec3d up{0, 0, 1};
  const Vec3d side = cross(back, up);  // (side, back, up) right-handed
  // Profile in the (back, up) plane: points and inward normals.
  struct P {
    double b, h, nb, nh;
  };
  std::vector<P> profile;
  profile.push_back({-front_distance, 0, 0, 1});
  constexpr int kBend = 24;
  for (int i = 0; i <= kBend; ++i) {
    const double a = (kPi / 2) * i / kBend;
    profile.push_back({back_distance + curve_radius * std::sin(a), curve_radius * (1 - std::cos(a)), -std::sin(a),
                       std::cos(a)});
  }
  profile.push_back({back_distance + curve_radius, std::max(wall_height, curve_radius * 1.01), -1, 0});

  geometry::TriangleMesh mesh;
  const Vec3d base{center.x, center.y, floor_z};
  for (const P& p : profile)
    for (int s = 0; s < 2; ++s) {
      const double x = s ? half_width : -half_width;
      mesh.positions.push_back(Vec3f(base + side * x + back * p.b + up * p.h));
      mesh.normals.push_back(Vec3f(back * p.nb + up * p.nh));
    }
  // Quad between profile points i, i+1; CCW seen from the normal side.
  for (std::uint32_t i = 0; i + 1 < profile.size(); ++i) {
    const std::uint32_t a = 2 * i, b = a + 1, c = a + 2, d = a + 3;  // a=(i,-w) b=(i,+w)
    mesh.triangles.push_back({a, c, b});
    mesh.triangles.push_back({b, c, d});
  }
  // Check the winding against the normal once (the profile direction fixes it).
  const auto& t = mesh.triangles.front();
  const Vec3f n = cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
  if (dot(n, mesh.normals[t[0]]) < 0)
    for (auto& tri : mesh.triangles) std::swap(tri[1], tri[2]);
  return mesh;
}

geometry::TriangleMesh floor_mesh(const Vec3d& center, double floor_z, double half_size) {
  geometry::TriangleMesh mesh;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      mesh.positions.push_back(Vec3f(Vec3d{center.x + (i ? half_size : -half_size), center.y + (j ? half_size : -half_size), floor_z}));
      mesh.normals.push_back({0, 0, 1});
    }
  mesh.triangles = {{0, 1, 3}, {0, 3, 2}};  // counter-clockwise seen from above
  return mesh;
}

StudioSetup build_studio(const SceneDescription& scene, const Bounds3d& cable_bounds, const Vec3d& view_forward) {
  StudioSetup setup;
  if (cable_bounds.empty()) return setup;
  const Vec3d center = cable_bounds.center();
  const Vec3d diag = cable_bounds.diagonal();
  const double size = std::max({diag.x, diag.y, diag.z, 1e-3});
  Vec3d back{view_forward.x, view_forward.y, 0};
  back = length_squared(back) > 1e-12 ? normalize(back) : Vec3d{0, 1, 0};
  const Vec3d up{0, 0, 1};
  const Vec3d side = cross(back, up);
  // Half extent of the cable box along the back direction.
  const double extent_back = 0.5 * (std::abs(diag.x * back.x) + std::abs(diag.y * back.y));

  const BackdropDesc& bd = scene.backdrop;
  if (bd.mode != BackdropDesc::Mode::None) {
    const double floor_z = cable_bounds.lower.z - std::max(bd.floor_offset, 0.0);
    const double radius = bd.curve_radius > 0 ? bd.curve_radius : 0.6 * size;
    WorldMesh wm;
    if (bd.shape == BackdropDesc::Shape::Floor)
      wm.mesh = floor_mesh(center, floor_z, kFloorExtent * size);
    else
      wm.mesh = cyclorama_mesh(center, back, floor_z, extent_back + 0.15 * size, 6 * size, 4 * size, radius,
                               radius + 4 * size);
    wm.material = bd.material;
    wm.is_backdrop = true;
    setup.backdrop = std::move(wm);
  }

  if (!scene.studio.enabled) return setup;
  // Softboxes at distance d from the cable centre, aimed at it. Radiance chosen so the
  // irradiance at the centre is about pi * intensity (a white diffuse surface facing
  // the key renders at ~intensity): E ~ L A cos / d^2.
  const double d = 1.6 * size;
  const auto softbox = [&](const Vec3d& dir, double w, double h, float intensity) {
    AreaLightDesc l;
    l.shape = AreaLightDesc::Shape::Rectangle;
    l.position = center + normalize(dir) * d;
    l.target = center;
    l.up = up;
    l.width = w;
    l.height = h;
    l.intensity = float(kPi * d * d / (w * h)) * intensity;
    l.color = scene.studio.color;
    l.two_sided = false;
    l.spread_deg = 90;
    l.visible_to_camera = false;
    return l;
  };
  const Vec3d front = -back;
  if (scene.studio.key_intensity > 0)
    setup.softboxes.push_back(softbox(front * 1.0 - side * 0.9 + up * 1.1, 0.9 * size, 0.9 * size, scene.studio.key_intensity));
  if (scene.studio.fill_intensity > 0)
    setup.softboxes.push_back(softbox(front * 1.0 + side * 1.2 + up * 0.35, 1.2 * size, 0.9 * size, scene.studio.fill_intensity));
  if (scene.studio.rim_intensity > 0)
    setup.softboxes.push_back(softbox(back * 0.35 + side * 0.3 + up * 1.2, 1.2 * size, 0.3 * size, scene.studio.rim_intensity));
  return setup;
}

}  // namespace helix::render
