#include "helix/scene/scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "helix/core/math.h"
#include "helix/scene/material_reference.h"
#include "material_parse.h"
#include "scene_files.h"
#include "toml_support.h"

namespace helix::scene {

namespace fs = std::filesystem;
using detail::child_key;
using detail::Diagnostics;
using detail::Reader;

bool OutputSpec::wants(std::string_view format) const {
  return std::find(formats.begin(), formats.end(), format) != formats.end();
}

std::optional<std::uint32_t> Scene::material_index(std::string_view reference) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == reference) return static_cast<std::uint32_t>(i);
  return std::nullopt;
}

std::uint32_t Scene::material_of(const cable::Wire& wire) const {
  if (wire.material_index && *wire.material_index < materials.size()) return *wire.material_index;
  const SourceLocation where = cables.empty() ? SourceLocation{file.string(), 0, 0, ""} : cables.front().where;
  throw InputError(Diagnostic{where, fmt::format("wire `{}` has material `{}`, which the scene did not resolve",
                                                 wire.path, wire.material)});
}

namespace {

constexpr std::string_view kBackdropMaterial = "(backdrop)";

// The catalog look is the default (scenes/lib/studio.toml says why): the camera at the
// cut-back end (+x; a positive azimuth faces it), a mid-grey backdrop that does not wash
// the metals out.
constexpr double kDefaultAzimuth = 35, kDefaultElevation = 22, kDefaultFov = 25;  // deg
constexpr Rgb kDefaultBackdropColor{0.22f, 0.22f, 0.23f};

/// The file a node was written in (for paths given relative to it).
fs::path folder_of(const toml::node& node, const fs::path& fallback) {
  const auto& path = node.source().path;
  if (!path || path->rfind(detail::kOverridePrefix, 0) == 0) return fallback;
  return fs::path(*path).parent_path();
}

/// The longest manual cut_back in the tree.
double longest_cut_back(const cable::ElementSpec& e) {
  double longest = 0;
  for (const cable::LayerSpec& l : e.layers) {
    if (l.cut_back) longest = std::max(longest, *l.cut_back);
    longest = std::max(longest, longest_cut_back(l.element));
  }
  return longest;
}

/// cable.length is the longest layer shown. Unset, it is `fallback`, unless every
/// top-level layer sets its own cut_back: then the longest of those lengths.
double default_length(const cable::ElementSpec& construction, double fallback) {
  const auto& layers = construction.layers;
  const bool all_manual = !layers.empty() && std::all_of(layers.begin(), layers.end(),
                                                          [](const cable::LayerSpec& l) { return l.cut_back.has_value(); });
  return all_manual ? longest_cut_back(construction) : fallback;
}

class SceneBuilder {
 public:
  SceneBuilder(const toml::table& root, const fs::path& file, Diagnostics& out) : root_(root), file_(file), out_(out) {}

  /// Everything but the materials: those are resolved afterwards from used_materials().
  void build(Scene& scene);
  const std::vector<std::pair<std::string, SourceLocation>>& used_materials() const { return used_; }
  /// References made only by named strands the cable does not use: checked, not used.
  const std::vector<std::pair<std::string, SourceLocation>>& unused_materials() const { return unused_; }
  /// The backdrop's material reference; empty = a diffuse material of backdrop_color().
  const std::string& backdrop_reference() const { return backdrop_reference_; }
  Rgb backdrop_color() const { return backdrop_color_; }

 private:
  /// Records a material reference and returns its index into Scene::materials (the
  /// order of first use): each reference is resolved once, by load(), and the cable
  /// spec carries the index to the wires.
  std::uint32_t use_material(const std::string& reference, SourceLocation where) {
    const auto [it, added] = index_.try_emplace(reference, static_cast<std::uint32_t>(used_.size()));
    if (added) used_.emplace_back(reference, std::move(where));
    return it->second;
  }

  void parse_cables(Scene& scene);
  cable::CableSpec parse_cable(const toml::table& table, const std::string& key, render::Placement& placement);
  std::vector<cable::LayerSpec> parse_layers(const Reader& parent, bool has_material);
  cable::LayerSpec parse_layer(const toml::table& table, const std::string& path, bool has_material);
  cable::WireSpec parse_wire(const Reader& r);
  void parse_braid(const Reader& r, cable::LayerSpec& layer);
  cable::FillingSpec parse_filling(const Reader& r);
  cable::PathSpec parse_path(const Reader& r);
  std::vector<Vec3d> parse_spline_points(const Reader& r);
  void warn_if_lay_is_ignored(const Reader& r, const cable::LayerSpec& layer);
  cable::ElementSpec parse_strand(const toml::table& table, const std::string& path, bool has_material);
  std::optional<cable::ElementSpec> named_strand(const std::string& name, const SourceLocation& where,
                                                 bool has_material);

  render::CameraDesc parse_camera(const toml::table* table);
  std::optional<render::EnvironmentDesc> parse_environment(const toml::table* table);
  void parse_lights(const toml::array* lights, render::SceneDescription& d);
  render::StudioDesc parse_studio(const toml::table* table, bool has_lights);
  void report_studio_off(Scene& scene) const;
  render::BackdropDesc parse_backdrop(const toml::table* table, std::string& material, Rgb& color);
  void parse_render(const toml::table* table, render::RenderSettings& s, OutputSpec& o);
  void parse_output(const toml::table* table, render::RenderSettings& s, OutputSpec& o);

  const toml::table* section(std::string_view key) const {
    const toml::node* n = root_.get(key);
    return n ? n->as_table() : nullptr;
  }

  const toml::table& root_;
  fs::path file_;
  Diagnostics& out_;
  std::vector<std::pair<std::string, SourceLocation>> used_;
  std::map<std::string, std::uint32_t> index_;  // reference -> its place in used_
  std::vector<std::string> strand_stack_;  // named strands being expanded, for cycles
  std::set<std::string> expanded_;          // named strands used by the cable
  std::vector<std::pair<std::string, SourceLocation>> unused_;  // references in unused strands
  std::string backdrop_reference_;
  Rgb backdrop_color_ = kDefaultBackdropColor;
  Diagnostics warnings_;  // Scene::warnings found while parsing (each once)
};

// ---------------------------------------------------------------- cable

// [cable] is the one-cable form, [[cables]] the several-cable one: each of its tables is
// a whole [cable] with its own placement, named "STEM N" unless it has a name.
void SceneBuilder::parse_cables(Scene& scene) {
  const toml::table* one = section("cable");
  const toml::node* several = root_.get("cables");
  const toml::array* array = several ? several->as_array() : nullptr;
  if (one && several) {
    out_.error(detail::location(*several, "cables"),
               "[cable] and [[cables]] both describe the scene's cables; use [cable] for one cable or a "
               "[[cables]] table for each of several, not both");
    return;
  }
  if (!one && !array) {
    if (!several)
      out_.error({file_.string(), 0, 0, "cable"},
                 "the scene has no [cable] table; describe the cable with [cable] and [[cable.layers]] (or "
                 "several cables with [[cables]])");
    return;  // a `cables` that is not an array of tables: reported by the schema pass
  }
  scene.description.placements.clear();
  if (one) {
    scene.cables.push_back(parse_cable(*one, "cable", scene.description.placements.emplace_back()));
    return;
  }
  if (array->empty()) out_.error(detail::location(*several, "cables"), "must contain at least one cable");
  std::map<std::string, std::string> keys_by_name;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table* t = array->get(i)->as_table();
    if (!t) continue;  // reported by the schema pass
    const std::string key = child_key("cables", i);
    cable::CableSpec spec = parse_cable(*t, key, scene.description.placements.emplace_back());
    if (!t->contains("name")) spec.name = fmt::format("{} {}", file_.stem().string(), i + 1);
    if (const auto [it, added] = keys_by_name.try_emplace(spec.name, key); !added)
      out_.error(detail::location(t->contains("name") ? *t->get("name") : *t, child_key(key, "name")),
                 fmt::format("\"{}\" is the name of {} too; give each cable its own name (it names the cable "
                             "in `helix info` and its object in an export)",
                             spec.name, it->second));
    scene.cables.push_back(std::move(spec));
  }
}

