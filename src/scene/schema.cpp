#include "helix/scene/schema.h"

#include <algorithm>
#include <stdexcept>

namespace helix::scene {

const KeySchema* TableSchema::find(std::string_view key) const {
  for (const KeySchema& k : keys)
    if (k.name == key) return &k;
  return nullptr;
}

std::vector<std::string_view> TableSchema::excluded_by(std::string_view key) const {
  std::vector<std::string_view> out;
  for (const OneOf& group : one_of) {
    const auto has_key = [&](const std::vector<std::string_view>& a) {
      return std::find(a.begin(), a.end(), key) != a.end();
    };
    if (std::none_of(group.begin(), group.end(), has_key)) continue;
    for (const auto& alternative : group)
      if (!has_key(alternative)) out.insert(out.end(), alternative.begin(), alternative.end());
  }
  return out;
}

namespace {

// The "one of" groups (TableSchema::one_of) of each table.
void add_one_of_groups(std::vector<TableSchema>& tables) {
  const std::vector<std::pair<std::string_view, OneOf>> groups = {
      {"cable", {{"layers"}, {"strand"}}},
      {"layer", {{"wire"}, {"strand"}, {"braid"}}},
      {"braid", {{"angle"}, {"picks"}}},
      {"layer", {{"lay_length"}, {"lay_angle"}}},
      {"cable.lubricant", {{"void_fill"}, {"mass_fraction"}}},
      {"camera", {{"look_at"}, {"orbit"}}},
      {"camera", {{"fov"}, {"focal_length"}}},
      {"backdrop", {{"material"}, {"color"}}},
      {"material", {{"base_color"}, {"substrate_color"}}},
      {"material.finish", {{"alpha"}, {"alpha_along", "alpha_across"}}},
  };
  for (const auto& [id, group] : groups)
    for (TableSchema& t : tables)
      if (t.id == id) t.one_of.push_back(group);
}

std::vector<TableSchema> make_schema() {
  constexpr unsigned vec3 = kNumberArray;
  return {
      {"",
       {{"include", kString | kStringArray},
        {"cable", kTable, "cable"},
        {"cables", kTableArray, "cable"},
        {"strands", kTableMap, "strand"},
        {"materials", kTableMap, "material"},
        {"camera", kTable, "camera"},
        {"environment", kTable, "environment"},
        {"lights", kTableArray, "lights"},
        {"studio", kTable, "studio"},
        {"backdrop", kTable, "backdrop"},
        {"render", kTable, "render"},
        {"output", kTable, "output"}}},
      {"cable",
       {{"name", kString},
        {"length", kNumber},
        {"cut_back", kString},
        {"allow_overlap", kBool},
        {"overlap_tolerance", kNumber},
        {"material", kString},
        {"lubricant", kTable, "cable.lubricant"},
        {"path", kTable, "cable.path"},
        {"tensile_grade_mpa", kNumber},
        {"spinning_loss_factor", kNumber},
        {"position", vec3},
        {"axis", vec3},
        {"up", vec3},
        {"strand", kString},
        {"layers", kTableArray, "layer"}}},
      {"cable.lubricant", {{"material", kString}, {"void_fill", kNumber}, {"mass_fraction", kNumber}}},
      {"cable.path",
       {{"shape", kString},
        {"radius", kNumber},
        {"angle", kNumber},
        {"pitch", kNumber},
        {"turns", kNumber},
        {"points", kArrayArray}}},
      {"layer",
       {{"name", kString},
        {"count", kInteger},
        {"wire", kTable, "wire"},
        {"strand", kString | kTable, "strand"},
        {"lay_length", kNumber},
        {"lay_angle", kNumber},
        {"direction", kString},
        {"pitch_radius", kNumber},
        {"phase", kNumber},
        {"material", kString},
        {"materials", kStringArray},
        {"cut_back", kNumber},
        {"braid", kTable, "braid"},
        {"overlap", kNumber}}},
      {"braid",
       {{"carriers", kInteger},
        {"ends", kInteger},
        {"wire", kTable, "wire"},
        {"angle", kNumber},
        {"picks", kNumber},
        {"pattern", kString}}},
      {"wire",
       {{"profile", kString},
        {"diameter", kNumber},
        {"inner_diameter", kNumber},
        {"outer_diameter", kNumber},
        {"thickness", kNumber},
        {"width", kNumber},
        {"height", kNumber},
        {"inner_width", kNumber},
        {"corner_radius", kNumber},
        {"solid_fraction", kNumber}}},
      {"strand", {{"layers", kTableArray, "layer"}, {"material", kString}}},
      {"camera",
       {{"projection", kString},
        {"look_at", kTable, "camera.look_at"},
        {"orbit", kTable, "camera.orbit"},
        {"fov", kNumber},
        {"focal_length", kNumber},
        {"sensor_height", kNumber},
        {"f_stop", kNumber},
        {"focus_distance", kNumber | kString},
        {"ortho_height", kNumber},
        {"framing_margin", kNumber}}},
      {"camera.look_at", {{"eye", vec3}, {"target", vec3}, {"up", vec3}}},
      {"camera.orbit", {{"azimuth", kNumber}, {"elevation", kNumber}, {"distance", kNumber | kString}}},
      {"environment",
       {{"map", kString}, {"color", vec3}, {"intensity", kNumber}, {"rotation", kNumber}, {"visible", kBool}}},
      {"lights",
       {{"type", kString},
        {"position", vec3},
        {"target", vec3},
        {"up", vec3},
        {"width", kNumber},
        {"height", kNumber},
        {"diameter", kNumber},
        {"color", vec3},
        {"intensity", kNumber},
        {"two_sided", kBool},
        {"spread", kNumber},
        {"visible", kBool},
        {"direction", vec3},
        {"irradiance", kNumber},
        {"angular_diameter", kNumber}}},
      {"studio",
       {{"preset", kString},
        {"key_intensity", kNumber},
        {"fill_intensity", kNumber},
        {"rim_intensity", kNumber},
        {"color", vec3}}},
      {"backdrop",
       {{"mode", kString},
        {"shape", kString},
        {"material", kString},
        {"color", vec3},
        {"floor_offset", kNumber},
        {"curve_radius", kNumber}}},
      {"render",
       {{"spp", kInteger},
        {"min_spp", kInteger},
        {"noise_threshold", kNumber},
        {"time_limit", kNumber},
        {"max_depth", kInteger},
        {"rr_depth", kInteger},
        {"seed", kInteger},
        {"filter", kString},
        {"filter_radius", kNumber},
        {"clamp", kNumber},
        {"filter_glossy", kNumber},
        {"denoise", kBool},
        {"threads", kInteger},
        {"curves_as_meshes", kBool},
        {"curves_as_tubes", kBool}}},
      {"output",
       {{"width", kInteger},
        {"height", kInteger},
        {"crop", kNumberArray},
        {"name", kString},
        {"directory", kString},
        {"formats", kString | kStringArray},
        {"view", kString},
        {"look", kString},
        {"exposure", kNumber},
        {"png_bits", kInteger},
        {"exr_half", kBool},
        {"exr_compression", kString}}},
      {"material",
       {{"name", kString},
        {"base", kString},
        {"model", kString},
        {"description", kString},
        {"source", kString},
        {"density", kNumber},
        {"density_source", kString},
        {"price_per_kg", kNumber},
        {"currency", kString},
        {"price_source", kString},
        {"tensile_grade_mpa", kNumber},
        {"default_finish", kString},
        {"ior", kNumber},
        {"base_color", vec3},
        {"substrate_color", vec3},
        {"clearcoat", kNumber},
        {"clearcoat_alpha", kNumber},
        {"optics", kTable, "material.optics"},
        {"finish", kTableMap, "material.finish"}}},
      {"material.optics",
       {{"source", kString}, {"wavelength_nm", kNumberArray}, {"n", kNumberArray}, {"k", kNumberArray}}},
      {"material.finish",
       {{"description", kString},
        {"alpha", kNumber},
        {"alpha_along", kNumber},
        {"alpha_across", kNumber},
        {"reflectance_scale", kNumber}}},
  };
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions), so
// "lay_lenght" is one edit from "lay_length".
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

}  // namespace

const std::vector<TableSchema>& schema_tables() {
  static const std::vector<TableSchema> tables = [] {
    std::vector<TableSchema> t = make_schema();
    add_one_of_groups(t);
    return t;
  }();
  return tables;
}

const TableSchema& schema_table(std::string_view id) {
  for (const TableSchema& t : schema_tables())
    if (t.id == id) return t;
  throw std::logic_error("scene schema has no table `" + std::string(id) + "`");
}

std::vector<std::string> documented_key_names() {
  std::vector<std::string> names;
  for (const TableSchema& t : schema_tables())
    for (const KeySchema& k : t.keys)
      names.push_back(t.id.empty() ? std::string(k.name) : std::string(t.id) + "." + std::string(k.name));
  std::sort(names.begin(), names.end());
  return names;
}

std::string describe_types(unsigned types) {
  std::vector<std::string> parts;
  if ((types & kNumber) == kNumber) parts.push_back("a number");
  else if (types & kInteger) parts.push_back("an integer");
  else if (types & kFloat) parts.push_back("a floating-point number");
  if (types & kString) parts.push_back("a string");
  if (types & kBool) parts.push_back("a boolean (true or false)");
  if (types & kNumberArray) parts.push_back("an array of numbers");
  if (types & kStringArray) parts.push_back("an array of strings");
  if (types & (kTable | kTableMap)) parts.push_back("a table");
  if (types & kTableArray) parts.push_back("an array of tables");
  if (types & kArrayArray) parts.push_back("an array of arrays");
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += i + 1 == parts.size() ? " or " : ", ";
    out += parts[i];
  }
  return out;
}

std::string closest_match(std::string_view word, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  std::size_t best_distance = static_cast<std::size_t>(-1);
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) best_distance = d, best = c;
  }
  // A typo, not a different word: at most a third of the letters wrong (and at least
  // one edit allowed for short keys).
  const std::size_t allowed = std::max<std::size_t>(1, std::max(word.size(), best.size()) / 3);
  if (best.empty() || best_distance > allowed) return {};
  return std::string(best);
}

}  // namespace helix::scene
