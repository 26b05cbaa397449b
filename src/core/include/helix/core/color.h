#pragma once
// Linear-light RGB triple. Unless a name says otherwise, values are linear Rec.709 /
// sRGB primaries, D65 white (the scene-linear space of Helix).
namespace helix {

struct Rgb {
  float r = 0, g = 0, b = 0;

  friend constexpr Rgb operator+(Rgb a, Rgb c) { return {a.r + c.r, a.g + c.g, a.b + c.b}; }
  friend constexpr Rgb operator*(Rgb a, float s) { return {a.r * s, a.g * s, a.b * s}; }
  friend constexpr bool operator==(const Rgb&, const Rgb&) = default;
};

/// Relative luminance Y of linear Rec.709 RGB (ITU-R BT.709-6, item 3.2).
inline constexpr float kRec709LuminanceR = 0.2126f, kRec709LuminanceG = 0.7152f, kRec709LuminanceB = 0.0722f;
constexpr float luminance(const Rgb& c) {
  return kRec709LuminanceR * c.r + kRec709LuminanceG * c.g + kRec709LuminanceB * c.b;
}

}  // namespace helix
