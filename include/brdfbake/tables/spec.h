// SPDX-License-Identifier: MIT
// A validated table specification: what the recipe asked for, every choice explicit.
#pragma once

#include <string>
#include <vector>

#include "brdfbake/integrate/monte_carlo.h"
#include "brdfbake/physics/microfacet.h"
#include "brdfbake/tables/axis.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

enum class TableKind {
  dfg,     ///< split-sum scale A and bias B (Karis 2013), or Filament's (B, E)
  energy,  ///< directional albedo E(mu, alpha) with F = 1 (Kulla & Conty 2017)
  eavg,    ///< E_avg(alpha) = 2 integral E(mu) mu dmu (Kulla & Conty 2017)
  g1,      ///< Smith Lambda(mu, alpha) and G1 (Heitz 2014)
  sheen,   ///< Charlie sheen directional albedo E_sheen(mu, r) (Estevez & Kulla 2017)
  diffuse, ///< pre-integrated renormalised Disney diffuse (Lagarde & de Rousiers 2014)
  favg,    ///< F_avg = 2 integral F(mu) mu dmu over IOR (exact dielectric) or F0 (Schlick)
  glass,   ///< rough dielectric albedo E_R, E_T over (mu, roughness, IOR) (Kulla & Conty 2017)
  glass_eavg,  ///< the cosine-weighted averages of glass over (roughness, IOR)
};

/// The visibility (masking) term of a sheen table.
enum class SheenVisibility {
  gltf_fit,   ///< glTF KHR_materials_sheen: G2 = 1 / (1 + L(v) + L(l)), L Estevez & Kulla's fit
  smith,      ///< the exact Smith Lambda of the Charlie NDF, numeric (Heitz 2014), height-correlated
  ashikhmin,  ///< Ashikhmin / Neubelt V = 1 / (4 (NoL + NoV - NoL NoV)) (Filament's cloth)
};

/// The Fresnel term of an favg table (and of glass).
enum class FresnelModel {
  dielectric,  ///< exact unpolarised dielectric Fresnel with total internal reflection
  schlick,     ///< Schlick's F0 + (1 - F0)(1 - mu)^5
};

/// The masking-shadowing term of refraction (recipe key transmission_masking; name() gives the
/// recipe's spelling).
enum class TransmissionMasking {
  height_correlated,  ///< "height-correlated": G2 = B(1 + Lambda_i, 1 + Lambda_o), the Beta function (Heitz 2014 eq. 101)
  separable,          ///< "separable": G2 = G1(i) G1(o) = 1 / ((1 + Lambda_i) (1 + Lambda_o)) (Walter 2007 eq. 23)
  pbrt_cycles,        ///< "pbrt-cycles": G2 = 1 / (1 + Lambda_i + Lambda_o), the reflection form pbrt-v4 and Cycles use
};

/// Which side of a dielectric interface the light comes from.
enum class GlassSide {
  enter,  ///< from outside: relative eta = IOR > 1
  leave,  ///< from inside: relative eta = 1 / IOR < 1
};

/// Channel layout of a dfg table.
enum class DfgLayout {
  scale_bias,  ///< (A, B): shade F0 A + F90 B
  filament,    ///< (B, E): Filament's multiscatter layout, shade mix(B, E, F0)
};

/// How the integrals are computed.
enum class Method {
  automatic,   ///< the cheapest method that meets the tolerance (the default)
  quadrature,  ///< the deterministic quadrature at its production orders (error ~1e-10)
  mc,          ///< Monte Carlo with the given sampler, point set and sample count
};

/// Output formats of a table.
enum class Format {
  exr,     ///< OpenEXR (io/exr.h)
  ktx2,    ///< KTX 2.0, uncompressed float (io/ktx2.h)
  header,  ///< a self-contained C++ header with the values and the conventions (io/c_header.h)
  inc,     ///< just the comma-separated values, the include form engines paste (Filament's .inc)
  png,     ///< a colour-managed preview for people, NAME.preview.png (io/preview.h); not data
  png16,   ///< the table as data: NAME.png, 16-bit linear RGB, untagged (io/data_png.h; glTF-Sample-Viewer)
};