cable::CableSpec SceneBuilder::parse_cable(const toml::table& table, const std::string& key,
                                           render::Placement& placement) {
  cable::CableSpec spec;
  spec.name = file_.stem().string();
  spec.construction.kind = cable::ElementSpec::Kind::Strand;
  Reader r(table, key, out_);
  spec.where = r.where();
  if (auto s = r.string("name")) spec.name = *s;
  if (auto v = r.number("length", detail::positive())) spec.length = *v;
  if (auto c = r.choice("cut_back", {"auto", "top_level", "none"}))
    spec.cut_back = *c == "none"        ? cable::CutBackMode::None
                    : *c == "top_level" ? cable::CutBackMode::TopLevel
                                        : cable::CutBackMode::Automatic;
  if (auto b = r.boolean("allow_overlap")) spec.allow_overlap = *b;
  if (auto v = r.number("overlap_tolerance", detail::non_negative())) spec.overlap_tolerance = *v;
  if (auto g = r.number("tensile_grade_mpa", detail::positive())) spec.strength.tensile_grade_mpa = *g;
  if (auto k = r.number("spinning_loss_factor", {0, 1, true, false})) spec.strength.spinning_loss_factor = *k;
  const std::optional<std::string> material = r.string("material");
  if (material) {
    spec.construction.material = *material;
    spec.construction.material_index = use_material(*material, r.where("material"));
  }

  if (auto p = r.vec3("position")) placement.origin = *p;
  if (auto a = r.vec3("axis")) {
    if (length(*a) < 1e-12)
      r.error("axis", "must not be the zero vector");
    else
      placement.axis = normalize(*a);
  }
  Vec3d up = placement.up;
  if (auto u = r.vec3("up")) up = *u;
  const Vec3d up_perp = up - placement.axis * dot(up, placement.axis);
  if (length(up_perp) < 1e-9 * std::max(1.0, length(up)))
    r.error(r.has("up") ? "up" : "axis", "`up` must not be parallel to the cable `axis`");
  else
    placement.up = normalize(up_perp);

  const bool has_layers = r.has("layers"), has_strand = r.has("strand");
  if (has_layers && has_strand) {
    r.reject({"strand"}, "and `layers` both describe the construction; give only one");
  } else if (has_strand) {
    if (auto name = r.string("strand")) {
      if (auto element = named_strand(*name, r.where("strand"), material.has_value())) {
        const std::string own = spec.construction.material;
        const std::optional<std::uint32_t> own_index = spec.construction.material_index;
        spec.construction = std::move(*element);
        if (!own.empty()) {
          spec.construction.material = own;
          spec.construction.material_index = own_index;
        }
      }
    }
  } else if (!has_layers) {
    r.error_here(key == "cable" ? "missing `layers`: add the construction as [[cable.layers]] tables, innermost first"
                                : "missing `layers`: add the construction as [[cables.layers]] tables after this "
                                  "[[cables]], innermost first");
  } else {
    spec.construction.layers = parse_layers(r, material.has_value());
  }
  if (const toml::table* path = r.table("path")) spec.path = parse_path(Reader(*path, r.key("path"), out_));
  if (!r.has("length")) spec.length = default_length(spec.construction, spec.length);
  if (!r.has("length") && spec.path.shape != cable::PathSpec::Shape::Straight) {
    // A bent cable is shown along its whole path.
    try {
      const cable::PathSpec& p = spec.path;
      switch (p.shape) {
        case cable::PathSpec::Shape::Arc: spec.length = geometry::CablePath::arc(p.radius, radians(p.angle)).length(); break;
        case cable::PathSpec::Shape::Coil:
          spec.length = geometry::CablePath::coil(p.radius, p.pitch, p.turns).length();
          break;
        case cable::PathSpec::Shape::Spline: spec.length = geometry::CablePath::spline(p.points).length(); break;
        case cable::PathSpec::Shape::Straight: break;
      }
    } catch (const InputError&) {
      // reported by parse_path
    }
  }
  // After the layers, so that the wires' materials keep their indices (material ids).
  if (const toml::table* lubricant = r.table("lubricant")) spec.lubricant = parse_filling(Reader(*lubricant, r.key("lubricant"), out_));
  return spec;
}

std::vector<cable::LayerSpec> SceneBuilder::parse_layers(const Reader& parent, bool has_material) {
  std::vector<cable::LayerSpec> layers;
  const toml::array* array = parent.array("layers");
  if (!array) return layers;  // wrong type: reported by the schema pass
  if (array->empty()) parent.error("layers", "must contain at least one layer");
  for (std::size_t i = 0; i < array->size(); ++i)
    if (const toml::table* t = array->get(i)->as_table())
      layers.push_back(parse_layer(*t, child_key(parent.key("layers"), i), has_material));
  return layers;
}

