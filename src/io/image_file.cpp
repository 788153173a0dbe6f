// SPDX-License-Identifier: MIT
#include "io/image_file.h"

#include "brdfbake/errors.h"

namespace brdfbake {

void write_image_file(const Table&, Format, const std::string& path) { throw UserError(path + ": TIFF/HDR output is not written yet"); }

TableDiff check_image_file(const Table&, Format, const std::string& path, const DiffTolerance&) {
  throw UserError(path + ": TIFF/HDR check is not written yet");
}

}  // namespace brdfbake
