#include "embree_scene.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "helix/core/error.h"
#include "helix/core/frame.h"
#include "helix/core/math.h"
#include "helix/geometry/bspline.h"

namespace helix::render {
namespace {

using geometry::bspline_segment_count;
using geometry::evaluate_bspline;
using CurvePoint = geometry::BSplinePoint<float>;  // evaluated in float, as Embree does

/// Chords per B-spline segment for a wire traced as chords (EmbreeScene::Options).
std::uint32_t chords_per_segment(const std::vector<std::array<float, 4>>& cps) {
  float radius = 0;
  for (const auto& cp : cps) radius = std::max(radius, cp[3]);
  return geometry::bspline_chords_per_segment(cps, EmbreeScene::kChordTolerance * 2 * double(radius));
}

/// The B-spline point a hit (primitive prim at u) of a curve part stands for: with
/// `chords` per segment, chord k spans u in [k mod n, k mod n + 1] / n of segment k / n.
CurvePoint spline_point(const std::array<float, 4>* cps, std::uint32_t first_segment, std::uint32_t chords,
                        std::uint32_t prim, float u) {
  if (chords == 0) return evaluate_bspline(cps, first_segment + prim, u);
  return evaluate_bspline(cps, first_segment + prim / chords, (float(prim % chords) + u) / float(chords));
}

/// What flattening a prototype costs: its curve primitives (chords, or B-spline segments
/// when not traced as chords) and whether it holds tessellated shapes (which keep it
/// instanced, EmbreeScene::flatten_plan).
struct PrototypeCurves {
  std::int64_t primitives = 0;
  bool meshes = false;
};
PrototypeCurves prototype_curves(const PrototypeDesc& prototype, bool as_chords) {
  PrototypeCurves out;
  for (const ShapeDesc& shape : prototype.shapes) {
    if (shape.curve)
      out.primitives += std::int64_t(bspline_segment_count(shape.curve->control_points)) *
                        (as_chords ? chords_per_segment(shape.curve->control_points) : 1);
    out.meshes |= shape.mesh.has_value();
  }
  return out;
}

/// How many instances use each prototype.
std::vector<std::int64_t> prototype_uses(const SceneDescription& scene) {
  std::vector<std::int64_t> uses(scene.prototypes.size(), 0);
  for (const InstanceDesc& inst : scene.instances) ++uses[inst.prototype];
  return uses;
}

/// Where on its chord a tube facet's hit lies: facet j of chord k is quad k sides + j,
/// from ring k to ring k + 1, which Embree parametrizes with v along the chord.
struct ChordHit {
  std::uint32_t chord;
  float u;
};
ChordHit tube_chord_hit(std::uint32_t prim, float v, std::uint32_t sides) {
  return {prim / sides, std::clamp(v, 0.0f, 1.0f)};
}

constexpr std::uint32_t kInvalid = RTC_INVALID_GEOMETRY_ID;

void check_device(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE) throw std::runtime_error(std::string("Embree error ") + std::to_string(int(e)) + " in " + what);
}

Vec3f to_f(const Vec3d& v) { return Vec3f(v); }

// A point on the curve's centerline where it crosses a cut plane (cable space), found
// by bisection on the first segment (from the start or the end) whose end points
// bracket the plane.
struct CurveCrossing {
  bool found = false;
  std::uint32_t segment = 0;
  float u = 0;
  CurvePoint point;
};

CurveCrossing find_crossing(const std::vector<std::array<float, 4>>& cps, const geometry::CutPlane& plane,
                            bool from_end) {
  const std::uint32_t n = bspline_segment_count(cps);
  CurveCrossing result;
  const auto distance = [&](std::uint32_t s, float u) {
    return plane.signed_distance(Vec3d(evaluate_bspline(cps.data(), s, u).position));
  };
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t s = from_end ? n - 1 - k : k;
    const double z0 = distance(s, 0);
    const double z1 = distance(s, 1);
    if ((z0 <= 0 && z1 >= 0) || (z0 >= 0 && z1 <= 0)) {
      double lo = 0, hi = 1;
      const bool increasing = z1 > z0;
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double zm = distance(s, float(mid));
        if ((zm < 0) == increasing) lo = mid; else hi = mid;
      }
      result.found = true;
      result.segment = s;
      result.u = float(0.5 * (lo + hi));
      result.point = evaluate_bspline(cps.data(), s, result.u);
      result.point.position = to_f(plane.project(Vec3d(result.point.position)));  // exactly in the plane
      return result;
    }
  }
  return result;
}

