// The studio: cyclorama and plain floor backdrops, softboxes, independence of the two.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "embree_scene.h"
#include "render_test_scenes.h"
#include "studio.h"

namespace helix::render {
namespace {

TEST(RenderStudio, CycloramaSitsBelowAndBehindTheCableAndFacesIt) {
  SceneDescription s = test::small_scene();
  s.studio.enabled = true;
  s.backdrop.mode = BackdropDesc::Mode::Visible;
  s.backdrop.floor_offset = 2;
  const Bounds3d box = cable_world_bounds(s);
  ASSERT_FALSE(box.empty());
  const Vec3d forward = normalize(Vec3d{0.3, 1, -0.4});  // camera looks towards +y, down
  const StudioSetup studio = build_studio(s, box, forward);
  ASSERT_TRUE(studio.backdrop);
  const geometry::TriangleMesh& m = studio.backdrop->mesh;
  const Vec3d c = box.center();
  double max_back = -1e30;
  const Vec3d back = normalize(Vec3d{forward.x, forward.y, 0});
  for (const Vec3f& p : m.positions) {
    EXPECT_GE(p.z, box.lower.z - 2 - 1e-3);
    max_back = std::max(max_back, dot(Vec3d(p) - c, back));
  }
  EXPECT_GT(max_back, 0.5 * length(box.diagonal()));  // the wall is behind the cable
  for (const auto& t : m.triangles) {
    const Vec3f a = m.positions[t[0]], b = m.positions[t[1]], d = m.positions[t[2]];
    const Vec3f n = cross(b - a, d - a);
    EXPECT_GT(dot(n, m.normals[t[0]]), 0);  // winding agrees with the shading normals
    // Normals face the cable side (the inside of the cyclorama).
    EXPECT_GT(dot(Vec3d(m.normals[t[0]]), c - Vec3d(a)), 0);
  }
  // Three softboxes aimed at the cable, above the floor, in front of the wall.
  ASSERT_EQ(studio.softboxes.size(), 3u);
  for (const AreaLightDesc& l : studio.softboxes) {
    EXPECT_GT(l.position.z, box.upper.z);
    EXPECT_LT(dot(l.position - c, back), max_back);
    EXPECT_GT(l.intensity, 0);
  }
  // Without the studio the backdrop stays (it does not depend on the softboxes)...
  s.studio.enabled = false;
  const StudioSetup lights_off = build_studio(s, box, forward);
  EXPECT_TRUE(lights_off.backdrop);
  EXPECT_TRUE(lights_off.softboxes.empty());
  // ...and without a backdrop nothing is added.
  s.backdrop.mode = BackdropDesc::Mode::None;
  const StudioSetup none = build_studio(s, box, forward);
  EXPECT_FALSE(none.backdrop);
}

TEST(RenderStudio, PlainFloorIsFlatFacesUpAndReachesPastTheView) {
  SceneDescription s = test::small_scene();
  s.backdrop.mode = BackdropDesc::Mode::Visible;
  s.backdrop.shape = BackdropDesc::Shape::Floor;
  const Bounds3d box = cable_world_bounds(s);
  const StudioSetup studio = build_studio(s, box, normalize(Vec3d{0, 1, -0.3}));
  ASSERT_TRUE(studio.backdrop);
  const geometry::TriangleMesh& m = studio.backdrop->mesh;
  const double size = std::max({box.diagonal().x, box.diagonal().y, box.diagonal().z});
  for (const Vec3f& p : m.positions) {
    EXPECT_FLOAT_EQ(p.z, float(box.lower.z));
    EXPECT_GT(std::abs(p.x - box.center().x), 1000 * size);
  }
  for (const auto& t : m.triangles) {
    const Vec3f a = m.positions[t[0]], b = m.positions[t[1]], d = m.positions[t[2]];
    EXPECT_GT(cross(b - a, d - a).z, 0);
    EXPECT_EQ(m.normals[t[0]], Vec3f(0, 0, 1));
  }
}

}  // namespace
}  // namespace helix::render
