// SPDX-License-Identifier: MIT
// Kind energy: the directional albedo E(mu, alpha) with F = 1 (Kulla & Conty 2017, "Revisiting
// Physically Based Shading at Imageworks"), the 1 - E of energy compensation.
#include "kinds/reflection_mc.h"

namespace brdfbake {

namespace {

const Channel albedo{"E", "directional albedo with F = 1: integral of f_ss(v, l) n.l dl"};

std::vector<std::string> channels(const Job&) { return {"E"}; }

Table bake(const Job& spec, const ProgressFn& progress) {
  Table t = make_table(spec.name, "energy",
                       {job_mu_axis(spec), job_roughness_axis(spec, spec.size[1])},
                       {albedo});
  reflection::fill_table<reflection::Albedo>(t, spec, progress);
  reflection::describe_method(t, spec);
  return t;
}

}  // namespace

extern const KindInfo energy_kind{
    .name = "energy",
    .monte_carlo = true,
    .auto_size = true,
    .engine_layout = true,
    .distributions = reflection::distributions,
    .channels = channels,
    .bake = bake,
    .model_attributes = reflection::model_attributes,
    .expected_error = dfg_expected_error(),
    .model_expected_error = reflection::model_expected_error,
};

}  // namespace brdfbake