// The cut of a (locally straight) tube of radius r with axis direction T by a plane of
// normal z: an ellipse with semi-axes r (across) and r / |T.z| (along T's projection).
// The polygon circumscribes the ellipse so that the cap closes the clipped tube
// without a gap. `outward` is +1 when the cap faces along z.
void add_elliptic_cap(geometry::TriangleMesh& mesh, const CurvePoint& c, const Vec3d& z, double outward, int sides) {
  const Vec3d t = normalize(Vec3d(c.derivative));
  Vec3d a = cross(z, t);
  if (length_squared(a) < 1e-12) a = {1, 0, 0};
  a = normalize(a);
  const Vec3d b = cross(z, a);
  const double cos_t = std::max(std::abs(dot(t, z)), 1e-3);
  const double grow = 1.0 / std::cos(kPi / sides);
  const double ra = c.radius * grow, rb = c.radius / cos_t * grow;
  const Vec3f n = to_f(z * outward);
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.push_back(c.position);
  mesh.normals.push_back(n);
  const Vec3d center(c.position);
  for (int j = 0; j < sides; ++j) {
    const double phi = kTwoPi * j / sides;
    mesh.positions.push_back(to_f(center + a * (ra * std::cos(phi)) + b * (rb * std::sin(phi))));
    mesh.normals.push_back(n);
  }
  // (a, b, z) is right-handed: increasing phi turns counter-clockwise about +z.
  for (int j = 0; j < sides; ++j) {
    const std::uint32_t v0 = base + 1 + std::uint32_t(j), v1 = base + 1 + std::uint32_t((j + 1) % sides);
    if (outward > 0) mesh.triangles.push_back({base, v0, v1});
    else mesh.triangles.push_back({base, v1, v0});
  }
}

}  // namespace

Vec3f offset_ray_origin(const Vec3f& p, const Vec3f& n) {
  constexpr float kOrigin = 1.0f / 32.0f, kFloatScale = 1.0f / 65536.0f, kIntScale = 256.0f;
  Vec3f out;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto of = static_cast<std::int32_t>(kIntScale * n[i]);
    const auto bits = std::bit_cast<std::int32_t>(p[i]);
    const float moved = std::bit_cast<float>(bits + (p[i] < 0 ? -of : of));
    out[i] = std::abs(p[i]) < kOrigin ? p[i] + kFloatScale * n[i] : moved;
  }
  return out;
}

Vec3f spawn_origin(const SurfaceHit& hit, const Vec3f& direction) {
  const Vec3f n = dot(direction, hit.ng) > 0 ? hit.ng : -hit.ng;
  return offset_ray_origin(hit.p + n * hit.p_error, n);
}

Bounds3d cable_world_bounds(const SceneDescription& scene) {
  Bounds3d box;
  for (const InstanceDesc& inst : scene.instances) {
    if (inst.prototype >= scene.prototypes.size()) continue;
    const RigidTransform xf = cable_to_world(scene, inst) * RigidTransform::rotation_z(radians(inst.rotation_about_axis_deg));
    for (const ShapeDesc& shape : scene.prototypes[inst.prototype].shapes) {
      if (shape.mesh)
        for (const Vec3f& p : shape.mesh->positions) box.extend(xf.point(Vec3d(p)));
      if (shape.curve && shape.curve->bent_cuts) {
        // A bent wire: its control points (a hull of the curve) grown by the radius.
        for (const auto& cp : shape.curve->control_points) {
          const double r = cp[3];
          for (int corner = 0; corner < 8; ++corner)
            box.extend(xf.point(Vec3d{cp[0] + ((corner & 1) ? r : -r), cp[1] + ((corner & 2) ? r : -r),
                                      cp[2] + ((corner & 4) ? r : -r)}));
        }
      } else if (shape.curve) {
        const auto& c = *shape.curve;
        const double zlo = std::min(c.z_begin, c.z_end), zhi = std::max(c.z_begin, c.z_end);
        for (const auto& cp : c.control_points) {
          const double r = cp[3];
          const Vec3d p{cp[0], cp[1], clamp(double(cp[2]), zlo, zhi)};
          box.extend(xf.point(p - Vec3d{r, r, 0}));
          box.extend(xf.point(p + Vec3d{r, r, 0}));
          box.extend(xf.point(p + Vec3d{r, -r, 0}));
          box.extend(xf.point(p + Vec3d{-r, r, 0}));
        }
      }
    }
  }
  return box;
}

