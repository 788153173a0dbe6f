// SPDX-License-Identifier: MIT
#include "brdfbake/tables/job.h"

namespace brdfbake {

bool same_values(const Job& a, const Job& b) {
  const auto values_only = [](Job j) {
    static_cast<TableOutput&>(j) = TableOutput{"", j.precision, {}, 0, ""};  // the precision sets auto's tolerance
    return j;
  };
  return values_only(a) == values_only(b);
}

const TableOutput& output_of(const TableJob& job) {
  return std::visit([](const auto& j) -> const TableOutput& { return j; }, job);
}

const std::vector<int>& size_of(const TableJob& job) {
  if (const Job* j = std::get_if<Job>(&job)) return j->size;
  return std::get<CombinedJob>(job).channels.front().job.size;
}

Axis job_mu_axis(const Job& job) {
  Axis a = mu_axis(job.size[0], job.grid);
  a.min_x = job.min_mu;
  return a;
}

Axis job_roughness_axis(const Job& job, int size) {
  Axis a = roughness_axis(size, job.grid, job.roughness);
  if (job.compat_shipped) a.shift = 1;  // cmgen saturates the coordinate: the last row is r = 1
  return a;
}

Axis job_ior_axis(const Job& job, int size) {
  Axis a = job.ior;
  a.size = size;
  return a;
}

std::string name(Precision p) { return std::string(precision_names(p)); }

std::string extension(Format f) {
  switch (f) {
    case Format::exr: return ".exr";
    case Format::ktx2: return ".ktx2";
    case Format::header: return ".h";
    case Format::inc: return ".inc";
    case Format::png: return ".preview.png";
    case Format::png16: return ".png";
    case Format::glsl: return ".glsl";
    case Format::hlsl: return ".hlsl";
    case Format::tiff: return ".tiff";
    case Format::hdr: return ".hdr";
    case Format::sheet: return ".sheet.png";
  }
  return "";
}

}  // namespace brdfbake
