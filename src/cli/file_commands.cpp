// SPDX-License-Identifier: MIT
// `brdfbake inspect FILE` and `brdfbake preview FILE`: one table file read and shown.
#include <filesystem>
#include <iostream>

#include "io/inspect.h"
#include "brdfbake/io/reader.h"
#include "commands.h"

namespace brdfbake::cli {

int run_inspect(const InspectOptions& o) {
  ReadFacts facts;  // the format as read: a pipe (inspect /dev/stdin) cannot be read again
  const Table t = read_table(o.file, &facts);
  std::cout << (o.json ? inspect_json(t, o.file, facts) : inspect_text(t, o.file, facts));
  return 0;
}

int run_preview(const PreviewCommand& o) {
  const std::filesystem::path in(o.file);
  const std::string out = o.output.empty() ? (in.parent_path() / (in.stem().string() + ".preview.png")).string() : o.output;
  const std::string suffix = ".preview.png";
  if (out.size() < suffix.size() || out.compare(out.size() - suffix.size(), suffix.size(), suffix) != 0) {
    throw UsageError("-o " + out + ": a preview's name must end in .preview.png, so that it is never taken for data");
  }
  write_preview(read_table(o.file), out, o.preview);
  return 0;
}

void add_colour_options(CLI::App* cmd, PreviewOptions& p) {
  cmd->add_option("--ocio", p.config, "OpenColorIO config (default: $OCIO, else configs/ocio/config.ocio)")->type_name("FILE");
  cmd->add_option("--display", p.display, "OCIO display (default: the config's)");
  cmd->add_option("--view", p.view, "OCIO view (default: the display's)");
}

}  // namespace brdfbake::cli