geometry::TriangleMesh tessellate_round_bspline(const geometry::RoundBSpline& curve, int sides, int rings_per_segment) {
  geometry::TriangleMesh mesh;
  const auto& cps = curve.control_points;
  const std::uint32_t nseg = bspline_segment_count(cps);
  if (nseg == 0) return mesh;
  const geometry::CutPlane begin = curve.cut_begin(), end_plane = curve.cut_end();
  // Global parameter t in [0, nseg]; find where the centerline crosses both planes.
  const auto eval_t = [&](double t) {
    const auto s = std::min<std::uint32_t>(std::uint32_t(std::max(t, 0.0)), nseg - 1);
    return evaluate_bspline(cps.data(), s, float(t - s));
  };
  double t0 = 0, t1 = nseg;
  {
    const CurveCrossing a = find_crossing(cps, begin, false), b = find_crossing(cps, end_plane, true);
    if (a.found) t0 = a.segment + a.u;
    if (b.found) t1 = b.segment + b.u;
    if (t0 > t1) std::swap(t0, t1);
  }
  const int rings = std::max(2, int(std::ceil((t1 - t0) * rings_per_segment)) + 1);
  // Parallel-transported frame along the tube (no twist flips).
  Vec3d normal;
  std::vector<CurvePoint> pts(static_cast<std::size_t>(rings));
  for (int i = 0; i < rings; ++i) pts[std::size_t(i)] = eval_t(t0 + (t1 - t0) * i / (rings - 1));
  {
    const Vec3d t = normalize(Vec3d(pts[0].derivative));
    normal = Frame3d::from_normal(t).s;
  }
  for (int i = 0; i < rings; ++i) {
    const CurvePoint& c = pts[std::size_t(i)];
    const Vec3d t = normalize(Vec3d(c.derivative));
    normal = normalize(normal - t * dot(normal, t));
    const Vec3d binormal = cross(t, normal);
    const bool end_ring = i == 0 || i == rings - 1;
    const geometry::CutPlane& cut = i == 0 ? begin : end_plane;
    const double along = dot(t, cut.normal);
    for (int j = 0; j < sides; ++j) {
      const double phi = kTwoPi * j / sides;
      const Vec3d radial = normal * std::cos(phi) + binormal * std::sin(phi);
      Vec3d v = Vec3d(c.position) + radial * double(c.radius);
      if (end_ring && std::abs(along) > 1e-6) v -= t * (cut.signed_distance(v) / along);  // flat cut
      mesh.positions.push_back(to_f(v));
      mesh.normals.push_back(to_f(radial));
      mesh.tangents.push_back(to_f(t));
    }
  }
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < sides; ++j) {
      const auto v = [&](int a, int b) { return std::uint32_t(a * sides + (b % sides)); };
      mesh.triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j)});
      mesh.triangles.push_back({v(i, j + 1), v(i + 1, j + 1), v(i + 1, j)});
    }
  // Caps from the cut rings: outward along -T at the start, +T at the end.
  for (int end = 0; end < 2; ++end) {
    const int ring = end ? rings - 1 : 0;
    const CurvePoint& c = pts[std::size_t(ring)];
    const Vec3d t = normalize(Vec3d(c.derivative));
    const geometry::CutPlane& cut = end ? end_plane : begin;
    const double along = dot(t, cut.normal);
    const Vec3f n = to_f(cut.normal * (end ? 1.0 : -1.0));
    Vec3d center(c.position);
    if (std::abs(along) > 1e-6) center -= t * (cut.signed_distance(center) / along);
    const auto base = std::uint32_t(mesh.positions.size());
    mesh.positions.push_back(to_f(center));
    mesh.normals.push_back(n);
    mesh.tangents.push_back(to_f(t));
    for (int j = 0; j < sides; ++j) {
      mesh.positions.push_back(mesh.positions[std::size_t(ring * sides + j)]);
      mesh.normals.push_back(n);
      mesh.tangents.push_back(to_f(t));
    }
    for (int j = 0; j < sides; ++j) {
      const std::uint32_t a = base + 1 + std::uint32_t(j), b = base + 1 + std::uint32_t((j + 1) % sides);
      if (end) mesh.triangles.push_back({base, a, b});
      else mesh.triangles.push_back({base, b, a});
    }
  }
  return mesh;
}

// ---------------------------------------------------------------- EmbreeScene

namespace {

void curve_clip_filter(const RTCFilterFunctionNArguments* args);

}  // namespace

bool EmbreeScene::memory_monitor(void* user, ssize_t bytes, bool /*post*/) {
  auto* self = static_cast<EmbreeScene*>(user);
  const std::int64_t now = self->current_bytes_.fetch_add(bytes) + bytes;
  std::int64_t peak = self->peak_bytes_.load();
  while (now > peak && !self->peak_bytes_.compare_exchange_weak(peak, now)) {
  }
  return true;
}

