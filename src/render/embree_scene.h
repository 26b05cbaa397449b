#pragma once
// The Embree scene: prototypes as instanced sub-scenes (or flattened into one world
// scene for benchmarks), round wires as exact round B-spline curves clipped at their
// cut planes by intersection/occlusion filters and closed by flat elliptic cap meshes,
// everything else as triangle meshes. Answers closest-hit and shadow queries with the
// world-space shading data the integrator needs.
#include <embree3/rtcore.h>

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "camera.h"
#include "helix/core/vector.h"
#include "helix/render/description.h"
#include "helix/render/render.h"
#include "transform.h"

namespace helix::render {

/// A world-space mesh added to the scene besides the cable (the studio backdrop).
struct WorldMesh {
  geometry::TriangleMesh mesh;
  std::uint32_t material = 0;
  bool is_backdrop = true;
};

struct SurfaceHit {
  float t = 0;
  Vec3f p;        // world position
  Vec3f ng;       // unit geometric normal, world, on the side of the shading normal
  Vec3f ns;       // unit shading normal, world
  Vec3f tangent;  // unit direction along the wire (for anisotropic metal), world
  std::uint32_t material = 0;
  std::int32_t element_id = -1;
  std::int32_t layer_id = -1;
  bool backdrop = false;
  /// Bound on the rounding error of p (world units): p is computed as origin + t dir,
  /// whose error grows with the distances involved, not with |p| alone.
  float p_error = 0;
};

/// Origin of a ray leaving the surface at `hit` towards `direction`: p pushed along the
/// geometric normal, to the side of the direction, past its error bound, then by the
/// Wachter & Binder ulp offset. Scales with the scene (lengths are in mm here).
Vec3f spawn_origin(const SurfaceHit& hit, const Vec3f& direction);

/// Wächter & Binder, "A Fast and Robust Method for Avoiding Self-Intersection", Ray
/// Tracing Gems (2019) ch. 6: move p along the geometric normal n by a fixed number of
/// float ulps (scaled with |p|, so no scene-size epsilon), or by a tiny absolute step
/// near the origin where ulps vanish.
Vec3f offset_ray_origin(const Vec3f& p, const Vec3f& n);

/// World-space bounding box of the cable (all instanced shapes, curves with radius).
Bounds3d cable_world_bounds(const SceneDescription& scene);

/// Tessellate a round B-spline into a tube mesh cut flat at its cut planes (for
/// settings.curves_as_meshes); capped.
geometry::TriangleMesh tessellate_round_bspline(const geometry::RoundBSpline& curve, int sides = 24,
                                                int rings_per_segment = 2);

class EmbreeScene {
 public:
  /// Instancing::Automatic flattens the instances of prototypes made of round-wire
  /// curves (helix bench, bench rope: 1.4x the traversal speed of instancing, 2.0 MiB
  /// against 1.2) while their flattened BVH stays within kFlattenBudgetBytes, and keeps
  /// tessellated prototypes instanced: flattened they rendered 1.2x faster too, but
  /// took 1.2 and 2.8 GB (bench rope, default scene) against 0.8 and 1.3 GB.
  struct Options {
    Instancing instancing = Instancing::Automatic;
    bool curves_as_meshes = false;
    /// Round wires as Embree round linear curves: chords through the wire's B-spline, as
    /// many per segment as keep them within kChordTolerance of it (bspline.h), with
    /// shading normals and tangents from the B-spline itself. Embree intersects a cone
    /// in closed form where a cubic curve takes an iterative search: on the bench rope
    /// 9% less render time at equal error, for 3.7 against 1.9 MiB (7-11 chords per
    /// segment); on the catalog scenes within +-3% either way (helix bench shows both).
    bool curves_as_chords = true;
    /// Chords as tubes of quads (tube_sides() round each) where all the scene's round
    /// wires fit flattened within kTubeBudgetBytes: Embree intersects a quad faster than
    /// a cone, but a large BVH of small facets loses it again. helix bench, 16 spp:
    /// bench rope (136 MiB of tubes) 1.2-1.27x the samples/s of chords; default scene,
    /// 6x36 rope (470 MiB) and aircraft 7x19 (366 MiB) 0.9-1.0x, also at 1600x1000;
    /// ACSR (12 MiB) 1.08x. A hit is moved onto the B-spline's exact tube and shaded
    /// there (normal, tangent, ray origin), so the facets only set the silhouette, to
    /// within kTubeTolerance. Needs curves_as_chords.
    bool curves_as_tubes = true;
  };
  /// Chord error allowed, relative to the wire's diameter (the curve fit's own tolerance).
  static constexpr double kChordTolerance = 1e-3;
  static constexpr std::int64_t kFlattenBudgetBytes = std::int64_t(512) << 20;
  /// Embree's memory per flattened curve segment (BVH and vertices; an estimate). A chord
  /// counts as one segment: measured about 110 B each on the bench rope, so the budget errs
  /// towards instancing.
  static constexpr std::int64_t kBytesPerCurveSegment = 160;
  /// Facet depth allowed for tubes, relative to the wire's diameter: at 4e-3 (25 sides)
  /// the thinner silhouettes darkened the bench rope by 0.35% against its reference and
  /// added 8% to its relMSE; at 1e-3 (50 sides) neither is measurable.
  static constexpr double kTubeTolerance = 1e-3;
  static constexpr std::int64_t kTubeBudgetBytes = std::int64_t(256) << 20;
  /// Embree's peak memory per tube facet (a quad: BVH, vertices, indices and the build's
  /// own): measured 140 B on the bench rope, 170 B on the aircraft 7x19 strand.
  static constexpr std::int64_t kBytesPerTubeQuad = 160;
  /// Facets round a tube: the fewest whose depth r (1 - cos(pi / n)) is within
  /// kTubeTolerance of the diameter 2 r.
  static std::uint32_t tube_sides();

