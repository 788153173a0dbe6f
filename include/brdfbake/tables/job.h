// SPDX-License-Identifier: MIT
// A job: one table as the recipe asked for it, every choice explicit and validated. A Job bakes
// one kind (kind.h); a CombinedJob packs channels of several jobs into one texture.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "brdfbake/integrate/level.h"
#include "brdfbake/integrate/mc_settings.h"
#include "brdfbake/physics/microfacet.h"
#include "brdfbake/tables/axis.h"
#include "brdfbake/tables/table.h"
#include "brdfbake/util/enum_names.h"

namespace brdfbake {

struct KindInfo;  // tables/kind.h: what a table kind is

inline constexpr EnumNames precision_names{std::pair{Precision::half, std::string_view("half")},
                                           std::pair{Precision::float32, std::string_view("float")},
                                           std::pair{Precision::unorm16, std::string_view("unorm16")},
                                           std::pair{Precision::unorm8, std::string_view("unorm8")}};

/// The visibility (masking) term of a sheen table.
enum class SheenVisibility {
  gltf_fit,   ///< glTF KHR_materials_sheen: G2 = 1 / (1 + L(v) + L(l)), L Estevez & Kulla's fit
  smith,      ///< the exact Smith Lambda of the Charlie NDF, numeric (Heitz 2014), height-correlated
  ashikhmin,  ///< Ashikhmin / Neubelt V = 1 / (4 (NoL + NoV - NoL NoV)) (Filament's cloth)
};
inline constexpr EnumNames sheen_visibility_names{
    std::pair{SheenVisibility::gltf_fit, std::string_view("gltf-fit")},
    std::pair{SheenVisibility::smith, std::string_view("smith")},
    std::pair{SheenVisibility::ashikhmin, std::string_view("ashikhmin")}};

/// The Fresnel term of an favg table (and of glass).
enum class FresnelModel {
  dielectric,  ///< exact unpolarised dielectric Fresnel with total internal reflection
  schlick,     ///< Schlick's F0 + (1 - F0)(1 - mu)^5
};
inline constexpr EnumNames fresnel_model_names{
    std::pair{FresnelModel::dielectric, std::string_view("dielectric")},
    std::pair{FresnelModel::schlick, std::string_view("schlick")}};

/// The masking-shadowing term of refraction (recipe key transmission_masking; name() gives the
/// recipe's spelling).
enum class TransmissionMasking {
  height_correlated,  ///< "height-correlated": G2 = B(1 + Lambda_i, 1 + Lambda_o), the Beta function (Heitz 2014 eq. 101)
  separable,          ///< "separable": G2 = G1(i) G1(o) = 1 / ((1 + Lambda_i) (1 + Lambda_o)) (Walter 2007 eq. 23)
  pbrt_cycles,        ///< "pbrt-cycles": G2 = 1 / (1 + Lambda_i + Lambda_o), the reflection form pbrt-v4 and Cycles use
};
inline constexpr EnumNames transmission_masking_names{
    std::pair{TransmissionMasking::height_correlated, std::string_view("height-correlated")},
    std::pair{TransmissionMasking::separable, std::string_view("separable")},
    std::pair{TransmissionMasking::pbrt_cycles, std::string_view("pbrt-cycles")}};

/// Which side of a dielectric interface the light comes from.
enum class GlassSide {
  enter,  ///< from outside: relative eta = IOR > 1
  leave,  ///< from inside: relative eta = 1 / IOR < 1
};
inline constexpr EnumNames glass_side_names{
    std::pair{GlassSide::enter, std::string_view("enter")},
    std::pair{GlassSide::leave, std::string_view("leave")}};

/// Channel layout of a dfg table.
enum class DfgLayout {
  scale_bias,  ///< (A, B): shade F0 A + F90 B
  filament,    ///< (B, E): Filament's multiscatter layout, shade mix(B, E, F0)
};
inline constexpr EnumNames dfg_layout_names{
    std::pair{DfgLayout::scale_bias, std::string_view("scale-bias")},
    std::pair{DfgLayout::filament, std::string_view("filament")}};

/// How the integrals are computed.
enum class Method {
  automatic,   ///< the cheapest method that meets the tolerance (the default)
  quadrature,  ///< the deterministic quadrature at its production orders (error ~1e-10)
  mc,          ///< Monte Carlo with the given sampler, point set and sample count
};
inline constexpr EnumNames method_names{
    std::pair{Method::automatic, std::string_view("auto")},
    std::pair{Method::quadrature, std::string_view("quadrature")},
    std::pair{Method::mc, std::string_view("mc")}};

/// Output formats of a table.
enum class Format {
  exr,     ///< OpenEXR (io/exr.h)
  ktx2,    ///< KTX 2.0, uncompressed float (io/ktx2.h)
  header,  ///< a self-contained C++ header with the values and the conventions (io/c_header.h)
  inc,     ///< just the comma-separated values, the include form engines paste (Filament's .inc)
  png,     ///< a colour-managed preview for people, NAME.preview.png (io/preview.h); not data
  png16,   ///< the table as data: NAME.png, 16-bit linear RGB, untagged (io/data_png.h; glTF-Sample-Viewer)
  glsl,    ///< NAME.glsl: GLSL functions that look the table up and apply it (io/shader_code.h)
  hlsl,    ///< NAME.hlsl: the same in HLSL (io/shader_code.h)
  tiff,    ///< NAME.tiff: the table as TIFF data, by the OpenImageIO module (io/image_file.h)
  hdr,     ///< NAME.hdr: the table as Radiance RGBE data, by the OpenImageIO module (io/image_file.h)
  sheet,   ///< NAME.sheet.png: a labelled picture for people, by the OpenImageIO module (io/sheet.h)
};
inline constexpr EnumNames format_names{
    std::pair{Format::exr, std::string_view("exr")},
    std::pair{Format::ktx2, std::string_view("ktx2")},
    std::pair{Format::header, std::string_view("header")},
    std::pair{Format::inc, std::string_view("inc")},
    std::pair{Format::png, std::string_view("png")},
    std::pair{Format::png16, std::string_view("png16")},
    std::pair{Format::glsl, std::string_view("glsl")},
    std::pair{Format::hlsl, std::string_view("hlsl")},
    std::pair{Format::tiff, std::string_view("tiff")},
    std::pair{Format::hdr, std::string_view("hdr")},
    std::pair{Format::sheet, std::string_view("sheet")}};

/// Whether writing format `f` needs the OpenImageIO module (platform/image_module.h).
constexpr bool needs_image_module(Format f) { return f == Format::tiff || f == Format::hdr || f == Format::sheet; }

/// What every written table carries beyond its values: its file stem, storage and provenance.
struct TableOutput {
  std::string name;
  Precision precision = Precision::float32;
  std::vector<Format> formats = {Format::exr};
  int ktx2_components = 0;   ///< ktx2_format's components per texel (1, 2, 4); 0: by the channels
  std::string recipe_entry;  ///< the entry as written in the recipe, for provenance
  bool ktx2_2d = false;      ///< ktx2_1d = "2d": a 1-D table's KTX2 is N x 1 (Table::ktx2_2d)