cable::LayerSpec SceneBuilder::parse_layer(const toml::table& table, const std::string& path, bool has_material) {
  Reader r(table, path, out_);
  cable::LayerSpec layer;
  layer.where = r.where();
  if (auto s = r.string("name")) layer.name = *s;
  if (auto c = r.integer("count", detail::closed(1, 100000))) layer.count = static_cast<int>(*c);
  const toml::node* angle = r.node("lay_angle");
  if (r.has("lay_length") && r.has("lay_angle")) {
    r.reject({"lay_angle"}, "and `lay_length` both set the lay: give only one");
  } else if (angle && angle->value<double>() == 0.0) {
    r.error("lay_angle", "must be in (0, 90) (got 0): 0 does not mean straight, several elements side by side must "
                         "wind; a straight element is a single centred one (no `count`, no `pitch_radius`), which "
                         "needs no lay");
  } else {
    layer.lay_length = r.number("lay_length", detail::positive());
    layer.lay_angle = r.number("lay_angle", detail::open(0, 90));
  }
  if (auto d = r.choice("direction", {"S", "Z"})) layer.direction = *d == "S" ? cable::Direction::S : cable::Direction::Z;
  layer.pitch_radius = r.number("pitch_radius", detail::non_negative());
  warn_if_lay_is_ignored(r, layer);
  if (auto p = r.number("phase")) layer.phase = *p;
  layer.cut_back = r.number("cut_back", detail::positive());
  if (r.has("overlap")) {
    layer.overlap = r.number("overlap", detail::open(-100, 100));
    if (r.has("lay_length") || r.has("lay_angle"))
      r.error(r.has("lay_length") ? "lay_length" : "lay_angle",
              "does not apply to a tape wound with `overlap`: the overlap sets its lay");
  }

  const std::optional<std::string> material = r.string("material");
  std::optional<std::uint32_t> material_index;
  if (material) material_index = use_material(*material, r.where("material"));
  if (auto list = r.strings("materials")) {
    const toml::array* a = r.array("materials");
    for (std::size_t i = 0; i < list->size(); ++i)
      layer.material_indices.push_back(use_material(
          (*list)[i], a ? detail::location(*a->get(i), child_key(r.key("materials"), i)) : r.where("materials")));
    if (list->empty()) r.error("materials", "must not be empty (leave it out to use `material`)");
    layer.materials = *list;
  }
  const bool element_has_material = has_material || material.has_value() || !layer.materials.empty();

  const bool has_wire = r.has("wire"), has_strand = r.has("strand");
  if (r.has("braid")) {
    if (has_wire || has_strand) r.reject({"wire", "strand"}, "and `braid` both describe the layer's elements: a braid "
                                                             "gives its wire inside, braid = { wire = { ... } }");
    for (std::string_view key : {"count", "lay_length", "lay_angle", "direction"})
      if (r.has(key))
        r.error(key, "does not apply to a braid: its carriers, angle (or picks) and S/Z halves are set in "
                     "braid = { ... }");
    if (const toml::table* b = r.table("braid")) parse_braid(Reader(*b, r.key("braid"), out_), layer);
    if (material) {
      layer.element.material = *material;
      layer.element.material_index = material_index;
    }
    if (!element_has_material)
      r.error_here("no material for this braid's wires: set `material` here, on an enclosing strand, or in [cable]");
    return layer;
  }
  if (has_wire && has_strand) {
    r.reject({"strand"}, "and `wire` both describe the layer's elements; give only one");
  } else if (has_wire) {
    layer.element.kind = cable::ElementSpec::Kind::Wire;
    if (const toml::table* w = r.table("wire")) layer.element.wire = parse_wire(Reader(*w, r.key("wire"), out_));
    if (material) {
      layer.element.material = *material;
      layer.element.material_index = material_index;
    }
    if (!element_has_material)
      r.error_here("no material for this layer's wires: set `material` here, on an enclosing strand, or in [cable]");
  } else if (has_strand) {
    const toml::node* node = r.node("strand");
    std::optional<cable::ElementSpec> element;
    if (const toml::table* t = node->as_table())
      element = parse_strand(*t, r.key("strand"), element_has_material);
    else if (const auto* name = node->as_string())
      element = named_strand(name->get(), r.where("strand"), element_has_material);
    if (element) layer.element = std::move(*element);
    layer.element.kind = cable::ElementSpec::Kind::Strand;
    if (material) {
      layer.element.material = *material;
      layer.element.material_index = material_index;
    }
  } else {
    r.error_here("a layer needs `wire = { ... }` or `strand = ...` to say what it is made of");
  }
  return layer;
}

// braid = { carriers, ends, wire = { diameter }, angle | picks, pattern }.
void SceneBuilder::parse_braid(const Reader& r, cable::LayerSpec& layer) {
  cable::BraidSpec braid;
  if (r.require("carriers", "the number of carriers, e.g. carriers = 16 (half S, half Z)"))
    if (auto c = r.integer("carriers", detail::closed(1, 256))) braid.carriers = static_cast<int>(*c);
  if (auto e = r.integer("ends", detail::closed(1, 32))) braid.ends = static_cast<int>(*e);
  if (r.has("angle") && r.has("picks")) {
    r.reject({"picks"}, "and `angle` both set the braid's lay: give only one");
  } else {
    braid.angle = r.number("angle", detail::open(0, 90));
    braid.picks_per_cm = r.number("picks", detail::positive());
    if (!r.has("angle") && !r.has("picks"))
      r.error_here("a braid needs `angle` (degrees from the cable axis) or `picks` (crossings per cm)");
  }
  if (auto p = r.choice("pattern", {"2/2", "1/1"}))
    braid.pattern = *p == "1/1" ? cable::BraidPattern::OneOverOne : cable::BraidPattern::TwoOverTwo;
  layer.element.kind = cable::ElementSpec::Kind::Wire;
  if (r.require("wire", "the braid's round wire, e.g. wire = { diameter = 0.127 }"))
    if (const toml::table* w = r.table("wire")) layer.element.wire = parse_wire(Reader(*w, r.key("wire"), out_));
  layer.braid = braid;
}

// A single element without a pitch radius is centred and straight: a lay given to it
// does nothing, and usually means that `count` was forgotten.
void SceneBuilder::warn_if_lay_is_ignored(const Reader& r, const cable::LayerSpec& layer) {
  const bool centred = layer.count == 1 && (!layer.pitch_radius || *layer.pitch_radius == 0);
  if (!centred) return;
  for (std::string_view key : {"lay_length", "lay_angle"})
    if (r.has(key))
      warnings_.error(r.where(key), fmt::format("is ignored: this layer has one element (no `count`) and no "
                                                "`pitch_radius`, so it is centred on the axis and straight; for a "
                                                "layer of several wires wound around the one beneath set `count`, "
                                                "e.g. count = 6 (or `pitch_radius` for one helical element)"));
}