  EmbreeScene(const SceneDescription& scene, std::vector<WorldMesh> world_meshes, const Options& options);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  std::optional<SurfaceHit> intersect(const Ray& ray, float t_max = INFINITY) const;
  bool occluded(const Vec3f& origin, const Vec3f& direction, float t_max) const;

  double build_time_s() const { return build_time_s_; }
  std::int64_t peak_bytes() const { return peak_bytes_.load(); }
  std::uint64_t primitive_count() const { return primitives_; }
  /// Round wires traced as quad tubes (Options::curves_as_tubes, and they fit)?
  bool traces_tubes() const { return tubes_; }

  /// Filter user data: reject curve hits before the begin cut plane or past the end
  /// one (geometry::CutPlane, in the geometry's space). A part near one end of a bent
  /// wire tests only that end's plane: the other plane, extended, crosses the wire's
  /// far turns (a coil).
  struct CurveClip {
    const std::array<float, 4>* control_points = nullptr;
    std::uint32_t first_segment = 0;  // segment of the geometry's primitive 0
    std::uint32_t chords = 0;         // chords per segment; 0 = Embree's cubic B-spline
    std::uint32_t tube_sides = 0;     // chords traced as tubes of this many quads
    bool clip_begin = true, clip_end = true;
    Vec3f begin_point{0, 0, 0}, begin_normal{0, 0, 1};
    Vec3f end_point{0, 0, 0}, end_normal{0, 0, 1};
  };

 private:
  enum class Kind : std::uint8_t { Mesh, Curve, Cap, World };
  struct GeomInfo {
    Kind kind = Kind::Mesh;
    std::uint32_t shape = 0;      // index in the prototype
    std::uint32_t instance = 0;   // flattened geometry only
    const geometry::TriangleMesh* mesh = nullptr;          // normals for interpolation
    const std::vector<std::array<float, 4>>* curve = nullptr;  // control points
    std::uint32_t first_segment = 0;  // curves: segment of primitive 0 (a wire is split in parts)
    std::uint32_t chords = 0;         // curves: chords per segment (0: traced as the B-spline)
    std::uint32_t tube_sides = 0;     // curves: chords as tubes of this many quads
    std::uint32_t material = 0;   // World only
    bool backdrop = false;        // World only
  };

  void build(const SceneDescription& scene);
  /// Per prototype: bake its instances into the top-level scene?
  std::vector<bool> flatten_plan(const SceneDescription& scene) const;
  void release();
  RTCScene build_prototype(const PrototypeDesc& prototype, const RigidTransform* to_world, std::uint32_t instance,
                           RTCScene target, std::vector<GeomInfo>& infos);
  void attach_mesh(RTCScene scene, const geometry::TriangleMesh& mesh, std::vector<GeomInfo>& infos, GeomInfo info);
  RTCGeometry attach_bspline(const std::vector<std::array<float, 4>>& cps, std::uint32_t first, std::uint32_t count);
  RTCGeometry attach_chords(const std::vector<std::array<float, 4>>& cps, std::uint32_t first, std::uint32_t count,
                            std::uint32_t chords);
  RTCGeometry attach_tube(const std::vector<std::array<float, 4>>& cps, std::uint32_t first, std::uint32_t count,
                          std::uint32_t chords);
  /// Would every round wire of the scene fit flattened as tubes?
  bool tubes_fit(const SceneDescription& scene) const;
  void attach_curve(RTCScene scene, const std::vector<std::array<float, 4>>& cps, const geometry::CutPlane& begin,
                    const geometry::CutPlane& end, const RigidTransform& space, std::vector<GeomInfo>& infos,
                    GeomInfo info);

  static bool memory_monitor(void* user, ssize_t bytes, bool post);

  const SceneDescription& scene_;
  Options options_;
  RTCDevice device_ = nullptr;
  RTCScene top_ = nullptr;
  std::vector<RTCScene> prototype_scenes_;
  std::vector<std::vector<GeomInfo>> prototype_geoms_;
  std::vector<GeomInfo> top_geoms_;
  std::vector<RigidTransform> instance_to_world_;
  std::vector<RigidTransform> cable_to_world_;  // one per SceneDescription::placements
  std::vector<WorldMesh> world_meshes_;
  // Owned geometry the infos point into (stable addresses).
  std::deque<geometry::TriangleMesh> owned_meshes_;
  std::deque<std::vector<std::array<float, 4>>> owned_curves_;
  std::deque<CurveClip> clips_;
  double build_time_s_ = 0;
  std::atomic<std::int64_t> current_bytes_{0}, peak_bytes_{0};
  std::uint64_t primitives_ = 0;
  bool tubes_ = false;  // round wires traced as quad tubes (Options::curves_as_tubes)
};

}  // namespace helix::render
