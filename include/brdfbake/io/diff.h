// SPDX-License-Identifier: MIT
// Comparing a table with its golden copy: structure first (dimensions, channels, axes), then values
// against absolute, relative and ULP tolerances. `brdfbake diff` and `bake --check` print this.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "brdfbake/io/reader.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// Tolerances; a value passes if it meets any tolerance given. With none given, the absolute
/// tolerance of each value comes from the golden table only: the channel's stated error estimate
/// plus the storage rounding at the golden value (see rounding_allowance). A candidate never sets
/// its own tolerance.
struct DiffTolerance {
  std::optional<double> abs, rel;
  std::optional<int64_t> ulps;  ///< in the storage precision (the coarser of the two tables')
  /// Compare values by position only: dimensions, axis sizes and channel count must agree; names,
  /// axes and the model (a third-party LUT has no brdfbake attributes) are not compared.
  bool ignore_metadata = false;

  bool given() const { return abs || rel || ulps; }
};

/// How a file really stores its values, read from its pixels (EXR channel types, the KTX2
/// vkFormat, a 16-bit PNG, a Radiance HDR), never from its attributes. rgbe: Radiance's 8-bit
/// mantissas sharing one exponent per pixel, so its rounding is relative to the pixel's largest
/// component, not to the value.
enum class PixelType { rgbe, unorm8, unorm16, half, float32 };

/// How the NEW file of a diff is to be read (a third-party LUT in another layout), applied to it
/// alone, in this order: channels picked, x and y swapped, rows reversed, sRGB decoded.
struct CandidateMapping {
  std::vector<std::string> channels;  ///< pick and order: the file's channel names, letters R, G, B, A, or indices 0..
  bool transpose = false;             ///< swap x and y (2-D and 3-D tables: per slice)
  bool flip_y = false;                ///< reverse the rows
  bool srgb = false;                  ///< decode the values through the sRGB EOTF (LUTs stored sRGB-encoded by mistake)

  bool any() const { return !channels.empty() || transpose || flip_y || srgb; }
};

/// `t` (read from `path`, whose own channel names are `file_channels`) as `m` says; ReadError
/// naming the file and the option for a channel it does not have or a 1-D table to transpose or flip.
Table map_candidate(Table t, const CandidateMapping& m, const std::vector<std::string>& file_channels, const std::string& path);

/// The sRGB EOTF (IEC 61966-2-1): encoded value -> linear; and its slope d linear / d encoded.
double srgb_to_linear(double v);
double srgb_slope(double v);
/// The inverse of srgb_to_linear.
double linear_to_srgb(double v);

/// "RGBE (8-bit mantissas, shared exponent)", "8-bit unsigned normalised", "16-bit unsigned normalised", "half", "float".
std::string name(PixelType p);
/// The pixel type a writer uses for storage precision `p`.
PixelType pixel_type(Precision p);
/// The pixel type of a file as read_table found it.
PixelType pixel_type(const ReadFacts& f);
/// Of two pixel types, the one that rounds more coarsely (unorm8, then unorm16, count as coarser than half).
PixelType coarser(PixelType a, PixelType b);
/// One unit in the last place of `p` at magnitude |v| (for unorm16: 1 / 65535, unorm8: 1 / 255), the most two
/// roundings of nearby values to `p` (half a unit each) can move them apart. rgbe: v is the
/// pixel's largest component M, and the unit is its mantissa step 2^(floor(log2 M) - 7), between
/// M / 256 and M / 128 (Radiance's encoder truncates, so one encoding errs by up to a unit).
double storage_unit(PixelType p, double v);

/// The comparison of one channel.
struct ChannelDiff {
  std::string name;
  double abs_tolerance = 0;  ///< the absolute tolerance applied (given, or the golden's estimate), or -1 if none
  bool rounding = false;     ///< defaulted: each value may also differ by rounding_allowance()
  double max_abs = 0, max_rel = 0, rms = 0;
  int64_t max_ulps = 0;
  size_t exceeding = 0;  ///< values outside every tolerance
  size_t worst = 0;      ///< texel of the largest excess over the tolerance (none exceeding: the largest difference)
  double golden_value = 0, new_value = 0;
};

