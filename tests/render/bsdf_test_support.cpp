// The helpers shared by the BSDF tests; see bsdf_test_support.h.
#include "bsdf_test_support.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace helix::render::test {

Vec3f direction(float theta_deg, float phi_deg) {
  const float t = static_cast<float>(theta_deg * kPi / 180), p = static_cast<float>(phi_deg * kPi / 180);
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

// ---------------------------------------------------------------- materials for tests

// Copper n, k fallback (if materials/copper.toml is missing): P. B. Johnson and R. W.
// Christy, Phys. Rev. B 6, 4370 (1972), as tabulated in refractiveindex.info (Cu/Johnson).
const SpectralTable kCopperN{{342.5f, 367.9f, 397.4f, 430.5f, 471.4f, 520.9f, 548.6f, 582.1f, 616.8f, 659.5f, 704.5f, 756.0f, 821.1f, 892.0f},
                             {1.36f, 1.36f, 1.32f, 1.25f, 1.25f, 1.18f, 1.02f, 0.70f, 0.30f, 0.22f, 0.21f, 0.24f, 0.26f, 0.30f}};
const SpectralTable kCopperK{{342.5f, 367.9f, 397.4f, 430.5f, 471.4f, 520.9f, 548.6f, 582.1f, 616.8f, 659.5f, 704.5f, 756.0f, 821.1f, 892.0f},
                             {1.864f, 1.975f, 2.116f, 2.305f, 2.483f, 2.608f, 2.577f, 2.704f, 3.205f, 3.747f, 4.205f, 4.665f, 5.180f, 5.768f}};
// Brass Cu70Zn30 fallback: M. R. Querry, CRDC-CR-85034 (1985), via refractiveindex.info.
const SpectralTable kBrassN{{350, 400, 450, 500, 550, 600, 650, 700, 750, 800, 850},
                            {1.504f, 1.445f, 1.094f, 0.686f, 0.527f, 0.450f, 0.444f, 0.446f, 0.457f, 0.473f, 0.490f}};
const SpectralTable kBrassK{{350, 400, 450, 500, 550, 600, 650, 700, 750, 800, 850},
                            {1.815f, 1.805f, 1.829f, 2.250f, 2.765f, 3.253f, 3.695f, 4.106f, 4.501f, 4.890f, 5.269f}};

namespace {

// Reads `key = [ numbers ]` from a materials/<name>.toml file (tests only; the scene
// library owns real TOML parsing).
std::vector<float> read_toml_array(const std::string& text, const std::string& key) {
  std::vector<float> out;
  const std::size_t at = text.find("\n" + key + " = [");
  if (at == std::string::npos) return out;
  const std::size_t open = text.find('[', at), close = text.find(']', open);
  std::string body = text.substr(open + 1, close - open - 1);
  std::replace(body.begin(), body.end(), ',', ' ');
  std::istringstream in(body);
  float v;
  while (in >> v) out.push_back(v);
  return out;
}

}  // namespace

std::pair<SpectralTable, SpectralTable> metal_optics(const std::string& name, const SpectralTable& n,
                                                     const SpectralTable& k) {
  std::ifstream file(std::string(HELIX_SOURCE_DIR) + "/materials/" + name + ".toml");
  if (file) {
    std::stringstream ss;
    ss << file.rdbuf();
    const std::string text = ss.str();
    const auto w = read_toml_array(text, "wavelength_nm"), nv = read_toml_array(text, "n"), kv = read_toml_array(text, "k");
    if (!w.empty() && w.size() == nv.size() && w.size() == kv.size()) return {{w, nv}, {w, kv}};
  }
  return {n, k};
}

MaterialDesc conductor(float ax, float ay, bool perfect) {
  MaterialDesc d;
  d.name = "test-copper";
  d.model = MaterialModel::Conductor;
  d.eta = kCopperN;
  d.k = kCopperK;
  d.alpha_along = ax;
  d.alpha_across = ay;
  d.perfect_mirror_fresnel = perfect;
  return d;
}
MaterialDesc dielectric(float ax, float ay, float ior) {
  MaterialDesc d;
  d.name = "test-glass";
  d.model = MaterialModel::Dielectric;
  d.alpha_along = ax;
  d.alpha_across = ay;
  d.ior = ior;
  d.base_color = Rgb{1, 1, 1};
  return d;
}
MaterialDesc plastic(float ax, float ay, Rgb base, float clearcoat, float clearcoat_alpha) {
  MaterialDesc d;
  d.name = "test-plastic";
  d.model = MaterialModel::Plastic;
  d.alpha_along = ax;
  d.alpha_across = ay;
  d.base_color = base;
  d.clearcoat = clearcoat;
  d.clearcoat_alpha = clearcoat_alpha;
  return d;
}
MaterialDesc diffuse(Rgb base) {
  MaterialDesc d;
  d.name = "test-diffuse";
  d.model = MaterialModel::Diffuse;
  d.base_color = base;
  return d;
}

// ---------------------------------------------------------------- quadrature and statistics

namespace {

// Regularised upper incomplete gamma Q(a, x) (series / Lentz continued fraction, as in
// Press et al., Numerical Recipes, 3rd ed., section 6.2).
double gamma_q(double a, double x) {
  if (x <= 0) return 1;
  const double gln = std::lgamma(a);
  if (x < a + 1) {
    double ap = a, sum = 1 / a, del = sum;
    for (int n = 0; n < 10000; ++n) {
      ap += 1;
      del *= x / ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * 1e-15) break;
    }
    return 1 - sum * std::exp(-x + a * std::log(x) - gln);
  }
  double b = x + 1 - a, c = 1 / 1e-300, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - gln) * h;
}

