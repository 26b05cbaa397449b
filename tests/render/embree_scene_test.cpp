// Embree scene: flat curve end caps, self-intersection avoidance, instancing.
#include <gtest/gtest.h>

#include <cmath>

#include "camera.h"
#include "embree_scene.h"
#include "helix/core/error.h"
#include "helix/core/rng.h"
#include "helix/geometry/bspline.h"
#include "render_test_scenes.h"
#include "studio.h"

namespace helix::render {
namespace {

SceneDescription one_wire(bool curves_as_meshes = false) {
  return test::one_curve_scene(test::straight_wire(0, 10, 1.0), curves_as_meshes);
}

Ray ray(Vec3f o, Vec3f d) { return {o, normalize(d)}; }

/// The wire of one_wire() bent as x = a z^2 (uniform cubic B-splines reproduce the slope
/// 2 a z of a quadratic exactly).
SceneDescription bent_wire(double a) {
  SceneDescription s = one_wire();
  for (auto& cp : s.prototypes[0].shapes[0].curve->control_points) cp[0] = float(a * double(cp[2]) * double(cp[2]));
  return s;
}

TEST(RenderScene, CableToWorldIsIdentityForAxisZUpY) {
  const RigidTransform xf = cable_to_world(one_wire().placements.at(0));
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

/// A square mesh in the plane y = 0 (normal -y), optionally with per-vertex tangents.
SceneDescription one_square(std::vector<Vec3f> tangents) {
  SceneDescription s = one_wire();
  geometry::TriangleMesh square;
  square.positions = {{-2, 0, 0}, {2, 0, 0}, {2, 0, 4}, {-2, 0, 4}};
  square.normals.assign(4, Vec3f(0, -1, 0));
  square.tangents = std::move(tangents);
  square.triangles = {{0, 2, 1}, {0, 3, 2}};
  s.prototypes[0].shapes[0].curve.reset();
  s.prototypes[0].shapes[0].mesh = std::move(square);
  return s;
}

TEST(RenderScene, MeshTangentIsTheWiresNotTheCableAxis) {
  // A swept wire's mesh carries its own direction: anisotropic finishes follow it.
  const Vec3f along_wire = normalize(Vec3f(1, 0, 1));
  const SceneDescription tangents = one_square(std::vector<Vec3f>(4, along_wire));  // the scene keeps a reference
  const EmbreeScene with(tangents, {}, {});
  const auto hit = with.intersect(ray({0.3f, -5, 1.7f}, {0, 1, 0}));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(dot(hit->tangent, along_wire), 1.0f, 1e-5f);
  // Without tangents (studio meshes, curve caps) the cable axis is the fallback.
  const SceneDescription no_tangents = one_square({});
  const EmbreeScene without(no_tangents, {}, {});
  const auto plain = without.intersect(ray({0.3f, -5, 1.7f}, {0, 1, 0}));
  ASSERT_TRUE(plain);
  EXPECT_NEAR(plain->tangent.z, 1.0f, 1e-5f);
}

TEST(RenderScene, CurvedWireShadesTheSegmentThatWasHit) {
  // A bent wire's interior and its two ends are separate Embree geometries (only the
  // ends carry the clip filter): every part must shade its own segment.
  constexpr double a = 0.02;
  const SceneDescription s = bent_wire(a);  // the scene keeps references into it
  EmbreeScene scene(s, {}, {});
  for (float z = 0.3f; z < 9.8f; z += 0.37f) {
    const float x = float(a) * z * z;
    const auto hit = scene.intersect(ray({x, 5, z}, {0, -1, 0}));
    ASSERT_TRUE(hit) << "z " << z;
    const float slope = float(2 * a) * hit->p.z;
    const Vec3f expected = normalize(Vec3f{slope, 0, 1});
    EXPECT_NEAR(std::abs(dot(hit->tangent, expected)), 1.0f, 2e-4f) << "z " << z;
  }
}

/// Rays down onto the bent wire x = a z^2 (radius 1) hit `traced` where they hit Embree's
/// cubic B-spline of it, to within `tolerance` of the diameter along the normal (so along
/// the ray within tolerance / cos: the offsets are at most 0.7 of the radius), with the
/// B-spline's shading normal and tangent, not the facets'. `on_tube`: the hit point and
/// the geometric normal are the exact tube's too.
void expect_traces_bent_wire(const EmbreeScene& traced, const SceneDescription& s, double a, double tolerance,
                             bool on_tube) {
  EmbreeScene::Options as_bspline;
  as_bspline.curves_as_chords = false;
  const EmbreeScene bspline(s, {}, as_bspline);
  const float along_ray = 1.5f * float(tolerance * 2.0) / 0.71f;
  for (float z = 0.4f; z < 9.6f; z += 0.29f)
    for (float offset : {-0.6f, -0.2f, 0.0f, 0.35f, 0.7f}) {
      const Ray r = ray({float(a) * z * z + offset, 5, z}, {0, -1, 0});
      const auto h = traced.intersect(r), ref = bspline.intersect(r);
      ASSERT_TRUE(h && ref) << "z " << z << " offset " << offset;
      EXPECT_NEAR(h->t, ref->t, along_ray) << "z " << z << " offset " << offset;
      EXPECT_GT(dot(h->ns, ref->ns), 1 - 1e-5f) << "z " << z << " offset " << offset;
      EXPECT_GT(std::abs(dot(h->tangent, ref->tangent)), 1 - 1e-5f) << "z " << z;
      if (!on_tube) continue;
      EXPECT_LT(length(h->p - ref->p), along_ray) << "z " << z << " offset " << offset;
      // The facet's own normal is off by up to pi / sides.
      EXPECT_GT(dot(h->ng, ref->ns), 1 - 1e-5f) << "z " << z << " offset " << offset;
    }
}

TEST(RenderScene, ChordsTraceTheBSplineWithinTheirToleranceAndShadeItsNormal) {
  constexpr double a = 0.08;
  const SceneDescription s = bent_wire(a);  // the scenes keep references into it
  EmbreeScene::Options as_bspline, as_chords;
  as_bspline.curves_as_chords = false;
  as_chords.curves_as_tubes = false;
  const EmbreeScene chords(s, {}, as_chords), bspline(s, {}, as_bspline);
  ASSERT_FALSE(chords.traces_tubes());
  ASSERT_GT(chords.primitive_count(), bspline.primitive_count());  // really traced as chords
  expect_traces_bent_wire(chords, s, a, EmbreeScene::kChordTolerance, false);
}

TEST(RenderScene, TubesTraceTheBSplineWithinTheirToleranceAndShadeOnIt) {
  // Each hit is moved onto the exact tube and shaded there.
  constexpr double a = 0.08;
  const SceneDescription s = bent_wire(a);
  const EmbreeScene tubes(s, {}, {});
  ASSERT_TRUE(tubes.traces_tubes());
  expect_traces_bent_wire(tubes, s, a, EmbreeScene::kChordTolerance + EmbreeScene::kTubeTolerance, true);
}

TEST(RenderScene, TubesOnlyWhereEveryWireFitsTheFlattenBudget) {
  SceneDescription s = one_wire();
  EXPECT_TRUE(EmbreeScene(s, {}, {}).traces_tubes());
  // Enough copies of the wire that their tubes would pass the budget, not their chords
  // (a wire has at least one chord per segment).
  const std::int64_t chords =
      std::int64_t(geometry::bspline_segment_count(s.prototypes[0].shapes[0].curve->control_points));
  const std::int64_t copies =
      EmbreeScene::kTubeBudgetBytes / (chords * EmbreeScene::tube_sides() * EmbreeScene::kBytesPerTubeQuad) + 1;
  s.instances.assign(std::size_t(copies), s.instances[0]);
  const EmbreeScene many(s, {}, {});
  EXPECT_FALSE(many.traces_tubes());
  EmbreeScene::Options no_tubes;
  no_tubes.curves_as_tubes = false;
  EXPECT_EQ(many.primitive_count(), EmbreeScene(s, {}, no_tubes).primitive_count());  // chords, flattened
}

// Rays leaving a surface (offset origin, direction in the outer hemisphere) must not
// hit the same convex surface again: for a tube, the hemisphere of the exact tube's
// normal, which near the shading terminator points into the facet that was hit.
class NoSelfIntersection : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(RenderScene, NoSelfIntersection, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Tubes" : "Chords"; });

TEST_P(NoSelfIntersection, AfterOffset) {
  SceneDescription s = one_wire();
  s.prototypes[0].shapes.push_back({test::uv_sphere({30, 40, 500}, 3.0f, 32, 64), {}, 0});  // far from the origin
  EmbreeScene::Options options;
  options.curves_as_tubes = GetParam();
  EmbreeScene scene(s, {}, options);
  ASSERT_EQ(scene.traces_tubes(), GetParam());
  Pcg32 rng(7);
  int tested = 0, failures = 0, tested_grazing = 0, failures_grazing = 0;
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
    if (sphere) continue;
    // A wire shades with its exact normal: a direction just above that tangent plane
    // (as a BSDF or light sample near the terminator) leaves the wire too, spawned as
    // the integrator spawns it.
    const Vec3f along = normalize(d - hit->ns * dot(d, hit->ns));
    const Vec3f grazing = normalize(along + hit->ns * 0.01f);
    ++tested_grazing;
    const Vec3f og = spawn_origin(*hit, grazing);
    if (scene.intersect(ray(og, grazing)) || scene.occluded(og, grazing, INFINITY)) ++failures_grazing;
  }
  EXPECT_GT(tested, 10000);
  EXPECT_EQ(failures, 0);
  EXPECT_GT(tested_grazing, 4000);
  EXPECT_EQ(failures_grazing, 0);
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
  // As chords: tubes instanced and flattened turn their facets differently.
  EmbreeScene inst(s, {}, {Instancing::Instanced, false, true, false});
  EmbreeScene flat(s, {}, {Instancing::Flattened, false, true, false});
  EmbreeScene automatic(s, {}, {Instancing::Automatic, false, true, false});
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
