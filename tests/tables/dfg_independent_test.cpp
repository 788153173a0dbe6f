// SPDX-License-Identifier: MIT
// The baked 128 x 128 DFG table, read back from its EXR, against a second integrator that
// shares no code with the baker: tanh-sinh over the light direction (theta_l, phi_l) instead of
// Gauss-Legendre over the half vector, graded towards the mirror direction and the horizon.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <random>

#include "../support/tanh_sinh.h"
#include "io/exr.h"
#include "brdfbake/physics/ggx.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {

const double pi = std::acos(-1.0);

/// (A, B) = integral over l of (1 - Fc, Fc) D G2 / (4 mu), height-correlated GGX, with
/// h = normalize(v + l) and D from tan^2(theta_h) (Walter 2007 eq. 20 with n.l cancelled).
std::array<double, 2> dfg_over_light(double mu, double alpha) {
  const double sin_v = std::sqrt(1 - mu * mu), theta_v = std::acos(mu);
  const double lambda_v = ggx::Lambda(mu, alpha);
  auto at = [&](double theta, double phi, int channel) {
    const double lx = std::sin(theta) * std::cos(phi), ly = std::sin(theta) * std::sin(phi);
    const double lz = std::cos(theta);
    const double hx = sin_v + lx, hy = ly, hz = mu + lz;
    const double len = std::sqrt(hx * hx + hy * hy + hz * hz);
    const double vh = (sin_v * hx + mu * hz) / len;
    const double D = ggx::D_tan2((hx * hx + hy * hy) / (hz * hz), alpha);
    const double G2 = 1 / (1 + lambda_v + ggx::Lambda(lz, alpha));
    const double fc = std::pow(1 - vh, 5);
    return D * G2 / (4 * mu) * (channel == 0 ? 1 - fc : fc) * std::sin(theta);
  };
  const double finest = alpha / 4;
  const auto theta_breaks = test::breakpoints(0, pi / 2, {theta_v, pi / 2}, finest);
  const auto phi_breaks = test::breakpoints(0, pi, {pi}, finest);
  std::array<double, 2> out{};
  for (int c = 0; c < 2; ++c) {
    const auto over_phi = [&](double theta) {
      return test::integrate([&](double phi) { return at(theta, phi, c); }, phi_breaks, 3);
    };
    out[c] = 2 * test::integrate(over_phi, theta_breaks, 3);  // phi in [0, pi], mirrored
  }
  return out;
}

TEST(DfgIndependent, BakedExrAgreesWithLightSpaceIntegration) {
  Job spec;
  spec.kind = &kind_named("dfg");
  spec.name = "dfg";
  spec.size = {128, 128};
  const Table t = bake(spec);
  const std::string path = (std::filesystem::temp_directory_path() / "brdfbake_dfg_independent.exr").string();
  write_exr(t, path);

  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& s = in->spec();
  ASSERT_EQ(s.width, 128);
  ASSERT_EQ(s.height, 128);
  ASSERT_EQ(s.nchannels, 2);
  std::vector<float> px(128 * 128 * 2);
  ASSERT_TRUE(in->read_image(0, 0, 0, 2, OIIO::TypeDesc::FLOAT, px.data()));
  in->close();
  std::filesystem::remove(path);

  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> texel(0, 127);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    const int i = texel(rng), j = texel(rng);
    const double mu = (i + 0.5) / 128, r = (j + 0.5) / 128;
    const auto ref = dfg_over_light(mu, r * r);
    for (int c = 0; c < 2; ++c) {
      const double baked = px[(j * 128 + i) * 2 + c];
      EXPECT_NEAR(baked, ref[c], 1e-7) << "texel (" << i << ", " << j << ") channel " << c;
      worst = std::max(worst, std::abs(baked - ref[c]));
    }
  }
  RecordProperty("max_abs_difference", std::to_string(worst));
  std::printf("max |baked - independent| over 50 texels: %.2e\n", worst);
}

}  // namespace
}  // namespace brdfbake