EmbreeScene::EmbreeScene(const SceneDescription& scene, std::vector<WorldMesh> world_meshes, const Options& options)
    : scene_(scene), options_(options), world_meshes_(std::move(world_meshes)) {
  const auto start = std::chrono::steady_clock::now();
  for (const Placement& placement : scene.placements) cable_to_world_.push_back(cable_to_world(placement));
  if (cable_to_world_.empty()) cable_to_world_.push_back(cable_to_world(Placement{}));
  for (const InstanceDesc& inst : scene.instances) {
    if (inst.prototype >= scene.prototypes.size())
      throw InputError("render: instance refers to prototype " + std::to_string(inst.prototype) + " of " +
                       std::to_string(scene.prototypes.size()));
    if (inst.cable >= cable_to_world_.size())
      throw InputError("render: instance refers to cable " + std::to_string(inst.cable) + " of " +
                       std::to_string(cable_to_world_.size()));
    for (std::uint32_t m : inst.materials)
      if (m >= scene.materials.size()) throw InputError("render: instance material index out of range");
    instance_to_world_.push_back(cable_to_world_[inst.cable] *
                                 RigidTransform::rotation_z(radians(inst.rotation_about_axis_deg)));
  }
  for (const PrototypeDesc& proto : scene.prototypes)
    for (const ShapeDesc& shape : proto.shapes)
      if (shape.material >= scene.materials.size() && !scene.materials.empty())
        throw InputError("render: shape material index " + std::to_string(shape.material) + " out of range");

  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("Embree: cannot create a device");
  rtcSetDeviceMemoryMonitorFunction(device_, &EmbreeScene::memory_monitor, this);
  top_ = rtcNewScene(device_);
  try {
    build(scene);
  } catch (...) {
    release();
    throw;
  }
  build_time_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::uint32_t EmbreeScene::tube_sides() {
  return std::uint32_t(std::ceil(kPi / std::acos(1 - 2 * kTubeTolerance)));
}

bool EmbreeScene::tubes_fit(const SceneDescription& scene) const {
  const std::vector<std::int64_t> uses = prototype_uses(scene);
  std::int64_t quads = 0;
  for (std::size_t p = 0; p < scene.prototypes.size(); ++p) {
    const PrototypeCurves curves = prototype_curves(scene.prototypes[p], true);
    // Prototypes with meshes stay instanced (flatten_plan): their tubes are built once.
    quads += curves.primitives * (curves.meshes ? 1 : uses[p]) * tube_sides();
  }
  return quads * kBytesPerTubeQuad <= kTubeBudgetBytes;
}

std::vector<bool> EmbreeScene::flatten_plan(const SceneDescription& scene) const {
  std::vector<bool> flatten(scene.prototypes.size(), options_.instancing == Instancing::Flattened);
  if (options_.instancing != Instancing::Automatic || options_.curves_as_meshes) return flatten;
  const std::vector<std::int64_t> uses = prototype_uses(scene);
  const std::int64_t per_primitive = tubes_ ? tube_sides() * kBytesPerTubeQuad : kBytesPerCurveSegment;
  std::int64_t budget = kFlattenBudgetBytes;
  for (std::size_t p = 0; p < scene.prototypes.size(); ++p) {
    const PrototypeCurves curves = prototype_curves(scene.prototypes[p], options_.curves_as_chords);
    const std::int64_t bytes = curves.primitives * uses[p] * per_primitive;
    if (curves.primitives > 0 && !curves.meshes && bytes <= budget) {
      flatten[p] = true;
      budget -= bytes;
    }
  }
  return flatten;
}

void EmbreeScene::build(const SceneDescription& scene) {
  tubes_ = options_.curves_as_tubes && options_.curves_as_chords && !options_.curves_as_meshes && tubes_fit(scene);
  // Curves gain from spatial splits (HIGH); for tubes, HIGH took 3x the build time and
  // 1.3x the memory for no measurable speed (bench rope).
  rtcSetSceneBuildQuality(top_, tubes_ ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_HIGH);
  const std::vector<bool> flatten = flatten_plan(scene);
  prototype_geoms_.resize(scene.prototypes.size());
  prototype_scenes_.assign(scene.prototypes.size(), nullptr);
  for (std::size_t p = 0; p < scene.prototypes.size(); ++p) {
    if (flatten[p]) continue;
    RTCScene sub = rtcNewScene(device_);
    // Static geometry traced millions of times: spend more on the build (SAH with
    // spatial splits for the curves).
    rtcSetSceneBuildQuality(sub, tubes_ ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_HIGH);
    build_prototype(scene.prototypes[p], nullptr, 0, sub, prototype_geoms_[p]);
    rtcCommitScene(sub);
    prototype_scenes_[p] = sub;
  }
  // Instances keep geometry ids 0..n-1 in the top scene (flattened ones as placeholders),
  // so that world geometry ids follow them.
  top_geoms_.resize(scene.instances.size());
  for (std::uint32_t i = 0; i < scene.instances.size(); ++i) {
    const std::uint32_t proto = scene.instances[i].prototype;
    if (flatten[proto]) continue;
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, prototype_scenes_[proto]);
    const auto m = instance_to_world_[i].to_embree();
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m.data());
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(top_, g, i);
    rtcReleaseGeometry(g);
  }
  for (std::uint32_t i = 0; i < scene.instances.size(); ++i)
    if (flatten[scene.instances[i].prototype])
      build_prototype(scene.prototypes[scene.instances[i].prototype], &instance_to_world_[i], i, top_, top_geoms_);
  for (const WorldMesh& wm : world_meshes_) {
    GeomInfo info;
    info.kind = Kind::World;
    info.material = wm.material;
    info.backdrop = wm.is_backdrop;
    attach_mesh(top_, wm.mesh, top_geoms_, info);
  }
  rtcCommitScene(top_);
  check_device(device_, "scene build");
}

