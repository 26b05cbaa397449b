// Cameras: orbit placement, auto framing, projections.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "camera.h"
#include "helix/core/math.h"
#include "render_test_scenes.h"

namespace helix::render {
namespace {

TEST(RenderCamera, OrbitAutoFramingFitsTheBoxWithTheMargin) {
  const Bounds3d box{{-100, -5, -5}, {100, 5, 5}};
  CameraDesc desc;
  desc.orbit = Orbit{-35, 20, 0};
  desc.framing_margin = 0.1;
  const Camera cam(desc, box, 200, 100);
  double max_x = 0, max_y = 0;
  for (int i = 0; i < 8; ++i) {
    const Vec3d c{(i & 1) ? box.upper.x : box.lower.x, (i & 2) ? box.upper.y : box.lower.y,
                  (i & 4) ? box.upper.z : box.lower.z};
    const Vec3d v = c - cam.eye();
    const double z = dot(v, cam.forward());
    ASSERT_GT(z, 0);
    max_x = std::max(max_x, std::abs(dot(v, cam.right())) / z / (cam.tan_half_vertical_fov() * 2));
    max_y = std::max(max_y, std::abs(dot(v, cam.up())) / z / cam.tan_half_vertical_fov());
  }
  // The tighter axis touches 1 - margin exactly, the other stays inside.
  EXPECT_NEAR(std::max(max_x, max_y), 0.9, 1e-6);
  EXPECT_LE(std::min(max_x, max_y), 0.9 + 1e-9);
  // The ray through the image centre passes through the box centre.
  const Ray r = cam.generate_ray(100, 50, {0.5f, 0.5f});
  const Vec3d to_center = normalize(box.center() - cam.eye());
  EXPECT_NEAR(dot(Vec3d(r.direction), to_center), 1.0, 1e-6);
}

TEST(RenderCamera, OrthographicAutoHeightAndThinLensFocus) {
  const Bounds3d box{{-10, -10, -10}, {10, 10, 10}};
  CameraDesc desc;
  desc.projection = CameraDesc::Projection::Orthographic;
  desc.orbit = Orbit{0, 0, 0};
  desc.framing_margin = 0;
  const Camera ortho(desc, box, 100, 100);
  EXPECT_NEAR(ortho.ortho_height(), 20, 1e-9);
  // Parallel rays.
  EXPECT_NEAR(dot(ortho.generate_ray(0, 0, {}).direction, ortho.generate_ray(99, 99, {}).direction), 1, 1e-6);

  CameraDesc lens;
  lens.look_at = LookAt{{0, -100, 0}, {0, 0, 0}, {0, 0, 1}};
  lens.f_stop = 2;
  lens.focal_length_mm = 50;
  const Camera thin(lens, box, 64, 64);
  EXPECT_NEAR(thin.focus_distance(), 100, 1e-9);  // auto focus on the box centre
  EXPECT_NEAR(thin.lens_radius(), 12.5, 1e-9);
  // Rays through one pixel from different lens points meet on the focus plane.
  const Ray a = thin.generate_ray(20, 30, {0.1f, 0.2f}), b = thin.generate_ray(20, 30, {0.9f, 0.7f});
  const float ta = (0 - a.origin.y) / a.direction.y, tb = (0 - b.origin.y) / b.direction.y;
  EXPECT_LT(distance(a.origin + a.direction * ta, b.origin + b.direction * tb), 1e-3f);
}

}  // namespace
}  // namespace helix::render
