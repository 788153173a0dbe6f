// SPDX-License-Identifier: MIT
// Reading and writing images' bytes with OpenImageIO: memory in (Filesystem::IOMemReader), memory
// out (Filesystem::IOVecOutput); the module never opens a file (image_module/abi.h).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "image_module/parts.h"

namespace brdfbake::oiio {

namespace {

using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

/// The largest side and sample count the module itself accepts before asking the sink for room: a
/// hostile header (100000 x 100000) is refused here whatever the caller would allow.
constexpr int64_t max_side = 65536;
constexpr int64_t max_samples = int64_t(1) << 29;  // 2 GiB of floats
/// Subimages and mip levels counted beyond the first, at most (a count, not a read).
constexpr int max_counted = 64;

/// Key prefix of the facts the module adds to a file's attributes (never a file's own key: OIIO
/// reserves "oiio:", brdfbake's own keys are "brdfbake:").
constexpr char fact_prefix[] = "brdfbake-module:";

std::string sample_type_name(TypeDesc t) {
  switch (t.basetype) {
    case TypeDesc::UINT8: return "uint8";
    case TypeDesc::INT8: return "int8";
    case TypeDesc::UINT16: return "uint16";
    case TypeDesc::INT16: return "int16";
    case TypeDesc::UINT32: return "uint32";
    case TypeDesc::INT32: return "int32";
    case TypeDesc::HALF: return "half";
    case TypeDesc::FLOAT: return "float";
    case TypeDesc::DOUBLE: return "double";
    default: return t.c_str();
  }
}

/// How the file stores a sample: Radiance's shared-exponent RGBE whatever OIIO reports (float),
/// else the coarsest of the per-channel formats (TIFF may mix them), else the one format.
std::string stored_sample_type(const std::string& format, const ImageSpec& spec) {
  if (format == "hdr") return "rgbe";
  if (spec.channelformats.empty()) return sample_type_name(spec.format);
  TypeDesc coarsest = spec.channelformats.front();
  for (TypeDesc t : spec.channelformats) {
    if (t.size() < coarsest.size()) coarsest = t;
  }
  return sample_type_name(coarsest);
}

/// Whether a PNG has an sRGB chunk (before its image data): OIIO 2.4 reports oiio:ColorSpace
/// "sRGB" alike for an sRGB chunk, an iCCP chunk and no colour chunk at all (PNG's default), so
/// the chunk itself is looked for. A gAMA chunk alone is "Gamma2.2" or "linear" to OIIO: not sRGB.
bool png_srgb_chunk(const unsigned char* b, size_t size) {
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size < 8 || std::memcmp(b, signature, 8) != 0) return false;
  for (size_t at = 8; at + 8 <= size;) {
    const uint64_t length = uint64_t(b[at]) << 24 | uint64_t(b[at + 1]) << 16 | uint64_t(b[at + 2]) << 8 | b[at + 3];
    const unsigned char* type = b + at + 4;
    if (std::memcmp(type, "sRGB", 4) == 0) return true;
    if (std::memcmp(type, "IDAT", 4) == 0) return false;
    at += 12 + length;  // length, type, data, CRC (size_t: no overflow from a 32-bit length)
  }
  return false;
}

/// Whether the file says it holds sRGB-encoded values: a PNG's sRGB chunk; for other formats
/// OIIO's oiio:ColorSpace (TIFF and HDR say nothing unless the file does).
bool tagged_srgb(const std::string& format, const ImageSpec& spec, const void* bytes, size_t size) {
  if (format == "png") return png_srgb_chunk(static_cast<const unsigned char*>(bytes), size);
  std::string cs = spec.get_string_attribute("oiio:ColorSpace");
  std::transform(cs.begin(), cs.end(), cs.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return cs == "srgb" || cs == "srgb_texture" || cs == "srgb_rec709_scene";
}

void copy_text(char* to, size_t size, const std::string& from) {
  const size_t n = std::min(from.size(), size - 1);
  std::memcpy(to, from.data(), n);
  to[n] = '\0';
}

/// How many subimages (or mip levels of subimage 0, `mip` true) the file has, up to max_counted.
int count_levels(ImageInput& in, bool mip) {
  int n = 1;
  while (n < max_counted && (mip ? in.seek_subimage(0, n) : in.seek_subimage(n, 0))) ++n;
  in.seek_subimage(0, 0);
  return n;
}

void send_attributes(const ImageSpec& spec, const brdfbake_image_sink* sink) {
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    const std::string key = p.name().string();
    if (key == "oiio:ioproxy") continue;
    const std::string value = p.type() == OIIO::TypeString ? p.get_string() : spec.metadata_val(p);
    sink->attribute(sink->context, key.c_str(), value.c_str());
  }
}

/// The OIIO error of `in` (or the global one), one line, "" if none.
std::string oiio_error(ImageInput* in) {
  std::string e = in ? in->geterror() : OIIO::geterror();
  if (e.empty()) e = OIIO::geterror();
  std::replace(e.begin(), e.end(), '\n', ' ');
  while (!e.empty() && e.back() == ' ') e.pop_back();
  return e;
}

/// libpng (under OIIO's PNG reader) prints its complaints to stderr itself ("libpng error: ..."),
/// while brdfbake reports each problem in one line of its own: stderr points at /dev/null while a
/// file is decoded. One decode at a time, since the descriptor is the process's.
class QuietStderr {
 public:
  QuietStderr() : lock_(mutex()) {
    std::fflush(stderr);
    saved_ = dup(2);
    const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) dup2(null, 2);
    if (null >= 0) close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) dup2(saved_, 2), close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  int saved_ = -1;
};

