// SPDX-License-Identifier: MIT
#include "io/sheet.h"

#include "brdfbake/errors.h"

namespace brdfbake {

std::string sheet_png(const Table&, const PreviewOptions&) { throw UserError("the sheet format is not written yet"); }

void write_sheet(const Table& t, const std::string&, const PreviewOptions& o) { sheet_png(t, o); }

}  // namespace brdfbake
