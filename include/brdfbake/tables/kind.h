// SPDX-License-Identifier: MIT
// What a table kind is: everything brdfbake knows about one kind, declared once, in the kind's
// own file under src/kinds/, and listed once, in src/kinds/registry.cpp.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brdfbake/integrate/level.h"
#include "brdfbake/integrate/parallel.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

class KeySource;  // tables/keys.h: a recipe entry's keys, as a kind's option reader sees them

using Attributes = std::vector<std::pair<std::string, std::string>>;

/// The defaults of a KindInfo: no keys of its own, every value at most 1, no model to state.
inline void no_options(KeySource&, Job&) {}
inline double at_most_one(const Job&, const std::string&) { return 1.0; }
inline Attributes no_model_attributes(const Job&) { return {}; }

struct KindInfo {
  std::string_view name;
  int dimensions = 2;  ///< of its size key: 1, 2 or 3
  /// What its axes are: the channels of a combined table must agree.
  std::string_view axes_text = "a 2-D table over (NoV, roughness)";
  bool monte_carlo = false;  ///< method = "mc" is offered
  bool auto_size = false;    ///< size = "auto" is offered
  /// transpose, min_mu and compat_shipped apply (a table over mu and roughness).
  bool engine_layout = false;
  /// The NDFs it takes, the default first.
  std::span<const Distribution> distributions;
  /// Reads the kind's own keys into `job` (its model options and the IOR axis).
  void (*read_options)(KeySource& keys, Job& job) = no_options;
  /// Its channels in their order.
  std::vector<std::string> (*channels)(const Job& job);
  /// Bakes the table (method quadrature or mc; auto is bake/'s). Axes through job_mu_axis() etc.
  Table (*bake)(const Job& job, const ProgressFn& progress);
  /// The largest value channel `channel` may hold (its quantity's bound; INFINITY for none).
  double (*upper_bound)(const Job& job, const std::string& channel) = at_most_one;
  /// The model first in the file's self-description: distribution, masking, its own options.
  Attributes (*model_attributes)(const Job& job) = no_model_attributes;
  /// The max error estimate its quadrature reaches at each level on its default tables: where
  /// method = "auto" starts climbing, and (at the finest) the smallest tolerance it accepts.
  PerLevel<double> expected_error;
  /// The ladder of a job whose model has its own (Beckmann's reflection tables), or nullptr:
  /// expected_error.
  const PerLevel<double>* (*model_expected_error)(const Job& job) = nullptr;
  /// Its Monte Carlo integrand covers the back-facing normals too (g1's Lambda): the samplers of
  /// visible normals cannot serve it, and NDF sampling is the default.
  bool mc_needs_back_facing_normals = false;
};

/// Every kind, in the registry's order (src/kinds/registry.cpp).
std::span<const KindInfo* const> kinds();
/// The kind spelled `name`, or nullptr.
const KindInfo* find_kind(std::string_view name);
/// The kind spelled `name`; std::invalid_argument if there is none.
const KindInfo& kind_named(std::string_view name);
/// The kinds' names in the registry's order: all, or those for which `taking` holds.
std::vector<std::string> kind_names(const std::function<bool(const KindInfo&)>& taking = {});

}  // namespace brdfbake
