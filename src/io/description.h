// SPDX-License-Identifier: MIT
// The self-description every output file carries (EXR attributes, later KTX2 key/values): what
// the table is, what each channel means, how each axis maps to its parameter, how it was made.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

using Description = std::vector<std::pair<std::string, std::string>>;

/// The channel names image files use for the table's channels in order: "Y" for one channel
/// (viewers show grey), R, G, B otherwise. Never "A", which viewers take for alpha.
std::vector<std::string> file_channel_names(int count);

/// Largest |stored - value| per channel after rounding to the table's storage precision.
std::vector<double> storage_error(const Table& t);

/// The stated total error per channel: the largest error estimate + |stored - value| over its
/// values, the integration's error and the storage rounding (a unorm quantum's half) together.
std::vector<double> error_bound(const Table& t);

/// Ordered "brdfbake:..." keys and values describing `t` as stored.
Description describe(const Table& t);

}  // namespace brdfbake