// Adaptive Simpson quadrature (Lyness), with an initial split so that narrow lobes
// are not stepped over.
double adaptive_simpson_step(const std::function<double(double)>& f, double a, double b, double fa, double fm,
                             double fb, double whole, double eps, int depth) {
  const double m = (a + b) / 2, lm = (a + m) / 2, rm = (m + b) / 2;
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
  const double delta = left + right - whole;
  if (depth <= 0 || std::abs(delta) <= 15 * eps) return left + right + delta / 15;
  return adaptive_simpson_step(f, a, m, fa, flm, fm, left, eps / 2, depth - 1) +
         adaptive_simpson_step(f, m, b, fm, frm, fb, right, eps / 2, depth - 1);
}

}  // namespace

double integrate(const std::function<double(double)>& f, double a, double b, double eps, int splits) {
  double sum = 0;
  for (int i = 0; i < splits; ++i) {
    const double x0 = a + (b - a) * i / splits, x1 = a + (b - a) * (i + 1) / splits, xm = (x0 + x1) / 2;
    const double f0 = f(x0), fm = f(xm), f1 = f(x1);
    sum += adaptive_simpson_step(f, x0, x1, f0, fm, f1, (x1 - x0) / 6 * (f0 + 4 * fm + f1), eps / splits, 12);
  }
  return sum;
}

std::size_t Chi2Grid::cell(const Vec3f& w) const {
  double phi = std::atan2(w.y, w.x);
  if (phi < 0) phi += 2 * kPi;
  const int ic = std::clamp(static_cast<int>((w.z - cos_lo) / dcos), 0, n_cos - 1);
  const int ip = std::clamp(static_cast<int>(phi / dphi), 0, n_phi - 1);
  return static_cast<std::size_t>(ic * n_phi + ip);
}

Chi2Result pearson_chi2(const std::vector<double>& observed, const std::vector<double>& expected) {
  Chi2Result res;
  // Pool low-expectation cells (sorted by expectation).
  std::vector<std::size_t> order(observed.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return expected[a] < expected[b]; });
  double pooled_obs = 0, pooled_exp = 0, chi2 = 0;
  int cells = 0;
  for (std::size_t i : order) {
    if (expected[i] == 0 && observed[i] > 0) {
      res.message = "samples in a cell of zero probability";
      return res;
    }
    if (expected[i] < 5) {
      pooled_obs += observed[i];
      pooled_exp += expected[i];
      if (pooled_exp >= 5) {
        chi2 += sqr(pooled_obs - pooled_exp) / pooled_exp;
        ++cells;
        pooled_obs = pooled_exp = 0;
      }
      continue;
    }
    chi2 += sqr(observed[i] - expected[i]) / expected[i];
    ++cells;
  }
  if (pooled_exp > 0) {
    chi2 += sqr(pooled_obs - pooled_exp) / std::max(pooled_exp, 5.0);  // remainder
    ++cells;
  }
  res.chi2 = chi2;
  res.dof = cells - 1;
  res.p_value = res.dof > 0 ? gamma_q(res.dof / 2.0, chi2 / 2) : 1.0;
  return res;
}

