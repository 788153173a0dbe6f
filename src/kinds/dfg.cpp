// SPDX-License-Identifier: MIT
// Kind dfg: the split-sum scale A and bias B (Karis 2013, "Real Shading in Unreal Engine 4"), or
// Filament's multiscatter layout (B, E) (Lagarde & de Rousiers 2014; Filament's cmgen).
#include "tables/keys.h"
#include "kinds/reflection_mc.h"

namespace brdfbake {

namespace {

void read_options(KeySource& keys, Job& job) { job.layout = keys.choice("layout", dfg_layout_names, DfgLayout::scale_bias); }

std::vector<std::string> channels(const Job& job) {
  if (job.layout == DfgLayout::filament) return {"B", "E"};
  return {"A", "B"};
}

Table bake(const Job& spec, const ProgressFn& progress) {
  const Channel A{"A", "split-sum scale: integral of (1 - (1 - v.h)^5) f_ss(v, l) n.l dl"};
  const Channel B{"B", "split-sum bias: integral of (1 - v.h)^5 f_ss(v, l) n.l dl"};
  const Channel E{"E", "directional albedo with F = 1: integral of f_ss(v, l) n.l dl = A + B"};
  const bool filament = spec.layout == DfgLayout::filament;
  Table t = make_table(spec.name, "dfg", {job_mu_axis(spec), job_roughness_axis(spec, spec.size[1])},
                       filament ? std::vector{B, E} : std::vector{A, B});
  if (filament) {
    reflection::fill_table<reflection::BiasAlbedo>(t, spec, progress);
  } else {
    reflection::fill_table<reflection::ScaleBias>(t, spec, progress);
  }
  reflection::describe_method(t, spec);
  return t;
}

Attributes model_attributes(const Job& job) {
  Attributes a = reflection::model_attributes(job);
  a.push_back({"layout", name(job.layout)});
  return a;
}

}  // namespace

extern const KindInfo dfg_kind{
    .name = "dfg",
    .monte_carlo = true,
    .auto_size = true,
    .engine_layout = true,
    .distributions = reflection::distributions,
    .read_options = read_options,
    .channels = channels,
    .bake = bake,
    .model_attributes = model_attributes,
    .expected_error = dfg_expected_error(),
    .model_expected_error = reflection::model_expected_error,
};

}  // namespace brdfbake