void EmbreeScene::release() {
  if (top_) rtcReleaseScene(top_);
  for (RTCScene s : prototype_scenes_)
    if (s) rtcReleaseScene(s);
  if (device_) rtcReleaseDevice(device_);
  top_ = nullptr;
  prototype_scenes_.clear();
  device_ = nullptr;
}

EmbreeScene::~EmbreeScene() { release(); }

RTCScene EmbreeScene::build_prototype(const PrototypeDesc& prototype, const RigidTransform* to_world,
                                      std::uint32_t instance, RTCScene target, std::vector<GeomInfo>& infos) {
  const RigidTransform identity;
  const RigidTransform& xf = to_world ? *to_world : identity;
  for (std::uint32_t s = 0; s < prototype.shapes.size(); ++s) {
    const ShapeDesc& shape = prototype.shapes[s];
    GeomInfo info;
    info.shape = s;
    info.instance = instance;
    const auto transformed = [&](const geometry::TriangleMesh& mesh) -> const geometry::TriangleMesh& {
      if (!to_world) return mesh;
      geometry::TriangleMesh& copy = owned_meshes_.emplace_back(mesh);
      for (Vec3f& p : copy.positions) p = to_f(xf.point(Vec3d(p)));
      for (Vec3f& n : copy.normals) n = to_f(xf.vector(Vec3d(n)));
      for (Vec3f& t : copy.tangents) t = to_f(xf.vector(Vec3d(t)));
      return copy;
    };
    if (shape.mesh) {
      info.kind = Kind::Mesh;
      attach_mesh(target, transformed(*shape.mesh), infos, info);
    }
    if (shape.curve && shape.curve->control_points.size() >= 4) {
      const geometry::RoundBSpline& curve = *shape.curve;
      if (options_.curves_as_meshes) {
        info.kind = Kind::Mesh;
        attach_mesh(target, transformed(owned_meshes_.emplace_back(tessellate_round_bspline(curve))), infos, info);
        continue;
      }
      // Caps from the cable-space curve, then everything moved to the target space.
      geometry::TriangleMesh caps;
      const geometry::CutPlane begin = curve.cut_begin(), end = curve.cut_end();
      const CurveCrossing lo = find_crossing(curve.control_points, begin, false);
      const CurveCrossing hi = find_crossing(curve.control_points, end, true);
      if (lo.found) add_elliptic_cap(caps, lo.point, begin.normal, -1, 64);
      if (hi.found) add_elliptic_cap(caps, hi.point, end.normal, +1, 64);
      const std::vector<std::array<float, 4>>* cps = &curve.control_points;
      if (to_world) {
        auto& copy = owned_curves_.emplace_back(curve.control_points);
        for (auto& cp : copy) {
          const Vec3d p = xf.point({cp[0], cp[1], cp[2]});
          cp = {float(p.x), float(p.y), float(p.z), cp[3]};
        }
        cps = &copy;
      }
      info.kind = Kind::Curve;
      attach_curve(target, *cps, begin, end, xf, infos, info);
      if (!caps.triangles.empty()) {
        info.kind = Kind::Cap;
        attach_mesh(target, transformed(owned_meshes_.emplace_back(std::move(caps))), infos, info);
      }
    }
  }
  return target;
}

void EmbreeScene::attach_mesh(RTCScene scene, const geometry::TriangleMesh& mesh, std::vector<GeomInfo>& infos,
                              GeomInfo info) {
  if (mesh.triangles.empty() || mesh.positions.empty()) return;
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), mesh.positions.size()));
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    v[3 * i] = mesh.positions[i].x;
    v[3 * i + 1] = mesh.positions[i].y;
    v[3 * i + 2] = mesh.positions[i].z;
  }
  auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                  3 * sizeof(std::uint32_t), mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t vi = mesh.triangles[i][k];
      if (vi >= mesh.positions.size()) {
        rtcReleaseGeometry(g);
        throw InputError("render: mesh triangle index out of range");
      }
      idx[3 * i + k] = vi;
    }
  rtcCommitGeometry(g);
  const std::uint32_t id = rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  primitives_ += mesh.triangles.size();
  info.mesh = &mesh;
  if (infos.size() <= id) infos.resize(id + 1);
  infos[id] = info;
}

namespace {

/// The run of segments [begin, end) of a wire that need no clipping: from the first
/// segment wholly inside the begin plane to the last wholly inside the end plane. The
/// uniform cubic B-spline stays in the convex hull of its four control points and its
/// radius likewise, so such a segment cannot produce a hit the clip filter would
/// reject. Empty (begin == end) when the two ends' runs meet: every part then tests
/// both planes.
struct SegmentRun {
  std::uint32_t begin = 0, end = 0;
};

SegmentRun unclipped_segments(const std::vector<std::array<float, 4>>& cps, std::uint32_t nseg,
                              const geometry::CutPlane& begin, const geometry::CutPlane& end) {
  // A float's rounding of the filter's own test is far below this margin.
  const double scale = 1e-5 * (length(begin.point) + length(end.point));
  const auto inside = [&](std::uint32_t i, const geometry::CutPlane& plane, double sign) {
    double nearest = INFINITY, rmax = 0;
    for (std::uint32_t k = 0; k < 4; ++k) {
      const auto& c = cps[i + k];
      nearest = std::min(nearest, sign * plane.signed_distance(Vec3d(c[0], c[1], c[2])));
      rmax = std::max(rmax, double(std::abs(c[3])));
    }
    return nearest - rmax - scale - 1e-5 * rmax >= 0;
  };
  std::uint32_t first = 0, last = nseg;
  while (first < nseg && !inside(first, begin, +1)) ++first;
  while (last > 0 && !inside(last - 1, end, -1)) --last;
  if (first >= last) return {};
  return {first, last};
}

}  // namespace