// cable.path = { shape = "arc", radius = 400, angle = 120 }, { shape = "coil", radius,
// pitch, turns } or { shape = "spline", points = [[x, y, z], ...] }: the curve the cable
// follows (geometry/path.h). Whether the cable fits the bend is checked when it is built
// (its diameter is known then).
cable::PathSpec SceneBuilder::parse_path(const Reader& r) {
  using detail::positive;
  cable::PathSpec path;
  path.where = r.where();
  if (!r.require("shape", "the path's shape: \"straight\", \"arc\", \"coil\" or \"spline\"")) return path;
  const std::optional<std::string> shape = r.choice("shape", {"straight", "arc", "coil", "spline"});
  if (!shape) return path;
  const auto number = [&](const char* key, const char* what, detail::Range range) {
    double value = 0;
    if (r.require(key, what))
      if (auto v = r.number(key, range)) value = *v;
    return value;
  };
  if (*shape == "straight") {
    r.reject({"radius", "angle", "pitch", "turns", "points"}, "does not apply to a straight path");
  } else if (*shape == "arc") {
    path.shape = cable::PathSpec::Shape::Arc;
    r.reject({"pitch", "turns", "points"}, "does not apply to an arc (it takes `radius` and `angle`)");
    path.radius = number("radius", "the bend radius in mm (to the cable axis)", positive());
    path.angle = number("angle", "the angle the arc turns through, degrees (0 < angle < 360)", {0, 360, true, true});
  } else if (*shape == "spline") {
    path.shape = cable::PathSpec::Shape::Spline;
    r.reject({"radius", "angle", "pitch", "turns"},
             "does not apply to a spline (it takes `points`; its bends follow from them)");
    if (r.require("points", "the points the spline passes through, [[x, y, z], ...] in mm in the cable's frame, "
                            "the first where the cable starts (at least 2)"))
      path.points = parse_spline_points(r);
  } else {
    path.shape = cable::PathSpec::Shape::Coil;
    r.reject({"angle", "points"}, "does not apply to a coil (it takes `radius`, `pitch` and `turns`)");
    path.radius = number("radius", "the coil radius in mm (coil axis to cable axis)", positive());
    path.pitch = number("pitch", "the rise per turn in mm (at least the cable diameter)", positive());
    path.turns = number("turns", "the number of turns, e.g. 3", positive());
  }
  return path;
}

// cable.path.points: [[x, y, z], ...], at least 2, finite, consecutive ones distinct (the
// spline itself checks the last two again: geometry/path.h).
std::vector<Vec3d> SceneBuilder::parse_spline_points(const Reader& r) {
  std::vector<Vec3d> points;
  const toml::array* list = r.array("points");
  if (!list) return points;  // a wrong type: reported by the schema pass
  bool ok = true;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::node& e = *list->get(i);
    const toml::array* xyz = e.as_array();
    Vec3d p;
    bool three = xyz && xyz->size() == 3;
    for (std::size_t c = 0; three && c < 3; ++c) {
      const std::optional<double> v = xyz->get(c)->value<double>();
      three = v && std::isfinite(*v) && xyz->get(c)->is_number();
      if (three) (c == 0 ? p.x : c == 1 ? p.y : p.z) = *v;
    }
    if (!three) {
      out_.error(detail::location(e, child_key(r.key("points"), i)),
                 fmt::format("point {} (counting from 1) must be [x, y, z]: 3 finite numbers, mm", i + 1));
      ok = false;
      continue;
    }
    if (!points.empty() && points.back() == p) {
      out_.error(detail::location(e, child_key(r.key("points"), i)),
                 fmt::format("point {} (counting from 1) repeats the point before it ({}, {}, {}): a spline's "
                             "consecutive points must differ",
                             i + 1, detail::format_number(p.x), detail::format_number(p.y), detail::format_number(p.z)));
      ok = false;
    }
    points.push_back(p);
  }
  if (ok && points.size() < 2)
    r.error("points", fmt::format("a spline needs at least 2 points, got {}", points.size()));
  if (!ok) points.clear();
  return points;
}

// [cable.lubricant]: a material and how much of it, by void fill or by mass fraction.
cable::FillingSpec SceneBuilder::parse_filling(const Reader& r) {
  cable::FillingSpec filling;
  filling.where = r.where();
  if (r.require("material", "the lubricant's material (its density), e.g. material = \"rope-lubricant\""))
    if (auto m = r.string("material")) {
      filling.material = *m;
      use_material(*m, r.where("material"));
    }
  filling.void_fill = r.number("void_fill", detail::closed(0, 1));
  filling.mass_fraction = r.number("mass_fraction", {0, 1, false, true});
  if (!r.has("void_fill") && !r.has("mass_fraction"))
    r.error_here("give `void_fill` (the share of the voids it fills, 0..1) or `mass_fraction` (of the rope mass)");
  return filling;
}

cable::WireSpec SceneBuilder::parse_wire(const Reader& r) {
  using detail::positive;
  using detail::non_negative;
  cable::WireSpec wire;
  if (auto f = r.number("solid_fraction", {0, 1, true, false})) wire.solid_fraction = *f;
  const std::string profile = r.choice("profile", {"round", "tube", "keystone", "rectangle"}).value_or(
      r.has("profile") ? "" : "round");
  if (profile == "round") {
    wire.profile = cable::ProfileKind::Round;
    r.reject({"inner_diameter", "outer_diameter", "thickness", "width", "height", "inner_width", "corner_radius"},
             "does not apply to a round wire (it takes `diameter`)");
    if (r.require("diameter", "the wire diameter in mm"))
      if (auto d = r.number("diameter", positive())) wire.diameter = *d;
  } else if (profile == "tube") {
    wire.profile = cable::ProfileKind::Tube;
    r.reject({"diameter", "width", "height", "inner_width", "corner_radius"},
             "does not apply to a tube (it takes `inner_diameter`, `outer_diameter` or `thickness`)");
    wire.inner_diameter = r.number("inner_diameter", non_negative());
    const std::optional<double> outer = r.number("outer_diameter", positive());
    wire.thickness = r.number("thickness", positive());
    if (outer) wire.outer_diameter = *outer;
    const bool has_outer = r.has("outer_diameter"), has_thickness = r.has("thickness");
    if (!has_outer && !has_thickness) {
      r.error_here("a tube needs `outer_diameter` or `thickness`");
    } else if (has_outer && has_thickness && r.has("inner_diameter")) {
      r.reject({"thickness"}, "over-determines the tube: give two of inner_diameter, outer_diameter, thickness");
    } else if (outer && wire.thickness && !wire.inner_diameter) {
      const double inner = *outer - 2 * *wire.thickness;
      if (inner < 0)
        r.error("thickness", fmt::format("is more than half of outer_diameter {}", detail::format_number(*outer)));
      else
        wire.inner_diameter = inner;
    }
    if (outer && wire.inner_diameter && *wire.inner_diameter >= *outer)
      r.error("inner_diameter", fmt::format("must be smaller than outer_diameter ({} >= {})",
                                            detail::format_number(*wire.inner_diameter), detail::format_number(*outer)));
    if (wire.inner_diameter && wire.thickness && !outer) wire.outer_diameter = *wire.inner_diameter + 2 * *wire.thickness;
  } else if (profile == "keystone" || profile == "rectangle") {
    const bool keystone = profile == "keystone";
    wire.profile = keystone ? cable::ProfileKind::Keystone : cable::ProfileKind::Rectangle;
    if (keystone)
      r.reject({"diameter", "inner_diameter", "outer_diameter", "thickness"},
               "does not apply to a keystone wire (it takes `width`, `height`, `inner_width`, `corner_radius`)");
    else
      r.reject({"diameter", "inner_diameter", "outer_diameter", "thickness", "inner_width"},
               "does not apply to a rectangle (it takes `width`, `height`, `corner_radius`)");
    if (r.require("width", keystone ? "the outer (wide) width in mm" : "the width in mm"))
      if (auto v = r.number("width", positive())) wire.width = *v;
    if (r.require("height", "the height in mm"))
      if (auto v = r.number("height", positive())) wire.height = *v;
    if (keystone) {
      wire.inner_width = r.number("inner_width", positive());
      if (wire.inner_width && wire.width > 0 && *wire.inner_width >= wire.width)
        r.error("inner_width", fmt::format("must be smaller than width ({} >= {})",
                                           detail::format_number(*wire.inner_width), detail::format_number(wire.width)));
    }
    if (auto c = r.number("corner_radius", non_negative())) {
      double smallest = std::min(wire.width, wire.height);
      if (wire.inner_width) smallest = std::min(smallest, *wire.inner_width);
      if (smallest > 0 && *c >= smallest / 2)
        r.error("corner_radius", fmt::format("must be less than half the smallest side ({} >= {})",
                                             detail::format_number(*c), detail::format_number(smallest / 2)));
      else
        wire.corner_radius = *c;
    }
  }
  return wire;
}