  friend bool operator==(const TableOutput&, const TableOutput&) = default;
};

/// One kind's table. The fields past `kind` are the options of every kind; a kind's option reader
/// (src/kinds/) sets only its own, and the others keep their defaults.
struct Job : TableOutput {
  const KindInfo* kind = nullptr;
  std::vector<int> size;  ///< [x, y], [n] for a 1-D table, [x, y, z] for a 3-D one

  // The sampling of the axes.
  Mapping roughness = Mapping::squared;  ///< perceptual r (alpha = r^2) or alpha
  Grid grid = Grid::texel_center;
  bool transposed = false;  ///< x = roughness, y = mu (Blender Cycles' order) instead of x = mu, y = roughness
  bool flip_y = false;      ///< the rows stored in reverse: row 0 holds the highest y (Axis::flipped)
  double min_mu = 0;        ///< the mu coordinate is clamped to >= min_mu (Cycles: 1e-4)
  bool compat_shipped = false;  ///< Filament's shipped rows: r = min((j + 1.5) / N, 1), one texel rougher
  /// The IOR axis of favg (dielectric), glass and glass_eavg: range and mapping (its size is the
  /// kind's size entry); for favg with Schlick the axis is F0 over [0, 1].
  Axis ior = ior_axis(0, Grid::texel_center, Mapping::linear, 1.0, 3.0);

