#pragma once
// What the renderer is asked to render: plain data, filled by the scene library (from
// scene files) and by tests. Nothing here depends on Embree. Lengths in millimetres,
// angles in degrees, colours linear Rec.709.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "helix/core/color.h"
#include "helix/core/vector.h"
#include "helix/geometry/sweep.h"

namespace helix::render {

// ---------------------------------------------------------------- materials

/// A tabulated spectral quantity (refractive index n, extinction k, ...).
struct SpectralTable {
  std::vector<float> wavelengths_nm;  // strictly increasing
  std::vector<float> values;
};

enum class MaterialModel {
  Conductor,   // metal: spectral complex IOR (eta, k), GGX microfacets
  Dielectric,  // clear PE/FEP, glass: smooth or rough transmission
  Plastic,     // dielectric coat over a diffuse base: PVC, PE, rubber, paper
  Diffuse,     // Lambertian
};

struct MaterialDesc {
  std::string name;
  MaterialModel model = MaterialModel::Diffuse;
  SpectralTable eta;  // Conductor
  SpectralTable k;    // Conductor
  /// GGX alpha along the wire (the shading frame's tangent, the drawing direction)
  /// and across it. Equal values: isotropic.
  float alpha_along = 0.1f;
  float alpha_across = 0.1f;
  float ior = 1.5f;             // Dielectric, Plastic coat
  Rgb base_color{0.5f, 0.5f, 0.5f};  // Diffuse albedo; Plastic colour as seen; Dielectric tint
  /// Plastic: base_color is the albedo of the substrate under the coat (scene key
  /// substrate_color); false = the observed diffuse albedo at normal incidence.
  bool base_color_is_substrate = false;
  float clearcoat = 0;          // Plastic: weight of an extra smooth coat
  float clearcoat_alpha = 0.02f;
  /// Conductor only: scale of the reflectance (1 = measured; <1 dulls a weathered
  /// surface). Tests use eta/k directly.
  float reflectance_scale = 1;
  /// Test-only idealisation: a conductor with Fresnel = 1 (k -> infinity).
  bool perfect_mirror_fresnel = false;
};

// ---------------------------------------------------------------- geometry

/// One renderable piece of a wire: a tessellated sweep (any profile, with caps) or a
/// round wire as a B-spline curve (capped by the renderer at its cut planes).
struct ShapeDesc {
  std::optional<geometry::TriangleMesh> mesh;
  std::optional<geometry::RoundBSpline> curve;
  std::uint32_t material = 0;  // index into SceneDescription::materials
};

/// A group of shapes placed once or many times (the n equal elements of a layer are
/// one prototype rotated about the cable axis).
struct PrototypeDesc {
  std::vector<ShapeDesc> shapes;
};

/// Rigid placement of a prototype: rotation by angle about the cable (z) axis, then
/// its cable's world transform.
struct InstanceDesc {
  std::uint32_t prototype = 0;
  float rotation_about_axis_deg = 0;
  std::uint32_t cable = 0;       // index into SceneDescription::placements
  std::uint32_t element_id = 0;  // AOV id of this element (wire or strand), unique in the scene
  std::uint32_t layer_id = 0;    // AOV id of its layer, unique in the scene
  /// Per-shape material overrides (colour-coded insulation); empty = the prototype's.
  std::vector<std::uint32_t> materials;
};

/// Where a cable sits in the world: cable axis z maps to `axis`, cable origin to
/// `origin`. Default: the cable lies along world +x, centred at the origin, world
/// +z up (set by the scene from each cable's position/orientation keys).
struct Placement {
  Vec3d origin{0, 0, 0};
  Vec3d axis{1, 0, 0};
  Vec3d up{0, 0, 1};
};

// ---------------------------------------------------------------- camera

struct LookAt {
  Vec3d eye, target, up{0, 0, 1};
};
/// Orbit around the cable's centre (thesis section 3.6 view control). distance 0 =
/// automatic: fit the cable's bounding box with the given margin.
struct Orbit {
  double azimuth_deg = -35;
  double elevation_deg = 20;
  double distance = 0;
};

struct CameraDesc {
  enum class Projection { Perspective, Orthographic } projection = Projection::Perspective;
  std::optional<LookAt> look_at;  // exactly one of look_at / orbit
  std::optional<Orbit> orbit;
  double vertical_fov_deg = 30;   // perspective
  double ortho_height = 0;        // orthographic view height, mm; 0 = automatic
  double framing_margin = 0.08;   // auto framing: fraction of the frame left free
  double f_stop = 0;              // 0 = pinhole; else thin lens
  double focal_length_mm = 50;    // with f_stop: aperture diameter = focal / f_stop
  std::optional<double> focus_distance;  // unset = auto-focus on the cable centre
};

// ---------------------------------------------------------------- lights

struct EnvironmentDesc {
  std::string map_path;       // HDR/EXR lat-long map; empty = uniform colour
  Rgb color{1, 1, 1};         // uniform radiance, or tint of the map
  float intensity = 1;
  float rotation_deg = 0;     // about world up
  bool visible_to_camera = true;
};

struct AreaLightDesc {
  enum class Shape { Rectangle, Disk } shape = Shape::Rectangle;
  Vec3d position;             // centre
  Vec3d target;               // the light faces this point
  Vec3d up{0, 0, 1};          // orientation of the rectangle's height axis
  double width = 100, height = 100;  // rectangle; disk uses width as diameter
  Rgb color{1, 1, 1};
  float intensity = 1;        // emitted radiance scale
  bool two_sided = false;
  float spread_deg = 90;      // 90 = Lambertian emitter; smaller = a honeycomb grid
  bool visible_to_camera = false;
};

struct DistantLightDesc {
  Vec3d direction{0, 0, 1};   // towards the light
  Rgb color{1, 1, 1};
  float irradiance = 1;       // at normal incidence
  float angular_diameter_deg = 0.53f;  // the sun; 0 = a delta light
};

struct BackdropDesc {
  /// The scene format's default is Visible; a description built in code has none.
  enum class Mode { None, Visible, ShadowCatcher, Transparent } mode = Mode::None;
  /// Cyclorama: the floor bends up into a back wall behind the cable. Floor: a plain
  /// horizontal plane reaching past every view.
  enum class Shape { Cyclorama, Floor } shape = Shape::Cyclorama;
  std::uint32_t material = 0;  // index into materials (used when not None)
  double floor_offset = 0;     // gap below the cable's lowest point, mm
  double curve_radius = 0;     // cyclorama bend radius; 0 = automatic from the cable size
};

/// The procedural photo studio: seamless cyclorama plus key/fill/rim softboxes sized
/// and placed from the cable's bounding box, so a scene without lights still gives a
/// catalog look.
struct StudioDesc {
  bool enabled = false;
  float key_intensity = 1, fill_intensity = 0.35f, rim_intensity = 0.8f;
  Rgb color{1, 1, 1};
};

// ---------------------------------------------------------------- settings

struct RenderSettings {
  int width = 640, height = 400;
  std::optional<std::array<int, 4>> crop;  // x0, y0, x1, y1 (pixels, x1/y1 exclusive)
  /// A part of a split render: only samples [first, end) of every pixel, all of them
  /// (no adaptive stopping, no time limit), and the film's sums are returned.
  std::optional<std::array<int, 2>> sample_range;
  int samples_per_pixel = 64;  // the maximum with adaptive sampling
  int min_samples = 16;
  float noise_threshold = 0;   // relative error target; 0 = no adaptive sampling
  double time_limit_s = 0;     // 0 = none
  int max_depth = 12;
  int russian_roulette_depth = 4;
  float clamp = 0;             // 0 = no clamping (the default); else max sample luminance
  /// Path regularization as Cycles' "Filter Glossy": after a bounce of BSDF density p
  /// (the smallest so far), metals are at least as rough as GGX alpha
  /// 0.5 sqrt(1 - p / filter_glossy). Blurs caustics (floor -> metal -> light) at a
  /// small bias; 0 = off (unbiased, the default).
  float filter_glossy = 0;
  std::uint64_t seed = 0;
  enum class Filter { Gaussian, BlackmanHarris, Box } filter = Filter::Gaussian;
  float filter_radius = 1.5f;  // pixels
  int threads = 0;             // 0 = all cores
  bool curves_as_meshes = false;  // render round wires as tessellated meshes (benchmarks)
  bool curves_as_chords = true;   // trace round-wire B-splines as round linear chords (faster; see EmbreeScene)
  bool curves_as_tubes = true;    // the chords as quad tubes when they fit flattened (faster; see EmbreeScene)
};

struct SceneDescription {
  std::vector<MaterialDesc> materials;
  std::vector<PrototypeDesc> prototypes;
  std::vector<InstanceDesc> instances;
  /// One per cable of the scene (InstanceDesc::cable); a description built in code
  /// has the one default cable.
  std::vector<Placement> placements{Placement{}};
  CameraDesc camera;
  std::optional<EnvironmentDesc> environment;
  std::vector<AreaLightDesc> area_lights;
  std::vector<DistantLightDesc> distant_lights;
  StudioDesc studio;
  BackdropDesc backdrop;
  RenderSettings settings;
};

}  // namespace helix::render