cable::ElementSpec SceneBuilder::parse_strand(const toml::table& table, const std::string& path, bool has_material) {
  Reader r(table, path, out_);
  cable::ElementSpec element;
  element.kind = cable::ElementSpec::Kind::Strand;
  if (auto m = r.string("material")) {
    element.material = *m;
    element.material_index = use_material(*m, r.where("material"));
  }
  if (r.require("layers", "the strand's layers, innermost first"))
    element.layers = parse_layers(r, has_material || !element.material.empty());
  return element;
}

std::optional<cable::ElementSpec> SceneBuilder::named_strand(const std::string& name, const SourceLocation& where,
                                                             bool has_material) {
  const toml::table* strands = section("strands");
  const toml::node* node = strands ? strands->get(name) : nullptr;
  if (!node || !node->is_table()) {
    std::vector<std::string_view> names;
    std::string list;
    if (strands)
      for (const auto& [k, v] : *strands) {
        names.push_back(k.str());
        list += (list.empty() ? "" : ", ") + std::string(k.str());
      }
    std::string message = fmt::format("no strand named \"{}\" (define it as [strands.{}]{})", name, name,
                                      list.empty() ? ", e.g. in an included file" : "; defined: " + list);
    if (std::string s = closest_match(name, names); !s.empty()) message += fmt::format("; did you mean \"{}\"?", s);
    out_.error(where, message);
    return std::nullopt;
  }
  if (std::find(strand_stack_.begin(), strand_stack_.end(), name) != strand_stack_.end()) {
    std::string chain;
    for (const std::string& s : strand_stack_) chain += s + " -> ";
    out_.error(where, fmt::format("strand cycle: {}{}", chain, name));
    return std::nullopt;
  }
  expanded_.insert(name);
  strand_stack_.push_back(name);
  cable::ElementSpec element = parse_strand(*node->as_table(), child_key("strands", name), has_material);
  strand_stack_.pop_back();
  return element;
}

// ---------------------------------------------------------------- camera, lights

render::CameraDesc SceneBuilder::parse_camera(const toml::table* table) {
  render::CameraDesc cam;
  cam.orbit = render::Orbit{kDefaultAzimuth, kDefaultElevation, 0};
  cam.vertical_fov_deg = kDefaultFov;
  constexpr double kFullFrameHeight = 24;  // mm
  cam.focal_length_mm = kFullFrameHeight / (2 * std::tan(cam.vertical_fov_deg * std::numbers::pi / 360));
  if (!table) return cam;
  Reader r(*table, "camera", out_);
  if (auto p = r.choice("projection", {"perspective", "orthographic"}))
    cam.projection = *p == "orthographic" ? render::CameraDesc::Projection::Orthographic
                                          : render::CameraDesc::Projection::Perspective;
  const toml::table* look = r.table("look_at");
  const toml::table* orbit = r.table("orbit");
  if (look && orbit) {
    r.reject({"orbit"}, "and `look_at` both place the camera; give only one");
  } else if (look) {
    Reader l(*look, r.key("look_at"), out_);
    render::LookAt la;
    la.target = {0, 0, 0};
    if (l.require("eye", "the camera position [x, y, z] in mm"))
      if (auto e = l.vec3("eye")) la.eye = *e;
    if (auto t = l.vec3("target")) la.target = *t;
    if (auto u = l.vec3("up")) la.up = *u;
    const Vec3d view = la.target - la.eye;
    if (l.has("eye") && length(view) < 1e-9) {
      l.error("target", "must differ from `eye`");
    } else if (length(cross(view, la.up)) < 1e-9 * length(view) * std::max(1.0, length(la.up))) {
      l.error(l.has("up") ? "up" : "eye", "the view direction is parallel to `up`; choose another `up`");
    }
    cam.look_at = la;
    cam.orbit.reset();
  } else if (orbit) {
    Reader o(*orbit, r.key("orbit"), out_);
    if (auto a = o.number("azimuth")) cam.orbit->azimuth_deg = *a;
    if (auto e = o.number("elevation", detail::closed(-90, 90))) cam.orbit->elevation_deg = *e;
    if (const toml::node* d = o.node("distance")) {
      if (d->is_string()) {
        if (d->as_string()->get() != "auto") o.error("distance", "must be a number (mm) or \"auto\"");
      } else if (auto v = o.number("distance", detail::positive())) {
        cam.orbit->distance = *v;
      }
    }
  }

  double sensor = kFullFrameHeight;
  if (auto s = r.number("sensor_height", detail::positive())) sensor = *s;
  if (r.has("fov") && r.has("focal_length")) {
    r.reject({"focal_length"}, "and `fov` both set the field of view; give only one");
  } else if (auto f = r.number("focal_length", detail::positive())) {
    cam.focal_length_mm = *f;
    cam.vertical_fov_deg = 2 * std::atan(sensor / (2 * *f)) * 180 / std::numbers::pi;
  } else {
    if (auto fov = r.number("fov", detail::open(0, 180))) cam.vertical_fov_deg = *fov;
    cam.focal_length_mm = sensor / (2 * std::tan(cam.vertical_fov_deg * std::numbers::pi / 360));
  }
  if (auto f = r.number("f_stop", detail::non_negative())) cam.f_stop = *f;
  if (const toml::node* d = r.node("focus_distance")) {
    if (d->is_string()) {
      if (d->as_string()->get() != "auto") r.error("focus_distance", "must be a number (mm) or \"auto\"");
    } else {
      cam.focus_distance = r.number("focus_distance", detail::positive());
    }
  }
  if (auto h = r.number("ortho_height", detail::non_negative())) cam.ortho_height = *h;
  if (auto m = r.number("framing_margin", detail::closed(0, 0.9))) cam.framing_margin = *m;
  return cam;
}