/// The reader of `format` (a format name or an extension) opened on `proxy`, or null: only
/// readers that read from memory ("ioproxy") are tried, so no file is ever opened by name.
std::unique_ptr<ImageInput> open_with(const std::string& format, const std::string& name, const ImageSpec& config,
                                      OIIO::Filesystem::IOMemReader& proxy, std::string& error) {
  std::unique_ptr<ImageInput> in = ImageInput::create(format, false, &config);
  if (!in || !in->supports("ioproxy")) {
    OIIO::geterror();  // create()'s message, if any: not this file's problem
    return nullptr;
  }
  proxy.seek(0);
  ImageSpec spec;
  if (!in->set_ioproxy(&proxy) || !in->open(name, spec, config)) {
    if (error.empty()) error = in->geterror();
    return nullptr;
  }
  return in;
}

/// The reader the name's extension chooses, else the first that opens the content: the formats
/// brdfbake users meet first (Targa, which has no signature, last), then any other OIIO knows.
std::unique_ptr<ImageInput> open_memory(const std::string& name, const ImageSpec& config, OIIO::Filesystem::IOMemReader& proxy,
                                        std::string& error) {
  const size_t dot = name.find_last_of('.'), slash = name.find_last_of('/');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  std::string extension = has_extension ? name.substr(dot + 1) : "";
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!extension.empty()) {
    if (auto in = open_with(extension, name, config, proxy, error)) return in;
  }
  const auto map = OIIO::get_extension_map();
  std::vector<std::string> formats{"png", "openexr", "tiff", "hdr", "dds", "jpeg", "bmp"};
  for (const auto& [format, extensions] : map) {
    if (format != "targa" && std::find(formats.begin(), formats.end(), format) == formats.end()) formats.push_back(format);
  }
  formats.push_back("targa");
  for (const std::string& f : formats) {
    const auto it = map.find(f);  // the extension's own reader has been tried
    if (it != map.end() && std::find(it->second.begin(), it->second.end(), extension) != it->second.end()) continue;
    std::string ignored;  // another reader's complaint says nothing about the file
    if (auto in = open_with(f, name, config, proxy, ignored)) return in;
  }
  return nullptr;
}

}  // namespace