struct TableSpec {
  std::string name;
  TableKind kind = TableKind::dfg;
  std::vector<int> size;  ///< [x, y], or [n] for a 1-D table
  Distribution distribution = Distribution::ggx;
  Masking masking = Masking::height_correlated;
  Mapping roughness = Mapping::squared;  ///< perceptual r (alpha = r^2) or alpha
  Grid grid = Grid::texel_center;
  DfgLayout layout = DfgLayout::scale_bias;
  Precision precision = Precision::float32;
  std::vector<Format> formats = {Format::exr};
  int ktx2_components = 0;  ///< ktx2_format's components per texel (1, 2, 4); 0: by the channels
  Method method = Method::automatic;
  McSettings mc;           ///< for method = mc
  double tolerance = 0;    ///< absolute error budget for method = auto; 0: by precision
  int quadrature_level = -1;  ///< rung of tables/ladder.h for method = quadrature; -1: production
  bool auto_size = false;        ///< size = "auto": the smallest power of two meeting lookup_tolerance
  double lookup_tolerance = 1e-4;  ///< for size = "auto": bilinear lookups within this of the truth
  double lookup_min_nov = 0.02;    ///< for size = "auto": NoV below this is not held to it
  bool auto_precision = false;   ///< with size = "auto" and no precision key: half if it meets it
  SheenVisibility visibility = SheenVisibility::gltf_fit;  ///< kind sheen
  FresnelModel fresnel = FresnelModel::dielectric;          ///< kind favg
  TransmissionMasking transmission = TransmissionMasking::height_correlated;  ///< glass
  GlassSide side = GlassSide::enter;                        ///< glass, glass_eavg
  /// glass, glass_eavg: refraction through an interface with |eta - 1| below this is that of a
  /// smooth interface (Cycles' bsdf_microfacet_sample: 1e-4); 0: never.
  double smooth_refraction_within = 0;
  /// The IOR axis of favg (dielectric), glass and glass_eavg: size, range and mapping; for favg
  /// with Schlick the axis is F0 over [0, 1].
  Axis ior = ior_axis(16, Grid::texel_center, Mapping::linear, 1.0, 3.0);
  std::string recipe_entry;  ///< the entry as written in the recipe, for provenance

  // Engine layouts (2-D tables over mu and roughness).
  bool transposed = false;  ///< x = roughness, y = mu (Blender Cycles' order) instead of x = mu, y = roughness
  double min_mu = 0;        ///< the mu coordinate is clamped to >= min_mu (Cycles: 1e-4)
  bool compat_shipped = false;  ///< Filament's shipped rows: r = min((j + 1.5) / N, 1), one texel rougher
  /// A multi-channel table: one spec per channel (its kind and options; `source_channel` names the
  /// channel of that kind, `channel_name` its name here). Empty for a single-kind table.
  std::vector<TableSpec> sources;
  std::string source_channel;  ///< for a source: the channel of its kind it contributes
  std::string channel_name;    ///< for a source: the channel's name in the combined table

  bool combined() const { return !sources.empty(); }

  /// The quadrature level to use (the production level unless one is set).
  int level() const;

  /// The tolerance method = auto must meet: as given, else 1e-5 for half and 1e-7 for float.
  double effective_tolerance() const {
    return tolerance > 0 ? tolerance : precision == Precision::half ? 1e-5 : 1e-7;
  }
};

/// The mu axis of a 2-D table as `spec` asks for it (grid, min_mu).
Axis spec_mu_axis(const TableSpec& spec);
/// The roughness axis of a 2-D table as `spec` asks for it (roughness mapping, grid, compat_shipped).
Axis spec_roughness_axis(const TableSpec& spec);

std::string name(TableKind k);
std::string name(SheenVisibility v);
std::string name(FresnelModel f);
std::string name(TransmissionMasking m);
/// The recipe spellings of TransmissionMasking, in the enum's order.
std::vector<std::string> transmission_masking_names();
std::string name(GlassSide s);
std::string name(DfgLayout l);
std::string name(Precision p);
std::string name(Format f);
std::string name(Method m);
std::string extension(Format f);

}  // namespace brdfbake