std::optional<render::EnvironmentDesc> SceneBuilder::parse_environment(const toml::table* table) {
  if (!table) return std::nullopt;
  Reader r(*table, "environment", out_);
  render::EnvironmentDesc env;
  if (auto m = r.string("map"); m && !m->empty()) {
    const fs::path map = folder_of(*r.node("map"), file_.parent_path()) / *m;
    std::error_code ec;
    if (!fs::is_regular_file(map, ec))
      r.error("map", fmt::format("environment map \"{}\" not found", map.lexically_normal().string()));
    env.map_path = map.lexically_normal().string();
  }
  if (auto c = r.rgb("color", detail::non_negative())) env.color = *c;
  if (auto i = r.number("intensity", detail::non_negative())) env.intensity = static_cast<float>(*i);
  if (auto a = r.number("rotation")) env.rotation_deg = static_cast<float>(*a);
  if (auto v = r.boolean("visible")) env.visible_to_camera = *v;
  return env;
}

void SceneBuilder::parse_lights(const toml::array* lights, render::SceneDescription& d) {
  if (!lights) return;
  for (std::size_t i = 0; i < lights->size(); ++i) {
    const toml::table* t = lights->get(i)->as_table();
    if (!t) continue;
    Reader r(*t, child_key("lights", i), out_);
    if (!r.require("type", "\"rect\", \"disk\" or \"distant\"")) continue;
    const std::optional<std::string> type = r.choice("type", {"rect", "disk", "distant"});
    if (!type) continue;
    if (*type == "distant") {
      r.reject({"position", "target", "up", "width", "height", "diameter", "intensity", "two_sided", "spread",
                "visible"},
               "does not apply to a distant light (it takes direction, color, irradiance, angular_diameter)");
      render::DistantLightDesc light;
      if (r.require("direction", "the direction towards the light [x, y, z]"))
        if (auto v = r.vec3("direction")) {
          if (length(*v) < 1e-12)
            r.error("direction", "must not be the zero vector");
          else
            light.direction = normalize(*v);
        }
      if (auto c = r.rgb("color", detail::non_negative())) light.color = *c;
      if (auto e = r.number("irradiance", detail::non_negative())) light.irradiance = static_cast<float>(*e);
      if (auto a = r.number("angular_diameter", {0, 180, false, true}))
        light.angular_diameter_deg = static_cast<float>(*a);
      d.distant_lights.push_back(light);
      continue;
    }
    const bool disk = *type == "disk";
    r.reject({"direction", "irradiance", "angular_diameter"},
             "does not apply to an area light (that is for type = \"distant\")");
    if (disk)
      r.reject({"width", "height"}, "does not apply to a disk light (it takes `diameter`)");
    else
      r.reject({"diameter"}, "does not apply to a rect light (it takes `width` and `height`)");
    render::AreaLightDesc light;
    light.shape = disk ? render::AreaLightDesc::Shape::Disk : render::AreaLightDesc::Shape::Rectangle;
    light.target = {0, 0, 0};
    if (r.require("position", "the centre of the light [x, y, z] in mm"))
      if (auto p = r.vec3("position")) light.position = *p;
    if (auto p = r.vec3("target")) light.target = *p;
    if (auto u = r.vec3("up")) light.up = *u;
    if (r.has("position") && length(light.target - light.position) < 1e-9)
      r.error("target", "must differ from `position`");
    if (disk) {
      if (auto v = r.number("diameter", detail::positive())) light.width = light.height = *v;
    } else {
      if (auto v = r.number("width", detail::positive())) light.width = *v;
      if (auto v = r.number("height", detail::positive())) light.height = *v;
    }
    if (auto c = r.rgb("color", detail::non_negative())) light.color = *c;
    if (auto v = r.number("intensity", detail::non_negative())) light.intensity = static_cast<float>(*v);
    if (auto b = r.boolean("two_sided")) light.two_sided = *b;
    if (auto v = r.number("spread", {0, 90, true, false})) light.spread_deg = static_cast<float>(*v);
    if (auto b = r.boolean("visible")) light.visible_to_camera = *b;
    d.area_lights.push_back(light);
  }
}

render::StudioDesc SceneBuilder::parse_studio(const toml::table* table, bool has_lights) {
  render::StudioDesc studio;
  studio.enabled = !has_lights;
  if (!table) return studio;
  Reader r(*table, "studio", out_);
  if (auto p = r.choice("preset", {"catalog", "soft", "contrast", "none"})) {
    studio.enabled = *p != "none";
    if (*p == "soft") studio.fill_intensity = 0.6f, studio.rim_intensity = 0.5f;
    if (*p == "contrast") studio.fill_intensity = 0.12f, studio.rim_intensity = 1.2f;
  }
  if (auto v = r.number("key_intensity", detail::non_negative())) studio.key_intensity = static_cast<float>(*v);
  if (auto v = r.number("fill_intensity", detail::non_negative())) studio.fill_intensity = static_cast<float>(*v);
  if (auto v = r.number("rim_intensity", detail::non_negative())) studio.rim_intensity = static_cast<float>(*v);
  if (auto c = r.rgb("color", detail::non_negative())) studio.color = *c;
  return studio;
}

// The studio is on by default only without lights, so a scene that brings its own loses
// the softboxes without asking: say so once, unless [studio] preset chooses.
void SceneBuilder::report_studio_off(Scene& scene) const {
  const toml::table* studio = section("studio");
  if (scene.description.studio.enabled || (studio && studio->contains("preset"))) return;
  const toml::node* lights = root_.get("lights");
  const bool own = lights && lights->is_array() && !lights->as_array()->empty();
  const toml::node& where = own ? *lights->as_array()->get(0) : *root_.get("environment");
  scene.warnings.push_back(
      {detail::location(where, own ? "lights.0" : "environment"),
       fmt::format("the scene has its own lights ({}), so the studio's softboxes, the default without lights, are "
                   "off (the backdrop stays); set studio.preset = \"none\" to say so, or \"catalog\" to keep them",
                   own ? "[[lights]]" : "[environment]")});
}