struct TableDiff {
  std::string golden, candidate;          ///< the two files (or names)
  std::vector<std::string> mismatches;    ///< structural differences; values are not compared then
  std::vector<ChannelDiff> channels;
  std::vector<double> difference;         ///< |new - golden| per value (table layout), for heatmaps
  std::vector<bool> beyond;               ///< per value: outside every tolerance
  Table shape;                            ///< the golden table (axes, for coordinates and heatmaps)
  PixelType ulp_type = PixelType::float32;  ///< the coarser of the two tables' pixel types
  PixelType golden_pixels = PixelType::float32, candidate_pixels = PixelType::float32;
  bool tolerance_given = false;             ///< false: the golden file's estimate and rounding
  bool candidate_srgb = false;              ///< the candidate's values were sRGB-decoded (--srgb): its rounding follows the curve

  bool equal() const;
};

/// The table as its files hold it: each value rounded to the storage precision as the writers round.
Table as_stored(Table t);

/// Compares `candidate` with `golden`, whose real pixel types are given (the pixels of a file
/// read back may differ from what its `precision` attribute says).
TableDiff diff_tables(const Table& golden, const Table& candidate, const DiffTolerance& tol, PixelType golden_pixels,
                      PixelType candidate_pixels);
/// The same, with the pixel types of the two tables' storage (tables made in memory).
TableDiff diff_tables(const Table& golden, const Table& candidate, const DiffTolerance& tol);

/// The storage rounding a default tolerance allows at golden value g: two units in the last place
/// of the coarser of the two pixel types at |g| (each file rounds by half a unit, the candidate's
/// perhaps in the binade above). Nothing of the candidate but its pixel type counts.
double rounding_allowance(PixelType golden_pixels, PixelType candidate_pixels, double g);

/// The same, at golden value g in a texel whose largest |golden| component is `texel_max` (what
/// RGBE rounds relative to), with the candidate's rounding taken through the sRGB curve if it was
/// decoded (`candidate_srgb`: a step of the encoded value moves the linear one by the slope).
double rounding_allowance(PixelType golden_pixels, PixelType candidate_pixels, double g, double texel_max, bool candidate_srgb);

/// Two files, or two directories whose table files (.exr, .ktx2, .tiff, .hdr) are matched by name.
struct PathDiff {
  std::vector<TableDiff> tables;
  std::vector<std::string> one_sided;  ///< "only in DIR: NAME", each a failure

  bool equal() const;
};

/// Reads and compares; throws ReadError for an unreadable, truncated or invalid file, and for two
/// directories without a table file between them ("nothing to compare").
/// `mapping` applies to every new file (for directories: to every pair).
PathDiff diff_paths(const std::string& golden, const std::string& candidate, const DiffTolerance& tol,
                    const CandidateMapping& mapping = {});

/// The coordinates of texel `texel` as "NoV 0.5, roughness 0.25 (texel 64, 32)".
std::string texel_coordinates(const Table& t, size_t texel);

/// The report as text (one block per table) and as JSON.
std::string diff_text(const TableDiff& d);
nlohmann::json diff_json(const TableDiff& d);
std::string diff_text(const PathDiff& d);
nlohmann::json diff_json(const PathDiff& d);

/// A heatmap PNG of |difference| / tolerance through the preview path (colour-managed).
void write_diff_heatmap(const TableDiff& d, const std::string& path);

/// ULP distance between a and b in `p` (half or float), monotone across zero.
int64_t ulp_distance(double a, double b, Precision p);
/// The same in pixel type `p` (unorm16: steps of 1 / 65535, unorm8: of 1 / 255).
int64_t ulp_distance(double a, double b, PixelType p);

}  // namespace brdfbake