RTCGeometry EmbreeScene::attach_bspline(const std::vector<std::array<float, 4>>& cps, std::uint32_t first,
                                        std::uint32_t count) {
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_ROUND_BSPLINE_CURVE);
  // The parts of a wire share its control points (they outlive the scene, as info.curve
  // assumes): one copy, not one per part.
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, cps.data(), 0, 4 * sizeof(float),
                             cps.size());
  auto* idx = static_cast<std::uint32_t*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(std::uint32_t), count));
  for (std::uint32_t i = 0; i < count; ++i) idx[i] = first + i;
  return g;
}

RTCGeometry EmbreeScene::attach_chords(const std::vector<std::array<float, 4>>& cps, std::uint32_t first,
                                       std::uint32_t count, std::uint32_t chords) {
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
  const std::uint32_t n = count * chords;
  auto* vertices = static_cast<std::array<float, 4>*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), n + 1));
  for (std::uint32_t k = 0; k <= n; ++k) {
    const CurvePoint p = k < n ? spline_point(cps.data(), first, chords, k, 0.0f)
                               : spline_point(cps.data(), first, chords, n - 1, 1.0f);
    vertices[k] = {p.position.x, p.position.y, p.position.z, p.radius};
  }
  auto* idx = static_cast<std::uint32_t*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(std::uint32_t), n));
  // Each chord joins its neighbours (no sphere inside the wire where two meet).
  auto* flags = static_cast<std::uint8_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_FLAGS, 0, RTC_FORMAT_UCHAR, 1, n));
  for (std::uint32_t k = 0; k < n; ++k) {
    idx[k] = k;
    flags[k] = std::uint8_t((k > 0 ? RTC_CURVE_FLAG_NEIGHBOR_LEFT : 0) | (k + 1 < n ? RTC_CURVE_FLAG_NEIGHBOR_RIGHT : 0));
  }
  return g;
}

RTCGeometry EmbreeScene::attach_tube(const std::vector<std::array<float, 4>>& cps, std::uint32_t first,
                                     std::uint32_t count, std::uint32_t chords) {
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_QUAD);
  const std::uint32_t n = count * chords, sides = tube_sides();
  // Rings at the chords' ends, in a frame carried along the wire by parallel transport
  // (no twist, so each facet stays nearly planar); the vertices lie on the exact tube.
  auto* vertices = static_cast<std::array<float, 3>*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), std::size_t(n + 1) * sides));
  Vec3f normal{0, 0, 0};
  for (std::uint32_t k = 0; k <= n; ++k) {
    const CurvePoint c = k < n ? spline_point(cps.data(), first, chords, k, 0.0f)
                               : spline_point(cps.data(), first, chords, n - 1, 1.0f);
    const Vec3f t = normalize(c.derivative);
    normal = k == 0 ? Vec3f(Frame3f::from_normal(t).s) : normalize(normal - t * dot(normal, t));
    const Vec3f binormal = cross(t, normal);
    for (std::uint32_t j = 0; j < sides; ++j) {
      const float phi = float(kTwoPi) * float(j) / float(sides);
      const Vec3f v = c.position + (normal * std::cos(phi) + binormal * std::sin(phi)) * c.radius;
      vertices[std::size_t(k) * sides + j] = {v.x, v.y, v.z};
    }
  }
  // Quad (ring k: j, j + 1; ring k + 1: j + 1, j): Embree's hit (u, v) is (0, 0) at the
  // first vertex, (1, 0) at the second, (0, 1) at the fourth, so v runs along the chord.
  auto* quads = static_cast<std::array<std::uint32_t, 4>*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(std::uint32_t), std::size_t(n) * sides));
  for (std::uint32_t k = 0; k < n; ++k)
    for (std::uint32_t j = 0; j < sides; ++j) {
      const std::uint32_t a = k * sides + j, b = k * sides + (j + 1) % sides;
      quads[std::size_t(k) * sides + j] = {a, b, b + sides, a + sides};
    }
  return g;
}