int decode(const void* bytes, size_t size, const char* name, const brdfbake_image_sink* sink, char* error, size_t error_size) {
  OIIO::Filesystem::IOMemReader proxy(bytes, size);
  ImageSpec config;
  // Data, not pictures: alpha stays as stored (OIIO would otherwise multiply colour by it).
  config.attribute("oiio:UnassociatedAlpha", 1);
  const QuietStderr quiet;
  std::string why;
  std::unique_ptr<ImageInput> in = open_memory(name ? name : "", config, proxy, why);
  if (!in) {
    std::replace(why.begin(), why.end(), '\n', ' ');
    return fail("not an image OpenImageIO reads" + (why.empty() ? std::string() : " (" + why + ")"), error, error_size);
  }
  const ImageSpec& spec = in->spec();
  const std::string format = in->format_name();
  const int64_t w = spec.width, h = spec.height, d = spec.depth, n = spec.nchannels;
  if (w < 1 || h < 1 || d < 1 || n < 1 || w > max_side || h > max_side || d > max_side || n > 64 ||
      w * h * d * n > max_samples) {
    return fail("its header states " + std::to_string(w) + " x " + std::to_string(h) + (d > 1 ? " x " + std::to_string(d) : "") +
                    " pixels of " + std::to_string(n) + " channels, more than brdfbake reads",
                error, error_size);
  }
  brdfbake_image_info info{};
  info.width = spec.width, info.height = spec.height, info.depth = spec.depth, info.channels = spec.nchannels;
  copy_text(info.format, sizeof info.format, format);
  copy_text(info.sample_type, sizeof info.sample_type, stored_sample_type(format, spec));
  info.srgb = tagged_srgb(format, spec, bytes, size) ? 1 : 0;
  for (int c = 0; c < spec.nchannels; ++c) sink->channel_name(sink->context, c, spec.channel_name(c).c_str());
  send_attributes(spec, sink);
  const int subimages = count_levels(*in, false), mips = count_levels(*in, true);
  if (subimages > 1) sink->attribute(sink->context, (std::string(fact_prefix) + "subimages").c_str(), std::to_string(subimages).c_str());
  if (mips > 1) sink->attribute(sink->context, (std::string(fact_prefix) + "miplevels").c_str(), std::to_string(mips).c_str());
  float* pixels = sink->pixels(sink->context, &info);
  if (!pixels) return fail("its size was refused", error, error_size);
  // Float: OIIO maps uint8 / uint16 to [0, 1] (v / 255, v / 65535) and decodes RGBE.
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeFloat, pixels)) {
    return fail("its pixels cannot be read (" + oiio_error(in.get()) + ")", error, error_size);
  }
  return 0;
}

namespace {

TypeDesc sample_type_of(const std::string& s) {
  if (s == "uint8") return OIIO::TypeUInt8;
  if (s == "uint16") return OIIO::TypeUInt16;
  if (s == "half") return OIIO::TypeHalf;
  return OIIO::TypeFloat;
}

}  // namespace

int encode(const brdfbake_image_request* r, const brdfbake_byte_sink* out, char* error, size_t error_size) {
  const std::string format = r->format ? r->format : "";
  if (format != "png" && format != "tiff" && format != "hdr") return fail("cannot encode format '" + format + "'", error, error_size);
  const std::string name = "table." + format;  // chooses the writer; nothing is opened by that name
  std::unique_ptr<ImageOutput> writer = ImageOutput::create(name);
  if (!writer) return fail("OpenImageIO has no " + format + " writer (" + OIIO::geterror() + ")", error, error_size);
  if (!writer->supports("ioproxy")) return fail("OpenImageIO's " + format + " writer cannot write to memory", error, error_size);
  ImageSpec spec(r->width, r->height, r->channels, format == "hdr" ? OIIO::TypeFloat : sample_type_of(r->sample_type));
  // Data, not pictures: no alpha association; no "Software" tag (OIIO adds none) and a fixed
  // "DateTime" (the same bytes every time).
  spec.alpha_channel = -1;
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (r->srgb) spec.attribute("oiio:ColorSpace", "sRGB");
  if (format == "tiff") {
    spec.attribute("compression", "zip");
    spec.attribute("tiff:half", 1);  // 16-bit floats as asked (OIIO 2.4 writes half as float otherwise)
    // OIIO's TIFF writer stamps the time of writing unless DateTime is given: a fixed one, the
    // epoch, which no reader takes for a real time, keeps the bytes the same on every run.
    spec.attribute("DateTime", "1970:01:01 00:00:00");
  }
  if (format == "png") spec.attribute("png:compressionLevel", 9);
  for (int i = 0; i < r->attribute_count; ++i) spec.attribute(r->keys[i], r->values[i]);
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  writer->set_ioproxy(&proxy);
  if (!writer->open(name, spec) || !writer->write_image(OIIO::TypeFloat, r->pixels) || !writer->close()) {
    std::string e = writer->geterror();
    std::replace(e.begin(), e.end(), '\n', ' ');
    return fail("OpenImageIO cannot encode it as " + format + " (" + e + ")", error, error_size);
  }
  out->write(out->context, bytes.data(), bytes.size());
  return 0;
}

}  // namespace brdfbake::oiio
