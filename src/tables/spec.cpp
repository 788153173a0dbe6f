// SPDX-License-Identifier: MIT
#include "brdfbake/tables/spec.h"

#include "brdfbake/tables/ladder.h"

namespace brdfbake {

int TableSpec::level() const { return quadrature_level >= 0 ? quadrature_level : production_level(); }

Axis spec_mu_axis(const TableSpec& spec) {
  Axis a = mu_axis(spec.size[0], spec.grid);
  a.min_x = spec.min_mu;
  return a;
}

Axis spec_roughness_axis(const TableSpec& spec) {
  Axis a = roughness_axis(spec.size[1], spec.grid, spec.roughness);
  if (spec.compat_shipped) a.shift = 1;  // cmgen saturates the coordinate: the last row is r = 1
  return a;
}


std::string name(TableKind k) {
  switch (k) {
    case TableKind::dfg: return "dfg";
    case TableKind::energy: return "energy";
    case TableKind::eavg: return "eavg";
    case TableKind::g1: return "g1";
    case TableKind::sheen: return "sheen";
    case TableKind::diffuse: return "diffuse";
    case TableKind::favg: return "favg";
    case TableKind::glass: return "glass";
    case TableKind::glass_eavg: return "glass_eavg";
  }
  return "?";
}

std::string name(SheenVisibility v) {
  switch (v) {
    case SheenVisibility::gltf_fit: return "gltf-fit";
    case SheenVisibility::smith: return "smith";
    case SheenVisibility::ashikhmin: return "ashikhmin";
  }
  return "?";
}

std::string name(FresnelModel f) { return f == FresnelModel::dielectric ? "dielectric" : "schlick"; }

std::string name(TransmissionMasking m) {
  switch (m) {
    case TransmissionMasking::height_correlated: return "height-correlated";
    case TransmissionMasking::separable: return "separable";
    case TransmissionMasking::pbrt_cycles: return "pbrt-cycles";
  }
  return "?";
}

std::vector<std::string> transmission_masking_names() {
  return {name(TransmissionMasking::height_correlated), name(TransmissionMasking::separable),
          name(TransmissionMasking::pbrt_cycles)};
}

std::string name(GlassSide s) { return s == GlassSide::enter ? "enter" : "leave"; }

std::string name(DfgLayout l) { return l == DfgLayout::scale_bias ? "scale-bias" : "filament"; }

std::string name(Precision p) { return p == Precision::half ? "half" : "float"; }

std::string name(Format f) {
  switch (f) {
    case Format::exr: return "exr";
    case Format::ktx2: return "ktx2";
    case Format::header: return "header";
    case Format::inc: return "inc";
    case Format::png: return "png";
    case Format::png16: return "png16";
  }
  return "?";
}

std::string name(Method m) {
  switch (m) {
    case Method::automatic: return "auto";
    case Method::quadrature: return "quadrature";
    case Method::mc: return "mc";
  }
  return "?";
}

std::string extension(Format f) {
  switch (f) {
    case Format::exr: return ".exr";
    case Format::ktx2: return ".ktx2";
    case Format::header: return ".h";
    case Format::inc: return ".inc";
    case Format::png: return ".preview.png";
    case Format::png16: return ".png";
  }
  return "";
}

}  // namespace brdfbake
