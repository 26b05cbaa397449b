// Embree scene: flat curve end caps, self-intersection avoidance, instancing.
#include <gtest/gtest.h>

#include <cmath>

#include "camera.h"
#include "embree_scene.h"
#include "helix/core/error.h"
#include "helix/core/rng.h"
#include "render_test_scenes.h"
#include "studio.h"

namespace helix::render {
namespace {

SceneDescription one_wire(bool curves_as_meshes = false) {
  SceneDescription s;
  s.materials.push_back(test::white_diffuse());
  PrototypeDesc p;
  ShapeDesc shape;
  shape.curve = test::straight_wire(0, 10, 1.0);
  p.shapes.push_back(shape);
  s.prototypes.push_back(p);
  s.instances.push_back({});
  s.placement.axis = {0, 0, 1};  // cable space = world space
  s.placement.up = {0, 1, 0};
  s.settings.curves_as_meshes = curves_as_meshes;
  return s;
}

Ray ray(Vec3f o, Vec3f d) { return {o, normalize(d)}; }

TEST(RenderScene, CableToWorldIsIdentityForAxisZUpY) {
  const RigidTransform xf = cable_to_world(one_wire().placement);
  EXPECT_NEAR(distance(xf.point({1, 2, 3}), Vec3d(1, 2, 3)), 0, 1e-12);
}

TEST(RenderScene, CurveEndIsAFlatCapNotARoundedEnd) {
  for (bool as_mesh : {false, true}) {
    SceneDescription s = one_wire(as_mesh);
    EmbreeScene scene(s, {}, {});
    // Along the axis towards the z = 10 cut: the flat cap at exactly z = 10.
    for (float x : {0.0f, 0.5f, -0.8f}) {
      const auto hit = scene.intersect(ray({x, 0.3f, 20}, {0, 0, -1}));
      ASSERT_TRUE(hit) << "x " << x << " mesh " << as_mesh;
      EXPECT_NEAR(hit->p.z, 10.0f, 1e-3f);
      EXPECT_NEAR(hit->ng.z, 1.0f, 1e-4f);
      // And the z = 0 cut from below.
      const auto low = scene.intersect(ray({x, 0.3f, -20}, {0, 0, 1}));
      ASSERT_TRUE(low);
      EXPECT_NEAR(low->p.z, 0.0f, 1e-3f);
      EXPECT_NEAR(low->ng.z, -1.0f, 1e-4f);
    }
    // Across the wire just beyond the cut (where the fitted curve still extends): nothing.
    EXPECT_FALSE(scene.intersect(ray({5, 0, 10.2f}, {-1, 0, 0})));
    EXPECT_FALSE(scene.intersect(ray({5, 0, -0.2f}, {-1, 0, 0})));
    EXPECT_FALSE(scene.occluded({5, 0, 10.2f}, {-1, 0, 0}, 100));
    // Just inside: the round side at x = 1.
    const auto side = scene.intersect(ray({5, 0, 9.8f}, {-1, 0, 0}));
    ASSERT_TRUE(side);
    EXPECT_NEAR(side->p.x, 1.0f, as_mesh ? 0.02f : 2e-3f);
    EXPECT_NEAR(side->ng.x, 1.0f, 0.02f);
    // Oblique ray into the end face, the round part must not poke out above the cut.
    const auto oblique = scene.intersect(ray({0.2f, 0, 12}, {0.3f, 0, -1}));
    ASSERT_TRUE(oblique);
    EXPECT_LE(oblique->p.z, 10.0f + 1e-3f);
  }
}

TEST(RenderScene, CurveTangentFollowsTheWire) {
  SceneDescription s = one_wire();
  EmbreeScene scene(s, {}, {});
  const auto hit = scene.intersect(ray({5, 0.2f, 4}, {-1, 0, 0}));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(std::abs(hit->tangent.z), 1.0f, 1e-4f);
}

// Rays leaving a surface (offset origin, direction in the outer hemisphere) must not
// hit the same convex surface again.
TEST(RenderScene, NoSelfIntersectionAfterOffset) {
  SceneDescription s = one_wire();
  s.prototypes[0].shapes.push_back({test::uv_sphere({30, 40, 500}, 3.0f, 32, 64), {}, 0});  // far from the origin
  EmbreeScene scene(s, {}, {});
  Pcg32 rng(7);
  int tested = 0, failures = 0;
  for (int i = 0; i < 20000; ++i) {
    const bool sphere = i % 2;
    const Vec3f target = sphere ? Vec3f(30, 40, 500) : Vec3f(0, 0, 1 + 8 * rng.next_float());
    const float a = 6.2831853f * rng.next_float();
    const Vec3f origin = target + Vec3f(std::cos(a), std::sin(a), sphere ? 2 * rng.next_float() - 1 : 0) * 20.0f;
    const auto hit = scene.intersect(ray(origin, target - origin));
    if (!hit) continue;
    // Random outgoing direction in the hemisphere of the geometric normal.
    Vec3f d{2 * rng.next_float() - 1, 2 * rng.next_float() - 1, 2 * rng.next_float() - 1};
    if (length(d) < 1e-3f) continue;
    d = normalize(d);
    if (dot(d, hit->ng) < 0) d = -d;
    if (dot(d, hit->ng) < 1e-3f) continue;
    ++tested;
    const Vec3f o = offset_ray_origin(hit->p, hit->ng);
    if (scene.intersect(ray(o, d)) || scene.occluded(o, d, INFINITY)) ++failures;
  }
  EXPECT_GT(tested, 10000);
  EXPECT_EQ(failures, 0);
}

TEST(RenderScene, OffsetScalesWithMagnitude) {
  const Vec3f n{0, 0, 1};
  const Vec3f near = offset_ray_origin({0, 0, 0.001f}, n), far = offset_ray_origin({0, 0, 1e4f}, n);
  EXPECT_GT(near.z, 0.001f);
  EXPECT_GT(far.z, 1e4f);
  EXPECT_LT(far.z - 1e4f, 1.0f);
  EXPECT_GT(far.z - 1e4f, near.z - 0.001f);
}

TEST(RenderScene, InstancedFlattenedAndAutomaticAgree) {
  SceneDescription s = test::small_scene();
  EmbreeScene inst(s, {}, {Instancing::Instanced, false});
  EmbreeScene flat(s, {}, {Instancing::Flattened, false});
  EmbreeScene automatic(s, {}, {Instancing::Automatic, false});
  EXPECT_LT(inst.primitive_count(), flat.primitive_count());
  // The round wires of the small scene are flattened, anything tessellated stays instanced.
  EXPECT_GT(automatic.primitive_count(), inst.primitive_count());
  Pcg32 rng(3);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3f o{(rng.next_float() - 0.5f) * 40, -50, (rng.next_float() - 0.5f) * 16};
    const Ray r = ray(o, {0.05f * (rng.next_float() - 0.5f), 1, 0.05f * (rng.next_float() - 0.5f)});
    const auto a = inst.intersect(r), b = flat.intersect(r), c = automatic.intersect(r);
    ASSERT_EQ(a.has_value(), b.has_value());
    ASSERT_EQ(a.has_value(), c.has_value());
    if (!a) continue;
    ++hits;
    for (const auto& other : {b, c}) {
      EXPECT_NEAR(a->t, other->t, 1e-3f);
      EXPECT_EQ(a->element_id, other->element_id);
      EXPECT_EQ(a->material, other->material);
      EXPECT_NEAR(dot(a->ns, other->ns), 1.0f, 1e-3f);
    }
  }
  EXPECT_GT(hits, 200);
}

TEST(RenderScene, BadIndicesAreInputErrors) {
  SceneDescription s = one_wire();
  s.instances[0].prototype = 5;
  EXPECT_THROW(EmbreeScene(s, {}, {}), InputError);
  s = one_wire();
  s.prototypes[0].shapes[0].material = 3;
  EXPECT_THROW(EmbreeScene(s, {}, {}), InputError);
}

}  // namespace
}  // namespace helix::render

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