  // The model.
  Distribution distribution = Distribution::ggx;
  Masking masking = Masking::height_correlated;
  DfgLayout layout = DfgLayout::scale_bias;                 ///< dfg
  SheenVisibility visibility = SheenVisibility::gltf_fit;  ///< sheen
  FresnelModel fresnel = FresnelModel::dielectric;          ///< favg
  TransmissionMasking transmission = TransmissionMasking::height_correlated;  ///< glass
  GlassSide side = GlassSide::enter;                        ///< glass, glass_eavg
  /// glass, glass_eavg: refraction through an interface with |eta - 1| below this is that of a
  /// smooth interface (Cycles' bsdf_microfacet_sample: 1e-4); 0: never.
  double smooth_refraction_within = 0;

  // The method.
  Method method = Method::automatic;
  McSettings mc;         ///< for method = mc
  double tolerance = 0;  ///< absolute error budget for method = auto; 0: by precision
  std::optional<Level> quadrature_level;  ///< for method = quadrature; none: the production level

  // size = "auto".
  bool auto_size = false;          ///< the smallest power of two meeting lookup_tolerance
  double lookup_tolerance = 1e-4;  ///< bilinear lookups within this of the truth
  double lookup_min_nov = 0.02;    ///< NoV below this is not held to it
  bool auto_precision = false;     ///< no precision key: half if it meets lookup_tolerance

  /// The quadrature level to use (the production level unless one is set).
  Level level() const { return quadrature_level.value_or(production_level); }

  /// The tolerance method = auto must meet: as given, else by the storage's resolution: 1e-5
  /// for half, 1e-7 for float, and a tenth of half a unit or less for unorm (1e-6 for unorm16's
  /// 7.6e-6, 1e-4 for unorm8's 2e-3), so that rounding dominates the stated error bound.
  double effective_tolerance() const {
    if (tolerance > 0) return tolerance;
    switch (precision) {
      case Precision::half: return 1e-5;
      case Precision::unorm16: return 1e-6;
      case Precision::unorm8: return 1e-4;
      case Precision::float32: break;
    }
    return 1e-7;
  }

  friend bool operator==(const Job&, const Job&) = default;
};

/// Whether a and b bake the same values (they may differ in name, formats and recipe entry):
/// the channels of a combined table that come from one job are baked once.
bool same_values(const Job& a, const Job& b);

/// One channel of a combined table: the channel `channel` of job's kind, named `as` here.
struct ChannelSource {
  Job job;
  std::string channel;
  std::string as;

  friend bool operator==(const ChannelSource&, const ChannelSource&) = default;
};

/// Channels of several kinds in one texture, as engines pack them (Filament's R = B, G = E,
/// B = cloth; Frostbite's A, B, Disney diffuse; MaterialX's A, B, sheen). The sources share one
/// set of axes.
struct CombinedJob : TableOutput {
  std::vector<ChannelSource> channels;

  friend bool operator==(const CombinedJob&, const CombinedJob&) = default;
};

/// The sizes a table may have per axis: 2-D and 1-D tables up to 4096, 3-D ones up to 256.
inline constexpr int min_table_size = 2, max_table_size = 4096, max_table_size_3d = 256;

/// The most channels a combined table may have (an RGBA texel).
inline constexpr int max_combined_channels = 4;

/// A recipe's table: one kind's or a combined one.
using TableJob = std::variant<Job, CombinedJob>;

/// The name, storage and formats of either.
const TableOutput& output_of(const TableJob& job);

/// The dimensions of either (a combined table has its sources' shape).
const std::vector<int>& size_of(const TableJob& job);

/// The mu axis of a 2-D table as `job` asks for it (grid, min_mu).
Axis job_mu_axis(const Job& job);
/// The roughness axis as `job` asks for it (roughness mapping, grid, compat_shipped), of `size` entries.
Axis job_roughness_axis(const Job& job, int size);
/// The IOR (or F0) axis as `job` asks for it, of `size` entries.
Axis job_ior_axis(const Job& job, int size);

inline std::string name(SheenVisibility v) { return std::string(sheen_visibility_names(v)); }
inline std::string name(FresnelModel f) { return std::string(fresnel_model_names(f)); }
inline std::string name(TransmissionMasking m) { return std::string(transmission_masking_names(m)); }
inline std::string name(GlassSide s) { return std::string(glass_side_names(s)); }
inline std::string name(DfgLayout l) { return std::string(dfg_layout_names(l)); }
inline std::string name(Format f) { return std::string(format_names(f)); }
inline std::string name(Method m) { return std::string(method_names(m)); }
std::string name(Precision p);
std::string extension(Format f);

}  // namespace brdfbake