// ---------------------------------------------------------------- chi-square cases

std::vector<Chi2Case> chi2_cases() {
  std::vector<Chi2Case> cases;
  const float thetas[] = {10, 50, 80};
  struct Rough {
    const char* name;
    float ax, ay;
  };
  const Rough roughs[] = {{"a005", 0.05f, 0.05f}, {"a02", 0.2f, 0.2f}, {"a05", 0.5f, 0.5f}, {"aniso", 0.08f, 0.4f}};
  for (float t : thetas) {
    const std::string ts = "_t" + std::to_string(static_cast<int>(t));
    cases.push_back({"diffuse" + ts, diffuse({0.7f, 0.5f, 0.3f}), t, 0});
    for (const Rough& r : roughs) {
      const float phi = r.ax == r.ay ? 0.0f : 35.0f;
      cases.push_back({std::string("conductor_") + r.name + ts, conductor(r.ax, r.ay), t, phi});
      cases.push_back({std::string("dielectric_out_") + r.name + ts, dielectric(r.ax, r.ay), t, phi, true});
      cases.push_back({std::string("dielectric_in_") + r.name + ts, dielectric(r.ax, r.ay), 180 - t, phi, true});
      cases.push_back({std::string("plastic_") + r.name + ts, plastic(r.ax, r.ay, {0.6f, 0.3f, 0.2f}), t, phi});
    }
    cases.push_back({"plastic_clearcoat" + ts, plastic(0.3f, 0.3f, {0.2f, 0.4f, 0.7f}, 0.7f, 0.05f), t, 20});
    cases.push_back({"plastic_smoothcoat" + ts, plastic(0, 0, {0.2f, 0.4f, 0.7f}), t, 0});
  }
  return cases;
}

std::vector<Chi2Case> chi2_cases(MaterialModel model) {
  std::vector<Chi2Case> cases;
  for (Chi2Case& c : chi2_cases())
    if (c.desc.model == model) cases.push_back(std::move(c));
  return cases;
}

void expect_chi2_passes(const Chi2Case& c) {
  const Material material(c.desc);
  SampledWavelengths lambda = SampledWavelengths::sample_visible(0.37f);
  const Bsdf bsdf = material.bsdf(lambda);
  const Vec3f wo = direction(c.theta_deg, c.phi_deg);
  const Chi2Result r = chi2_test(bsdf, wo, c.sphere, 200000, std::hash<std::string>{}(c.name));
  ASSERT_TRUE(r.message.empty()) << r.message;
  // Sidak correction over all chi-square tests at significance 0.01.
  const double n_tests = static_cast<double>(chi2_cases().size());
  const double threshold = 1 - std::pow(1 - 0.01, 1 / n_tests);
  EXPECT_GT(r.p_value, threshold) << "chi2 = " << r.chi2 << ", dof = " << r.dof;
  EXPECT_LE(r.pdf_integral, 1.002) << "pdf integrates above 1";
  std::printf("chi2 %s: p = %.3g (chi2 %.1f, dof %d, pdf integral %.4f)\n", c.name.c_str(), r.p_value, r.chi2, r.dof,
              r.pdf_integral);
}

// ---------------------------------------------------------------- albedo

Albedo albedo(const Bsdf& bsdf, const Vec3f& wo, int n, std::uint64_t seed) {
  Pcg32 rng(seed);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const auto s = bsdf.sample(wo, rng.next_float(), rng.next_float(), rng.next_float());
    double w = 0;
    if (s && s->pdf > 0) w = (s->f * (std::abs(s->wi.z) / s->pdf)).average();
    sum += w;
    sum2 += w * w;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

}  // namespace helix::render::test