render::BackdropDesc SceneBuilder::parse_backdrop(const toml::table* table, std::string& material, Rgb& color) {
  render::BackdropDesc backdrop;
  backdrop.mode = render::BackdropDesc::Mode::Visible;
  if (!table) return backdrop;
  Reader r(*table, "backdrop", out_);
  if (auto m = r.choice("mode", {"visible", "shadow_catcher", "transparent", "none"})) {
    using Mode = render::BackdropDesc::Mode;
    backdrop.mode = *m == "none" ? Mode::None
                    : *m == "shadow_catcher" ? Mode::ShadowCatcher
                    : *m == "transparent"   ? Mode::Transparent
                                            : Mode::Visible;
  }
  if (r.has("material") && r.has("color")) {
    r.reject({"color"}, "and `material` both set the backdrop's look; give only one");
  } else if (auto m = r.string("material")) {
    material = *m;
  } else if (auto c = r.rgb("color", detail::closed(0, 1))) {
    color = *c;
  }
  if (auto s = r.choice("shape", {"cyclorama", "floor"}))
    backdrop.shape = *s == "floor" ? render::BackdropDesc::Shape::Floor : render::BackdropDesc::Shape::Cyclorama;
  if (auto v = r.number("floor_offset", detail::non_negative())) backdrop.floor_offset = *v;
  if (auto v = r.number("curve_radius", detail::non_negative())) backdrop.curve_radius = *v;
  return backdrop;
}

// ---------------------------------------------------------------- settings

void SceneBuilder::parse_render(const toml::table* table, render::RenderSettings& s, OutputSpec& o) {
  if (!table) return;
  Reader r(*table, "render", out_);
  const auto max_int = static_cast<double>(std::numeric_limits<int>::max());
  if (auto v = r.integer("spp", detail::closed(1, 1 << 24))) s.samples_per_pixel = static_cast<int>(*v);
  if (auto v = r.integer("min_spp", detail::closed(1, 1 << 24))) {
    s.min_samples = static_cast<int>(*v);
    if (s.min_samples > s.samples_per_pixel)
      r.error("min_spp", fmt::format("must not exceed spp ({} > {})", s.min_samples, s.samples_per_pixel));
  } else {
    s.min_samples = std::min(s.min_samples, s.samples_per_pixel);
  }
  if (auto v = r.number("noise_threshold", detail::non_negative())) s.noise_threshold = static_cast<float>(*v);
  if (auto v = r.number("time_limit", detail::non_negative())) s.time_limit_s = *v;
  if (auto v = r.integer("max_depth", detail::closed(1, 1024))) s.max_depth = static_cast<int>(*v);
  if (auto v = r.integer("rr_depth", detail::closed(1, 1024))) s.russian_roulette_depth = static_cast<int>(*v);
  if (auto v = r.integer("seed", detail::at_least(0))) s.seed = static_cast<std::uint64_t>(*v);
  if (auto f = r.choice("filter", {"gaussian", "blackman_harris", "box"}))
    s.filter = *f == "box" ? render::RenderSettings::Filter::Box
               : *f == "blackman_harris" ? render::RenderSettings::Filter::BlackmanHarris
                                         : render::RenderSettings::Filter::Gaussian;
  if (auto v = r.number("filter_radius", {0, 16, true, false})) s.filter_radius = static_cast<float>(*v);
  if (auto v = r.number("clamp", detail::non_negative())) s.clamp = static_cast<float>(*v);
  if (auto v = r.number("filter_glossy", detail::non_negative())) s.filter_glossy = static_cast<float>(*v);
  if (auto b = r.boolean("denoise")) o.denoise = *b;
  if (auto v = r.integer("threads", detail::closed(0, max_int))) s.threads = static_cast<int>(*v);
  if (auto b = r.boolean("curves_as_meshes")) s.curves_as_meshes = *b;
  if (auto b = r.boolean("curves_as_tubes")) s.curves_as_tubes = *b;
}