void EmbreeScene::attach_curve(RTCScene scene, const std::vector<std::array<float, 4>>& cps,
                               const geometry::CutPlane& cable_begin, const geometry::CutPlane& cable_end,
                               const RigidTransform& space, std::vector<GeomInfo>& infos, GeomInfo info) {
  const std::uint32_t nseg = bspline_segment_count(cps);
  if (nseg == 0) return;
  // Only the segments near a cut need the clip filter: the interior of a wire is its own
  // geometry without one, so Embree neither calls back for its hits nor stops its SIMD
  // traversal there (most curve hits are interior ones).
  // The planes in the space of the control points.
  const geometry::CutPlane begin{space.point(cable_begin.point), space.vector(cable_begin.normal)};
  const geometry::CutPlane end{space.point(cable_end.point), space.vector(cable_end.normal)};
  const SegmentRun interior = unclipped_segments(cps, nseg, begin, end);
  const std::uint32_t chords = options_.curves_as_chords ? chords_per_segment(cps) : 0;
  // Cross-sections of a straight cable: every part may test both (they are parallel).
  const bool both = interior.begin == interior.end || (cable_begin.axial() && cable_end.axial());
  const auto attach = [&](std::uint32_t first, std::uint32_t count, bool clip_begin, bool clip_end) {
    if (count == 0) return;
    const std::uint32_t sides = tubes_ && chords > 0 ? tube_sides() : 0;
    RTCGeometry g = sides > 0    ? attach_tube(cps, first, count, chords)
                    : chords > 0 ? attach_chords(cps, first, count, chords)
                                 : attach_bspline(cps, first, count);
    if (clip_begin || clip_end) {
      CurveClip& clip = clips_.emplace_back();
      clip.control_points = cps.data();
      clip.first_segment = first;
      clip.chords = chords;
      clip.tube_sides = sides;
      clip.clip_begin = clip_begin;
      clip.clip_end = clip_end;
      clip.begin_point = to_f(begin.point);
      clip.begin_normal = to_f(begin.normal);
      clip.end_point = to_f(end.point);
      clip.end_normal = to_f(end.normal);
      rtcSetGeometryUserData(g, &clip);
      rtcSetGeometryIntersectFilterFunction(g, &curve_clip_filter);
      rtcSetGeometryOccludedFilterFunction(g, &curve_clip_filter);
    }
    rtcCommitGeometry(g);
    const std::uint32_t id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    primitives_ += std::uint64_t(count) * std::max(chords, 1u) * std::max(sides, 1u);
    GeomInfo part = info;
    part.curve = &cps;
    part.first_segment = first;
    part.chords = chords;
    part.tube_sides = sides;
    if (infos.size() <= id) infos.resize(id + 1);
    infos[id] = part;
  };
  if (interior.begin == interior.end) {
    attach(0, nseg, true, true);
    return;
  }
  attach(0, interior.begin, true, both);
  attach(interior.begin, interior.end - interior.begin, false, false);
  attach(interior.end, nseg - interior.end, both, true);
}

namespace {

void curve_clip_filter(const RTCFilterFunctionNArguments* args) {
  const auto* clip = static_cast<const EmbreeScene::CurveClip*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const float u = RTCHitN_u(args->hit, args->N, i);
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    Vec3f p;
    if (clip->tube_sides > 0) {
      // Embree has set the ray's tfar to this hit's distance.
      const float t = RTCRayN_tfar(args->ray, args->N, i);
      p = Vec3f{RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                RTCRayN_org_z(args->ray, args->N, i)} +
          Vec3f{RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                RTCRayN_dir_z(args->ray, args->N, i)} * t;
    } else {
      const Vec3f ng{RTCHitN_Ng_x(args->hit, args->N, i), RTCHitN_Ng_y(args->hit, args->N, i),
                     RTCHitN_Ng_z(args->hit, args->N, i)};
      const CurvePoint c = spline_point(clip->control_points, clip->first_segment, clip->chords, prim, u);
      const float len = length(ng);
      p = len > 0 ? c.position + ng * (c.radius / len) : c.position;
    }
    if (clip->clip_begin && !(dot(p - clip->begin_point, clip->begin_normal) >= 0)) args->valid[i] = 0;
    if (clip->clip_end && !(dot(p - clip->end_point, clip->end_normal) <= 0)) args->valid[i] = 0;
  }
}

}  // namespace

