#pragma once
// The procedural photo studio: the backdrop below and behind the cable (a seamless
// cyclorama, the floor curving up into a back wall, or a plain floor), and key / fill /
// rim softboxes, all sized and placed from the cable's world bounding box and the
// camera's viewing direction. The backdrop is built whenever backdrop.mode is not
// None, with or without the softboxes.
#include <optional>
#include <vector>

#include "embree_scene.h"
#include "helix/render/description.h"

namespace helix::render {

struct StudioSetup {
  std::optional<WorldMesh> backdrop;
  std::vector<AreaLightDesc> softboxes;
};

/// `view_forward`: the camera's viewing direction (the back wall is put on the far
/// side of the cable). World up is +z.
StudioSetup build_studio(const SceneDescription& scene, const Bounds3d& cable_bounds, const Vec3d& view_forward);

/// A plain floor reaches this many cable sizes from the cable: beyond every view.
inline constexpr double kFloorExtent = 2000;

/// A square floor of the given half size at height floor_z, facing up (+z).
geometry::TriangleMesh floor_mesh(const Vec3d& center, double floor_z, double half_size);

/// The cyclorama alone (exposed for tests): floor at height floor_z, bend of radius
/// curve_radius starting `back_distance` behind `center` along `back`.
geometry::TriangleMesh cyclorama_mesh(const Vec3d& center, const Vec3d& back, double floor_z, double back_distance,
                                      double front_distance, double half_width, double curve_radius,
                                      double wall_height);

}  // namespace helix::render
