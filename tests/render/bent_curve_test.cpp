// A round wire on a coiled cable path in the Embree scene: its sawn ends are flat caps in
// the path's normal planes (curves and their tessellation), and the clip planes, which
// as infinite planes cross the coil's other turns, remove nothing there.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "embree_scene.h"
#include "helix/geometry/path.h"
#include "helix/geometry/sweep.h"
#include "render_test_scenes.h"

namespace helix::render {
namespace {

// Coil radius 20 mm, pitch 10 mm, 2 turns (252 mm); the wire (r = 1) from 5 to 245 mm.
constexpr double kBegin = 5, kEnd = 245;

std::shared_ptr<const geometry::CablePath> coil() {
  return std::make_shared<const geometry::CablePath>(geometry::CablePath::coil(20, 10, 2));
}

SceneDescription coiled_wire(bool curves_as_meshes) {
  return test::one_curve_scene(
      geometry::fit_round_bspline(geometry::Centerline({}, coil()), 1.0, kBegin, kEnd, 1e-3), curves_as_meshes);
}

Ray ray(const Vec3d& o, const Vec3d& d) { return {Vec3f(o), Vec3f(normalize(d))}; }

TEST(BentCurve, EndsAreFlatCapsInThePathsNormalPlanes) {
  for (bool as_mesh : {false, true}) {
    SceneDescription s = coiled_wire(as_mesh);
    EmbreeScene scene(s, {}, {});
    for (const auto& [z, sign] : {std::pair{kEnd, 1.0}, std::pair{kBegin, -1.0}}) {
      const geometry::CutPlane plane = coil()->normal_plane(z);
      const Frame3d f = coil()->frame(z);
      for (double a : {0.0, 0.5, -0.7}) {
        // Along the path's tangent towards the cut face.
        const Vec3d start = plane.point + f.s * a + f.t * 0.2 + plane.normal * (sign * 3);
        const auto hit = scene.intersect(ray(start, plane.normal * -sign), 6);
        ASSERT_TRUE(hit) << "mesh " << as_mesh << " z " << z << " a " << a;
        EXPECT_NEAR(plane.signed_distance(Vec3d(hit->p)), 0, 2e-3) << "mesh " << as_mesh << " z " << z;
        EXPECT_GT(dot(Vec3d(hit->ng), plane.normal * sign), 0.999) << "mesh " << as_mesh << " z " << z;
      }
      // Across the wire just beyond the cut: nothing; just inside: its round side.
      const Vec3d beyond = coil()->position(z + sign * 0.3), inside = coil()->position(z - sign * 0.3);
      EXPECT_FALSE(scene.intersect(ray(beyond + f.s * 4, -f.s), 6)) << "mesh " << as_mesh << " z " << z;
      const auto side = scene.intersect(ray(inside + f.s * 4, -f.s), 6);
      ASSERT_TRUE(side) << "mesh " << as_mesh << " z " << z;
      EXPECT_NEAR(side->t, 3.0f, as_mesh ? 0.03f : 3e-3f);
    }
  }
}

// Three quarters of a turn from either end the wire lies on the far side of that end's
// plane (extended): it must still be there.
TEST(BentCurve, FarTurnsAreNotClippedByTheEndPlanes) {
  const double turn = coil()->length() / 2;
  for (double z : {kBegin + 0.75 * turn, kEnd - 0.75 * turn}) {
    const bool near_begin = z < 0.5 * (kBegin + kEnd);
    const geometry::CutPlane plane = coil()->normal_plane(near_begin ? kBegin : kEnd);
    const Vec3d p = coil()->position(z);
    ASSERT_GT((near_begin ? -1 : 1) * plane.signed_distance(p), 1.0) << "the test point must lie beyond the plane";
    SceneDescription s = coiled_wire(false);
    EmbreeScene scene(s, {}, {});
    const Frame3d f = coil()->frame(z);
    const auto hit = scene.intersect(ray(p + f.s * 4, -f.s), 6);
    ASSERT_TRUE(hit) << "z " << z;
    EXPECT_NEAR(hit->t, 3.0f, 3e-3f);
  }
}

}  // namespace
}  // namespace helix::render