std::optional<SurfaceHit> EmbreeScene::intersect(const Ray& ray, float t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = ray.origin.x;
  rh.ray.org_y = ray.origin.y;
  rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.direction.x;
  rh.ray.dir_y = ray.direction.y;
  rh.ray.dir_z = ray.direction.z;
  rh.ray.tnear = 0;
  rh.ray.tfar = t_max;
  rh.ray.time = 0;
  rh.ray.mask = 0xffffffffu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = kInvalid;
  rh.hit.primID = kInvalid;
  rh.hit.instID[0] = kInvalid;
  rtcIntersect1(top_, &context, &rh);
  if (rh.hit.geomID == kInvalid) return std::nullopt;

  const GeomInfo* info = nullptr;
  const RigidTransform identity;
  const RigidTransform* xf = &identity;
  std::uint32_t instance = 0;
  bool has_instance = false;
  if (rh.hit.instID[0] != kInvalid) {
    instance = rh.hit.instID[0];
    has_instance = true;
    info = &prototype_geoms_[scene_.instances[instance].prototype][rh.hit.geomID];
    xf = &instance_to_world_[instance];
  } else {
    info = &top_geoms_[rh.hit.geomID];
    instance = info->instance;
    has_instance = info->kind != Kind::World;
  }

  SurfaceHit hit;
  hit.t = rh.ray.tfar;
  hit.p = ray.origin + ray.direction * rh.ray.tfar;
  // Each coordinate of origin + t dir is rounded at the scale of |origin| + t; the
  // intersection distance itself carries a few ulps of t. 2^-18 leaves a margin of ~30x
  // over float epsilon for both.
  const float reach = std::max({std::abs(ray.origin.x), std::abs(ray.origin.y), std::abs(ray.origin.z)}) + rh.ray.tfar;
  hit.p_error = reach * 0x1p-18f;
  Vec3d ng = xf->vector(Vec3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  ng = length_squared(ng) > 0 ? normalize(ng) : Vec3d(-Vec3d(ray.direction));
  Vec3d ns = ng;
  Vec3d tangent = cable_to_world_[has_instance ? scene_.instances[instance].cable : 0].c2;
  if (info->kind == Kind::Curve) {
    ChordHit at{rh.hit.primID, rh.hit.u};
    if (info->tube_sides > 0) at = tube_chord_hit(rh.hit.primID, rh.hit.v, info->tube_sides);
    const CurvePoint c = spline_point(info->curve->data(), info->first_segment, info->chords, at.chord, at.u);
    tangent = xf->vector(Vec3d(c.derivative));
    // A chord's own normal turns at every joint: shade with the B-spline's, the normal
    // of the tube at the hit (ng stays the traced surface's, for ray offsets).
    if (info->chords > 0) {
      const Vec3d axis = normalize(Vec3d(c.derivative));
      Vec3d radial = xf->inverse_point(Vec3d(hit.p)) - Vec3d(c.position);
      radial = radial - axis * dot(radial, axis);
      if (length_squared(radial) > 0) {
        radial = normalize(radial);
        ns = xf->vector(radial);
        // A facet lies inside the tube: move the hit out onto the tube, which no ray
        // leaving it outwards can hit again, and offset rays from there along ns (from
        // the facet, rays near the shading terminator would hit their own facet).
        if (info->tube_sides > 0) {
          hit.p = to_f(xf->point(Vec3d(c.position) + radial * double(c.radius)));
          ng = ns;
        }
      }
    }
  } else if (info->mesh && info->mesh->normals.size() == info->mesh->positions.size()) {
    const geometry::TriangleMesh& mesh = *info->mesh;
    const auto& tri = mesh.triangles[rh.hit.primID];
    const float u = rh.hit.u, v = rh.hit.v;
    const auto interpolate = [&](const std::vector<Vec3f>& at) {
      return xf->vector(Vec3d(at[tri[0]] * (1 - u - v) + at[tri[1]] * u + at[tri[2]] * v));
    };
    const Vec3d nw = interpolate(mesh.normals);
    if (length_squared(nw) > 1e-20) ns = normalize(nw);
    // The swept wire's own direction (keystone, tube, rectangle wires are brushed along
    // the wire, not along the cable); meshes without tangents keep the cable axis.
    if (mesh.tangents.size() == mesh.positions.size()) tangent = interpolate(mesh.tangents);
  }
  if (dot(ng, ns) < 0) ng = -ng;
  hit.ng = to_f(ng);
  hit.ns = to_f(ns);
  const double tl = length(tangent);
  hit.tangent = tl > 0 ? to_f(tangent / tl) : Vec3f(Frame3d::from_normal(ns).s);

  if (info->kind == Kind::World) {
    hit.material = info->material;
    hit.backdrop = info->backdrop;
  } else if (has_instance) {
    const InstanceDesc& inst = scene_.instances[instance];
    const ShapeDesc& shape = scene_.prototypes[inst.prototype].shapes[info->shape];
    hit.material = info->shape < inst.materials.size() ? inst.materials[info->shape] : shape.material;
    hit.element_id = std::int32_t(inst.element_id);
    hit.layer_id = std::int32_t(inst.layer_id);
  }
  return hit;
}

bool EmbreeScene::occluded(const Vec3f& origin, const Vec3f& direction, float t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r;
  r.org_x = origin.x;
  r.org_y = origin.y;
  r.org_z = origin.z;
  r.dir_x = direction.x;
  r.dir_y = direction.y;
  r.dir_z = direction.z;
  r.tnear = 0;
  r.tfar = t_max;
  r.time = 0;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
  rtcOccluded1(top_, &context, &r);
  return r.tfar < 0;  // Embree sets tfar = -inf on a hit
}

}  // namespace helix::render
