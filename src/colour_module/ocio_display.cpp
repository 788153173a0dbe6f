// SPDX-License-Identifier: MIT
// libbrdfbake_ocio.so: scene-linear to an OpenColorIO display and view (colour_module/abi.h).
//
// Tag: an sRGB chunk when the display is sRGB (its name says so and the view is not data);
// otherwise none, and the colour text says why.
#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "colour_module/abi.h"

namespace OCIO = OCIO_NAMESPACE;

struct brdfbake_colour_conversion {
  OCIO::ConstCPUProcessorRcPtr cpu;
};

namespace {

/// The config lacks what is asked for.
struct Problem : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

/// "a, b, c" from count names got by index.
std::string joined(int count, const std::function<const char*(int)>& name_at) {
  std::string s;
  for (int i = 0; i < count; ++i) s += (i ? ", " : "") + std::string(name_at(i));
  return s;
}

std::string choose_display(const OCIO::Config& config, const std::string& asked) {
  if (asked.empty()) return config.getDefaultDisplay();
  if (config.getDisplayAllByName(asked.c_str()) < 0) {
    throw Problem("no display '" + asked + "' (displays: " +
                  joined(config.getNumDisplaysAll(), [&](int i) { return config.getDisplayAll(i); }) + ")");
  }
  return asked;
}

std::string choose_view(const OCIO::Config& config, const std::string& display, const std::string& asked) {
  if (asked.empty()) return config.getDefaultView(display.c_str());
  // A display's views are its own and the shared ones it lists, active or not.
  std::vector<std::string> views;
  for (OCIO::ViewType type : {OCIO::VIEW_DISPLAY_DEFINED, OCIO::VIEW_SHARED}) {
    for (int i = 0; i < config.getNumViews(type, display.c_str()); ++i) {
      views.push_back(config.getView(type, display.c_str(), i));
    }
  }
  if (std::find(views.begin(), views.end(), asked) == views.end()) {
    throw Problem("no view '" + asked + "' for display '" + display + "' (views: " +
                  joined(static_cast<int>(views.size()), [&](int i) { return views[i].c_str(); }) + ")");
  }
  return asked;
}

/// Why the PNG is not tagged sRGB, or "" if it is. OCIO 2.1 configs say nothing of a display's
/// encoding but its name, and a data view writes the values unencoded whatever the display.
std::string untagged_reason(const OCIO::Config& config, const std::string& display, const std::string& view) {
  const OCIO::ConstColorSpaceRcPtr space =
      config.getColorSpace(config.getDisplayViewColorSpaceName(display.c_str(), view.c_str()));
  if (space && space->isData()) return "view '" + view + "' is data, not an sRGB encoding";
  std::string lower = display;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("srgb") == std::string::npos ? "display '" + display + "' is not sRGB" : "";
}

/// The conversion and what it is, for a config read from `file`.
OCIO::ConstCPUProcessorRcPtr conversion_in(const OCIO::Config& config, const std::string& file, const char* asked_display,
                                           const char* asked_view, brdfbake_colour_info& info) {
  if (!config.hasRole(OCIO::ROLE_SCENE_LINEAR)) throw Problem("no scene_linear role");
  const std::string display = choose_display(config, asked_display);
  const std::string view = choose_view(config, display, asked_view);
  // Lossless: no fast approximations of pow, so the pixels follow the display's curve to 8 bits.
  OCIO::ConstCPUProcessorRcPtr cpu =
      config.getProcessor(OCIO::ROLE_SCENE_LINEAR, display.c_str(), view.c_str(), OCIO::TRANSFORM_DIR_FORWARD)
          ->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_LOSSLESS);
  const std::string reason = untagged_reason(config, display, view);
  info.srgb = reason.empty();
  // The file name, not its path, so that the bytes do not depend on where the config lives.
  const std::string colour =
      (*config.getName() ? "OpenColorIO config '" + std::string(config.getName()) + "'" : "unnamed OpenColorIO config") + " (" +
      std::filesystem::path(file).filename().string() + "): scene_linear to display '" + display + "', view '" + view +
      "'; " + (info.srgb ? "tagged sRGB" : "untagged: " + reason);
  std::snprintf(info.colour, sizeof info.colour, "%s", colour.c_str());
  return cpu;
}

int fail(int kind, int* problem, const std::string& message, char* error, size_t error_size) {
  *problem = kind;
  if (error && error_size) std::snprintf(error, error_size, "%s", message.c_str());
  return 1;
}

int open_conversion(const char* file, const char* display, const char* view, brdfbake_colour_conversion** out,
         brdfbake_colour_info* info, int* problem, char* error, size_t error_size) {
  try {
    const OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(file);
    *out = new brdfbake_colour_conversion{conversion_in(*config, file, display, view, *info)};
    return 0;
  } catch (const Problem& e) {
    return fail(BRDFBAKE_COLOUR_UNUSABLE, problem, e.what(), error, error_size);
  } catch (const std::exception& e) {  // OCIO::Exception, or what the standard library throws
    return fail(BRDFBAKE_COLOUR_UNREADABLE, problem, first_line(e.what()), error, error_size);
  }
}

void apply_conversion(const brdfbake_colour_conversion* conversion, float* rgb, int width, int height) {
  OCIO::PackedImageDesc pixels(rgb, width, height, 3);
  conversion->cpu->apply(pixels);
}

void close_conversion(brdfbake_colour_conversion* conversion) { delete conversion; }

}  // namespace

extern "C" __attribute__((visibility("default"))) const brdfbake_colour_module* brdfbake_colour_module_v1(void) {
  static const brdfbake_colour_module table = {BRDFBAKE_COLOUR_MODULE_ABI, "OpenColorIO " OCIO_VERSION, open_conversion, apply_conversion,
                                                close_conversion};
  return &table;
}