void SceneBuilder::parse_output(const toml::table* table, render::RenderSettings& s, OutputSpec& o) {
  o.name = file_.stem().string();
  if (!table) return;
  Reader r(*table, "output", out_);
  if (auto v = r.integer("width", detail::closed(1, 32768))) s.width = static_cast<int>(*v);
  if (auto v = r.integer("height", detail::closed(1, 32768))) s.height = static_cast<int>(*v);
  if (auto c = r.numbers("crop", detail::non_negative(), 4)) {
    const std::vector<double>& v = *c;
    if (std::any_of(v.begin(), v.end(), [](double x) { return x != std::floor(x); }))
      r.error("crop", "must be whole pixels");
    else if (v[0] >= v[2] || v[1] >= v[3] || v[2] > s.width || v[3] > s.height)
      r.error("crop", fmt::format("[x0, y0, x1, y1] must satisfy x0 < x1 <= width ({}) and y0 < y1 <= height ({})",
                                  s.width, s.height));
    else
      s.crop = std::array<int, 4>{static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]),
                                  static_cast<int>(v[3])};
  }
  if (auto n = r.string("name")) {
    if (n->empty() || n->find_first_of("/\\") != std::string::npos)
      r.error("name", "must be a non-empty file name without folders (use `directory` for the folder)");
    else
      o.name = *n;
  }
  if (auto d = r.string("directory"); d && !d->empty())
    o.directory = (folder_of(*r.node("directory"), file_.parent_path()) / *d).lexically_normal();
  if (auto f = r.strings("formats")) {
    std::vector<std::string> formats;
    for (const std::string& format : *f) {
      if (format != "exr" && format != "png") {
        r.error("formats", fmt::format("unknown format \"{}\" (\"exr\" or \"png\")", format));
      } else if (std::find(formats.begin(), formats.end(), format) == formats.end()) {
        formats.push_back(format);
      }
    }
    if (f->empty()) r.error("formats", "must name at least one format");
    o.formats = formats;
  }
  if (auto v = r.string("view")) o.view = *v;
  if (auto v = r.string("look")) o.look = *v;
  if (auto v = r.number("exposure", detail::closed(-30, 30))) o.exposure = *v;
  if (auto v = r.integer("png_bits")) {
    if (*v != 8 && *v != 16)
      r.error("png_bits", fmt::format("must be 8 or 16 (got {})", *v));
    else
      o.png_bits = static_cast<int>(*v);
  }
  if (auto b = r.boolean("exr_half")) o.exr_half = *b;
  if (auto c = r.choice("exr_compression",
                        {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"}))
    o.exr_compression = *c;
}

void SceneBuilder::build(Scene& scene) {
  render::SceneDescription& d = scene.description;
  parse_cables(scene);
  d.camera = parse_camera(section("camera"));
  d.environment = parse_environment(section("environment"));
  const toml::node* lights = root_.get("lights");
  parse_lights(lights ? lights->as_array() : nullptr, d);
  const bool has_lights = d.environment || !d.area_lights.empty() || !d.distant_lights.empty();
  d.studio = parse_studio(section("studio"), has_lights);
  if (has_lights) report_studio_off(scene);
  d.backdrop = parse_backdrop(section("backdrop"), backdrop_reference_, backdrop_color_);
  if (!backdrop_reference_.empty() && d.backdrop.mode != render::BackdropDesc::Mode::None)
    d.backdrop.material =
        use_material(backdrop_reference_, Reader(*section("backdrop"), "backdrop", out_).where("material"));
  parse_render(section("render"), d.settings, scene.output);
  parse_output(section("output"), d.settings, scene.output);

  // Named strands the cable does not use are still checked (ranges, references), as
  // if their material came from where they would be used.
  if (const toml::table* strands = section("strands")) {
    for (const auto& [name, node] : *strands) {
      const std::string n(name.str());
      if (expanded_.contains(n) || !node.is_table()) continue;
      const std::size_t used_before = used_.size();
      named_strand(n, detail::location(node, child_key("strands", n)), true);
      // Their materials are checked but are not part of the scene.
      unused_.insert(unused_.end(), used_.begin() + static_cast<std::ptrdiff_t>(used_before), used_.end());
      used_.resize(used_before);
      std::erase_if(index_, [&](const auto& entry) { return entry.second >= used_before; });
    }
  }
  scene.warnings.insert(scene.warnings.end(), warnings_.list().begin(), warnings_.list().end());
}

/// The scene's [materials.NAME] tables, each on top of its `base` (an inline material
/// or a library one), added to the library so that they shadow library materials.
class InlineMaterials {
 public:
  InlineMaterials(const toml::table* table, MaterialLibrary& library, Diagnostics& out)
      : table_(table), library_(library), out_(out) {}

  void define_all() {
    if (!table_) return;
    for (const auto& [name, node] : *table_) define(std::string(name.str()));
  }

 private:
  void define(const std::string& name) {
    if (done_.contains(name)) return;
    const toml::table* t = table_->get(name) ? table_->get(name)->as_table() : nullptr;
    if (!t) return;  // reported by the schema pass
    const std::string path = child_key("materials", name);
    Reader r(*t, path, out_);
    if (names_a_finish(name)) {
      r.error_here("a material name cannot contain `:` (it separates the finish in a reference)");
      done_.insert(name);
      return;
    }
    if (auto n = r.string("name"); n && *n != name)
      r.error("name", fmt::format("is \"{}\" but the table is [materials.{}]; leave it out or make them equal", *n, name));
    const MaterialDefinition* base = nullptr;
    MaterialDefinition base_copy;
    std::optional<std::string> b = r.string("base");
    // [materials.steel] price_per_kg = 2.1 (or --set materials.steel.price_per_kg=2.1)
    // without `base` or `model` changes the library's steel: it derives from it.
    if (!b && !r.has("model") && !library_.available().empty()) {
      const std::vector<std::string> names = library_.available();
      if (std::find(names.begin(), names.end(), name) != names.end()) b = name;
    }
    if (b) {
      if (names_a_finish(*b)) {
        r.error("base", "names a material, not a finish: leave out the \":finish\" part");
        done_.insert(name);
        return;
      }
      const bool inline_base = *b != name && table_->contains(*b);
      if (inline_base) {
        bool cycle = false;
        chain_.read_bases_of(name, [&] {
          if (std::optional<std::string> c = chain_.cycle_to(*b)) {
            r.error("base", *c);
            cycle = true;
          } else {
            define(*b);
          }
        });
        if (cycle) {
          done_.insert(name);
          return;
        }
      }
      try {
        // [materials.copper] base = "copper" derives from the library's copper.
        base = library_.find(*b);
      } catch (const InputError& e) {
        out_.append(e.diagnostics());
        done_.insert(name);
        return;
      }
      if (!base) {
        std::vector<std::string> names = library_.available();
        for (const auto& [n, node] : *table_) names.push_back(std::string(n.str()));
        std::vector<std::string_view> views(names.begin(), names.end());
        std::string message = fmt::format("no material named \"{}\" to derive from", *b);
        if (std::string s = closest_match(*b, views); !s.empty()) message += fmt::format("; did you mean \"{}\"?", s);
        r.error("base", message);
        done_.insert(name);
        return;
      }
      base_copy = *base;
      base = &base_copy;
    }
    MaterialDefinition def = detail::parse_material(*t, name, path, base, out_);
    library_.add(std::move(def));
    done_.insert(name);
  }

  const toml::table* table_;
  MaterialLibrary& library_;
  Diagnostics& out_;
  std::set<std::string> done_;
  BaseChain chain_;  // the inline materials whose bases are being defined
};

void add_input(std::vector<fs::path>& inputs, const fs::path& file) {
  if (file.empty()) return;
  if (std::find(inputs.begin(), inputs.end(), file) == inputs.end()) inputs.push_back(file);
}

Scene load(const fs::path& file, const std::optional<std::string_view>& text, const std::vector<std::string>& overrides,
           const LoadOptions& options) {
  Diagnostics out;
  detail::MergedScene merged = detail::load_merged(file, text, options.include_path, out);
  out.throw_if_any();  // unreadable or malformed files: nothing sensible to check further
  for (const std::string& o : overrides) detail::apply_override(merged.root, o, out);
  detail::validate(merged.root, schema_table(kSceneSchema), "", out);

  Scene scene;
  scene.file = file;
  scene.inputs = merged.files;
  SceneBuilder builder(merged.root, file, out);
  builder.build(scene);

  MaterialLibrary library(options.material_library);
  const toml::node* inline_node = merged.root.get("materials");
  InlineMaterials(inline_node ? inline_node->as_table() : nullptr, library, out).define_all();
  for (const auto& [reference, where] : builder.used_materials()) {
    try {
      scene.materials.push_back(library.resolve(reference, where));
    } catch (const InputError& e) {
      out.append(e.diagnostics());
    }
  }
  for (const auto& [reference, where] : builder.unused_materials()) {
    if (scene.material_index(reference)) continue;
    try {
      library.resolve(reference, where);
    } catch (const InputError& e) {
      out.append(e.diagnostics());
    }
  }
  render::SceneDescription& d = scene.description;
  if (d.backdrop.mode != render::BackdropDesc::Mode::None) {
    if (builder.backdrop_reference().empty()) {
      MaterialEntry backdrop;
      backdrop.name = std::string(kBackdropMaterial);
      backdrop.desc.name = backdrop.name;
      backdrop.desc.model = render::MaterialModel::Diffuse;
      backdrop.desc.base_color = builder.backdrop_color();
      scene.materials.push_back(backdrop);
      d.backdrop.material = static_cast<std::uint32_t>(scene.materials.size() - 1);
    }
  }
  for (const MaterialEntry& m : scene.materials) {
    d.materials.push_back(m.desc);
    for (const fs::path& f : m.files) add_input(scene.inputs, f);
  }
  // Textures are inputs too (batch --skip-unchanged re-renders when a map changes).
  if (d.environment && !d.environment->map_path.empty()) add_input(scene.inputs, d.environment->map_path);
  out.throw_if_any();
  return scene;
}

}  // namespace

Scene load_scene(const fs::path& file, const std::vector<std::string>& overrides, const LoadOptions& options) {
  return load(file, std::nullopt, overrides, options);
}

Scene parse_scene(std::string_view text, const fs::path& name, const std::vector<std::string>& overrides,
                  const LoadOptions& options) {
  return load(name, text, overrides, options);
}

}  // namespace helix::scene
