// SPDX-License-Identifier: MIT
#include "brdfbake/io/writer.h"

#include <filesystem>

#include "platform/cancel.h"
#include "platform/atomic_file.h"
#include "io/c_header.h"
#include "io/data_png.h"
#include "io/exr.h"
#include "io/image_file.h"
#include "io/ktx2.h"
#include "io/shader_code.h"
#include "io/sheet.h"
#include "brdfbake/io/preview.h"

namespace brdfbake {

std::string output_path(const TableOutput& spec, Format f, const std::string& dir) {
  return (std::filesystem::path(dir) / (spec.name + extension(f))).string();
}

std::vector<std::string> write_table(const Table& t, const TableOutput& spec, const std::string& dir,
                                     const PreviewOptions& preview) {
  ensure_directory(dir);
  return write_table_into(t, spec, dir, preview);
}

std::vector<std::string> write_table_into(const Table& t, const TableOutput& spec, const std::string& dir,
                                          const PreviewOptions& preview) {
  std::vector<std::string> written;
  for (Format f : spec.formats) {
    throw_if_stopped();  // SIGINT/SIGTERM: stop between files, never inside one
    const std::string path = output_path(spec, f, dir);
    switch (f) {
      case Format::exr: write_exr(t, path); break;
      case Format::ktx2: write_ktx2(t, path); break;
      case Format::header: write_text_file(path, c_header(t)); break;
      case Format::inc: write_text_file(path, c_include(t)); break;
      case Format::png: write_preview(t, path, preview); break;
      case Format::png16: write_data_png(t, path); break;
      case Format::glsl: write_text_file(path, shader_code(t, ShaderDialect::glsl)); break;
      case Format::hlsl: write_text_file(path, shader_code(t, ShaderDialect::hlsl)); break;
      case Format::tiff:
      case Format::hdr: write_image_file(t, f, path); break;
      case Format::sheet: write_sheet(t, path, preview); break;
    }
    written.push_back(path);
  }
  return written;
}

}  // namespace brdfbake
