// SPDX-License-Identifier: MIT
// The keys of a single-kind recipe entry that are not its kind's own: name, kind, size (or size =
// "auto"), the model's NDF and masking, the axes, storage and formats, the engine layout and the
// method. A kind's own keys are read by its option reader (src/kinds/); the keys it reads are
// learnt by running it, so that no list of them exists outside the kind's file.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "brdfbake/tables/job.h"
#include "recipe/keys.h"

namespace brdfbake {

using KeySet = std::set<std::string, std::less<>>;

/// Every key some single-kind entry may have: the common ones and every kind's own.
const KeySet& known_keys();
/// The keys of a multi-channel table that set its shared axes and storage: table-level only.
const KeySet& shared_keys();

/// Reads a single-kind entry (its keys, then the kind's, then refuses the keys nobody read,
/// naming the kinds that do read them). `name_the_entry`: messages then say "table 'NAME'".
/// The recipe entry (provenance) is the caller's.
Job read_job(KeyReader& keys, bool name_the_entry);

/// formats = [...]: each of exr, ktx2, header, inc, png, png16 at most once; default exr.
std::vector<Format> read_formats(KeyReader& keys);
/// ktx2_format: the Vulkan format of the KTX2 file; it must hold `channels`, agree with a
/// precision key and come with "ktx2" in formats. Sets the precision (auto_precision off).
void read_ktx2_format(KeyReader& keys, TableOutput& out, bool& auto_precision, int channels);
/// ktx2_1d = "1d" | "2d": a 1-D table's KTX2 as a 1-D texture or an N x 1 2-D one; only for
/// 1-D tables (`dimensions`) with "ktx2" in formats.
void read_ktx2_1d(KeyReader& keys, TableOutput& out, int dimensions);
/// Refuses unorm `precision` (set by the precision or ktx2_format key) if any of `channels` of
/// job's kind may exceed 1 (KindInfo::upper_bound): a unorm texel would clip it.
void refuse_unbounded_unorm(KeyReader& keys, Precision precision, const Job& job, const std::vector<std::string>& channels);

/// Refuses formats tiff and hdr for a table they cannot hold, before baking: a 3-D one (either),
/// more than 3 `channels` (hdr: RGB). Negative values, known only after baking, the writer refuses.
void refuse_unstorable_images(KeyReader& keys, const std::vector<Format>& formats, int dimensions, int channels);

}  // namespace brdfbake
