// SPDX-License-Identifier: MIT
#include "io/exr.h"

#include <Imath/half.h>
#include <OpenEXR/openexr.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include "platform/atomic_file.h"
#include "io/description.h"
#include "brdfbake/io/reader.h"

namespace brdfbake {

namespace {

/// What an OpenEXRCore context reads from or writes to: the file's bytes in memory, and the last
/// error the library reported (through a callback, instead of its default print to stderr).
///
/// Writing: OpenEXRCore writes the header, the chunks and, at exr_finish, the offset table back
/// before them (pwrite semantics); write_exr hands the bytes to the AtomicFile's descriptor in one
/// write, and OpenEXR never opens the temporary by name, which a link could redirect.
/// Reading: read_table has read the file once, whatever it was (a pipe cannot be opened again).
struct CoreStream {
  std::vector<char> written;
  const std::string* read = nullptr;
  std::string error;

  static CoreStream& of(exr_const_context_t ctxt) {
    void* self = nullptr;
    exr_get_user_data(ctxt, &self);
    return *static_cast<CoreStream*>(self);
  }
  static void keep_error(exr_const_context_t ctxt, exr_result_t code, const char* text) {
    if (ctxt) of(ctxt).error = text ? text : exr_get_default_error_message(code);
  }
  static int64_t write(exr_const_context_t, void* self, const void* buffer, uint64_t size, uint64_t offset,
                       exr_stream_error_func_ptr_t) {
    std::vector<char>& b = static_cast<CoreStream*>(self)->written;
    if (b.size() < offset + size) b.resize(offset + size);
    std::memcpy(b.data() + offset, buffer, size);
    return static_cast<int64_t>(size);
  }
  static int64_t read_at(exr_const_context_t, void* self, void* buffer, uint64_t size, uint64_t offset,
                         exr_stream_error_func_ptr_t) {
    const std::string& b = *static_cast<CoreStream*>(self)->read;
    if (offset >= b.size()) return 0;
    const uint64_t n = std::min<uint64_t>(size, b.size() - offset);
    std::memcpy(buffer, b.data() + offset, n);
    return static_cast<int64_t>(n);
  }
  static int64_t size(exr_const_context_t, void* self) { return static_cast<int64_t>(static_cast<CoreStream*>(self)->read->size()); }

  exr_context_initializer_t initializer() {
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.user_data = this;
    init.error_handler_fn = keep_error;
    init.write_fn = write;
    if (read) init.read_fn = read_at, init.size_fn = size;
    return init;
  }
};

/// An OpenEXRCore decoding or encoding pipeline, destroyed when it goes out of scope: a chunk that
/// fails midway (a hostile file) must not leak the buffers the pipeline holds (found by the EXR
/// fuzzer). `p` starts value-initialised, all zero, as OpenEXRCore's *_PIPELINE_INITIALIZER
/// (whose `{0}` C++ warns about).
template <class Pipeline, exr_result_t (*destroy)(exr_const_context_t, Pipeline*)>
struct CorePipeline {
  exr_const_context_t ctxt;
  Pipeline p;
  ~CorePipeline() { destroy(ctxt, &p); }
};

/// An OpenEXRCore context, finished when it goes out of scope (finish() reports the result: a
/// written file's offset table is written then).
struct CoreContext {
  exr_context_t ctxt = nullptr;
  CoreContext() = default;
  CoreContext(const CoreContext&) = delete;
  CoreContext& operator=(const CoreContext&) = delete;
  ~CoreContext() {
    if (ctxt) exr_finish(&ctxt);
  }
  exr_result_t finish() { return exr_finish(&ctxt); }
};

}  // namespace

namespace {

/// EXR has no unsigned normalised pixel type: unorm16 and unorm8 tables are stored as FLOAT
/// holding the quantised values k / (2^bits - 1), the values the KTX2 and the data PNG hold (a
/// float recovers k exactly, so the files agree bit for bit after rounding), and the file says so.
/// Refusing instead would take EXR from the engines' presets (ue4: EXR and KTX2); HALF would
/// round the quantised values again.
std::string unorm_note(const Table& t) {
  if (!is_unorm(t.storage)) return "";
  const std::string scale = format_number(unorm_scale(t.storage));
  return "FLOAT pixels holding the " + name(t.storage) + " values k / " + scale + " exactly as the KTX2 and data PNG store them " +
         "(EXR has no unsigned normalised type; k = round(" + scale + " v))";
}

}  // namespace

namespace {

/// Throws OutputError for a failed OpenEXRCore call while writing `path`.
void check_written(exr_result_t result, const CoreStream& stream, const std::string& path) {
  if (result == EXR_ERR_SUCCESS) return;
  throw OutputError(one_line("cannot write " + path + ": " +
                             (stream.error.empty() ? std::string(exr_get_default_error_message(result)) : stream.error)));
}

/// The table's values as its channels store them, interleaved as in the table: half (rounded to
/// nearest even) or float, unorm values quantised (unorm_note).
std::vector<uint8_t> stored_pixels(const Table& t) {
  const bool is_half = t.storage == Precision::half;
  std::vector<uint8_t> bytes(t.values.size() * (is_half ? sizeof(uint16_t) : sizeof(float)));
  for (size_t i = 0; i < t.values.size(); ++i) {
    const double v = t.values[i];
    if (is_half) {
      const uint16_t bits = half(static_cast<float>(v)).bits();
      std::memcpy(&bytes[i * sizeof bits], &bits, sizeof bits);
    } else {
      const float f = static_cast<float>(stored_value(v, is_unorm(t.storage) ? t.storage : Precision::float32));
      std::memcpy(&bytes[i * sizeof f], &f, sizeof f);
    }
  }
  return bytes;
}

/// Encodes every scanline chunk of the part from `pixels` (interleaved, `n` channels).
void write_chunks(exr_context_t ctxt, const std::vector<uint8_t>& pixels, const std::vector<std::string>& names, int w, int h,
                  int element, const CoreStream& stream, const std::string& path) {
  const auto check = [&](exr_result_t r) { check_written(r, stream, path); };
  const int n = static_cast<int>(names.size());
  int32_t lines = 0;
  check(exr_get_scanlines_per_chunk(ctxt, 0, &lines));
  CorePipeline<exr_encode_pipeline_t, exr_encoding_destroy> owned{ctxt, {}};
  exr_encode_pipeline_t& encoder = owned.p;
  for (int y = 0; y < h; y += lines) {
    exr_chunk_info_t chunk;
    check(exr_write_scanline_chunk_info(ctxt, 0, y, &chunk));
    check(y == 0 ? exr_encoding_initialize(ctxt, 0, &chunk, &encoder) : exr_encoding_update(ctxt, 0, &chunk, &encoder));
    for (int c = 0; c < encoder.channel_count; ++c) {  // the file's (sorted) channel order
      exr_coding_channel_info_t& ch = encoder.channels[c];
      const int column = static_cast<int>(std::find(names.begin(), names.end(), ch.channel_name) - names.begin());
      ch.encode_from_ptr = pixels.data() + (static_cast<size_t>(y) * w * n + column) * element;
      ch.user_pixel_stride = element * n;
      ch.user_line_stride = element * n * w;
      ch.user_data_type = ch.data_type;
      ch.user_bytes_per_element = static_cast<int16_t>(element);
    }
    if (y == 0) check(exr_encoding_choose_default_routines(ctxt, 0, &encoder));
    check(exr_encoding_run(ctxt, 0, &encoder));
  }
}

}  // namespace

// A 3-D table is stored as its z slices one below the other (slice 0 at the top): an image of
// width x (height * depth) pixels; brdfbake:axis.z says so and the reader splits it again.
// Written with OpenEXRCore, the OpenEXR library's C core: a process that loads only it starts
// ~2.6M instructions sooner than one that loads the C++ library and its Iex (their ~4000 symbol
// relocations, bound at load).
void write_exr(const Table& t, const std::string& path) {
  const int w = t.width(), h = t.height() * t.depth();
  const std::vector<std::string> names = file_channel_names(t.channel_count());
  const bool is_half = t.storage == Precision::half;
  CoreStream stream;
  const auto check = [&](exr_result_t r) { check_written(r, stream, path); };
  {
    const exr_context_initializer_t init = stream.initializer();
    CoreContext file;
    check(exr_start_write(&file.ctxt, path.c_str(), EXR_WRITE_FILE_DIRECTLY, &init));
    // OpenEXR sets the file's long-names flag only where a name needs it (over 31 characters).
    const auto attributes = describe(t);
    const bool long_names = std::any_of(attributes.begin(), attributes.end(), [](const auto& a) { return a.first.size() > 31; });
    if (long_names) check(exr_set_longname_support(file.ctxt, 1));
    int part = 0;
    check(exr_add_part(file.ctxt, "", EXR_STORAGE_SCANLINE, &part));
    check(exr_initialize_required_attr_simple(file.ctxt, part, w, h, EXR_COMPRESSION_ZIP));
    check(exr_set_lineorder(file.ctxt, part, EXR_LINEORDER_INCREASING_Y));  // row 0 (the lowest roughness) first
    for (const std::string& c : names) {
      check(exr_add_channel(file.ctxt, part, c.c_str(), is_half ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1));
    }
    check(exr_attr_set_string(file.ctxt, part, "oiio:ColorSpace", "Raw"));
    for (const auto& [key, value] : attributes) check(exr_attr_set_string(file.ctxt, part, key.c_str(), value.c_str()));
    if (const std::string note = unorm_note(t); !note.empty()) check(exr_attr_set_string(file.ctxt, part, "brdfbake:exr_pixels", note.c_str()));
    check(exr_write_header(file.ctxt));
    write_chunks(file.ctxt, stored_pixels(t), names, w, h, is_half ? 2 : 4, stream, path);
    check(file.finish());  // writes the offset table
  }
  AtomicFile out(path);
  out.write(stream.written.data(), stream.written.size());
  out.commit();
}

namespace {

/// The order a shader reads channels in: R, G, B, A, then Y, then any others by name.
int channel_rank(const std::string& c) {
  static const std::vector<std::string> order{"R", "G", "B", "A", "Y"};
  const auto it = std::find(order.begin(), order.end(), c);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

/// The number of z slices stacked in an image `rows` tall: brdfbake:axis.z.size if the file has one
/// that, with axis.y.size, accounts for every row; else 1.
/// Both sizes come from the file: any value, so the product is formed only where it cannot
/// overflow (a hostile axis.y.size made y * z overflow int64_t).
int64_t stacked_slices(const std::vector<std::pair<std::string, std::string>>& keys, int64_t rows) {
  int64_t y = 0, z = 0;
  for (const auto& [key, value] : keys) {
    if (key == "brdfbake:axis.y.size") y = std::atoll(value.c_str());
    if (key == "brdfbake:axis.z.size") z = std::atoll(value.c_str());
  }
  return y > 0 && z > 1 && rows % z == 0 && rows / z == y ? z : 1;
}

/// The bytes of an EXR file and a position in them, as the header walk reads them.
struct Cursor {
  const std::string& bytes;
  size_t at = 0;
  size_t left() const { return bytes.size() - at; }
};

/// Reads a NUL-terminated header string of at most `limit` characters; false if it has none.
bool read_header_string(Cursor& in, size_t limit, std::string& out) {
  const size_t nul = in.bytes.find('\0', in.at);
  if (nul == std::string::npos || nul - in.at > limit) return false;
  out.assign(in.bytes, in.at, nul - in.at);
  in.at = nul + 1;
  return true;
}

uint32_t le32(const std::string& b, size_t at) {
  uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = v << 8 | static_cast<uint8_t>(b[at + k]);
  return v;
}

/// Whether OpenEXR 3.1 reads an attribute of `type` as exactly the `value` its size states. Some
/// of its readers ignore the size (the fixed-size types, chlist, preview), so a value that
/// disagrees with it desynchronises the rest of the header (found by the EXR fuzzer: a short
/// chlist made a later string claim 1.9 GB); others allocate from sizes inside the value
/// (stringvector, preview).
bool value_matches_size(const std::string& type, const std::string& v) {
  static const std::map<std::string, size_t> fixed{
      {"box2i", 16}, {"box2f", 16}, {"compression", 1}, {"lineOrder", 1}, {"envmap", 1}, {"deepImageState", 1},
      {"float", 4}, {"double", 8}, {"int", 4}, {"v2i", 8}, {"v2f", 8}, {"v2d", 16}, {"v3i", 12}, {"v3f", 12},
      {"v3d", 24}, {"m33f", 36}, {"m33d", 72}, {"m44f", 64}, {"m44d", 128}, {"rational", 8}, {"keycode", 28},
      {"timecode", 8}, {"chromaticities", 32}, {"tiledesc", 9}};
  if (const auto f = fixed.find(type); f != fixed.end()) return v.size() == f->second;
  if (type == "chlist") {  // per channel: name, NUL, 16 bytes; then an empty name
    for (size_t at = 0;;) {
      const size_t nul = v.find('\0', at);
      if (nul == std::string::npos || nul - at > 255) return false;
      if (nul == at) return nul + 1 == v.size();
      at = nul + 1 + 16;
      if (at > v.size()) return false;
    }
  }
  if (type == "preview") {  // width, height, then width x height RGBA bytes
    if (v.size() < 8) return false;
    const uint64_t w = le32(v, 0), h = le32(v, 4), pixels = (v.size() - 8) / 4;
    return (h == 0 || w <= pixels / h) && 8 + 4 * w * h == v.size();
  }
  if (type == "stringvector") {  // int32 length, then the bytes, repeated
    for (size_t at = 0; at < v.size();) {
      if (v.size() - at < 4) return false;
      const int32_t n = static_cast<int32_t>(le32(v, at));
      at += 4;
      if (n < 0 || static_cast<uint64_t>(n) > v.size() - at) return false;
      at += static_cast<size_t>(n);
    }
    return true;
  }
  if (type == "floatvector") return v.size() % 4 == 0;
  return type != "idmanifest";  // compressed, with sizes of its own: no part of a table
}

/// OpenEXR 3.1 allocates every header attribute at the size its file states before reading it,
/// so a 2 kB file could make it allocate 2 GB (found by the EXR fuzzer). The header is walked here
/// first (OpenEXR 2.0 file layout: magic, version, then name, type, int32 size, value ... and an
/// empty name) and each size checked against the bytes the file has left.
void check_exr_header(const std::string& bytes, const std::string& path) {
  if (bytes.size() < 8) throw ReadError(path + ": not a readable EXR file (truncated header)");
  const auto byte = [&](size_t i) { return static_cast<uint32_t>(static_cast<uint8_t>(bytes[i])); };
  const uint32_t flags = byte(5) | byte(6) << 8 | byte(7) << 16;  // the version's bits 8..31, shifted by 8
  if (flags & (0x08 | 0x10)) throw ReadError(path + ": a deep or multi-part EXR file is not a table brdfbake reads");
  const size_t longest = (flags & 0x04) ? 255 : 31;  // bit 10: long attribute names
  Cursor in{bytes, 8};
  std::string name, type;
  for (int count = 0;; ++count) {
    if (!read_header_string(in, longest, name)) throw ReadError(path + ": not a readable EXR file (malformed header)");
    if (name.empty()) return;
    if (!read_header_string(in, longest, type) || in.left() < 4 || count > 4096) {
      throw ReadError(one_line(path + ": not a readable EXR file (malformed header attribute '" + name + "')"));
    }
    const int32_t size = static_cast<int32_t>(le32(bytes, in.at));
    in.at += 4;
    if (size < 0 || static_cast<uint64_t>(size) > in.left()) {
      throw ReadError(one_line(path + ": not a readable EXR file (header attribute '" + name + "' claims " + std::to_string(size) +
                               " bytes, but " + std::to_string(in.left()) + " are left in the file)"));
    }
    const std::string value = bytes.substr(in.at, static_cast<size_t>(size));  // at most the file's size
    in.at += static_cast<size_t>(size);
    if (!value_matches_size(type, value)) {
      throw ReadError(one_line(path + ": not a readable EXR file (header attribute '" + name + "' of type " + type +
                               " does not hold the " + std::to_string(size) + " bytes its size says)"));
    }
  }
}

/// A unorm table's floats (unorm_note) back to the exact k / (2^bits - 1) they round: the EXR then
/// reads as its KTX2 does. Values that are not the float of such a k (a foreign file) stay as they are.
void snap_to_unorm(Table& t) {
  if (!is_unorm(t.storage)) return;
  for (double& v : t.values) {
    const double k = stored_value(v, t.storage);
    if (std::abs(v - k) <= 0x1p-24) v = k;
  }
}

/// One line of an exception's message.
std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

namespace {

/// Throws ReadError for a failed OpenEXRCore call while reading `path`.
void check_read(exr_result_t result, const CoreStream& stream, const std::string& path) {
  if (result == EXR_ERR_SUCCESS) return;
  const std::string why = stream.error.empty() ? std::string(exr_get_default_error_message(result)) : stream.error;
  throw ReadError(one_line(path + ": not a readable EXR file (" + first_line(why) + ")"));
}

/// What the reader needs of a part's header: its data window and channels.
struct ExrLayout {
  exr_attr_box2i_t window;
  int64_t width, height;
  std::vector<std::string> names;  ///< in the order a shader reads them (channel_rank)
  bool all_half = true, any_half = false;
};

ExrLayout read_layout(exr_const_context_t ctxt, const CoreStream& stream, const std::string& path) {
  const auto check = [&](exr_result_t r) { check_read(r, stream, path); };
  ExrLayout l;
  check(exr_get_data_window(ctxt, 0, &l.window));
  l.width = int64_t(l.window.max.x) - l.window.min.x + 1, l.height = int64_t(l.window.max.y) - l.window.min.y + 1;
  const exr_attr_chlist_t* channels = nullptr;
  check(exr_get_channels(ctxt, 0, &channels));
  for (int c = 0; c < channels->num_channels; ++c) {
    const exr_attr_chlist_entry_t& e = channels->entries[c];
    const std::string name(e.name.str, static_cast<size_t>(e.name.length));
    l.names.push_back(name);
    l.all_half = l.all_half && e.pixel_type == EXR_PIXEL_HALF;
    l.any_half = l.any_half || e.pixel_type == EXR_PIXEL_HALF;
    if (e.x_sampling != 1 || e.y_sampling != 1) throw ReadError(one_line(path + ": channel " + name + " is subsampled: not a table"));
  }
  std::stable_sort(l.names.begin(), l.names.end(), [](const std::string& a, const std::string& b) { return channel_rank(a) < channel_rank(b); });
  return l;
}

/// Refuses a header that claims more values than its file can hold even compressed (ZIP and PIZ
/// expand at most ~1000x), before anything is allocated: a 2 kB file cannot ask for 2 GiB. In
/// double: the product of three header fields cannot overflow there.
void check_claimed_size(const ExrLayout& l, uint64_t file_bytes, const std::string& path) {
  const int64_t n = static_cast<int64_t>(l.names.size());
  const double claimed = double(std::max<int64_t>(l.width, 0)) * double(std::max<int64_t>(l.height, 0)) * double(n) * sizeof(float);
  if (claimed > 2048 * double(file_bytes) + double(1 << 20)) {
    throw ReadError(path + ": its header claims " + format_number(claimed, 3) + " bytes of values, more than its " +
                    format_number(double(file_bytes)) + " bytes can hold");
  }
  if (l.width < 1 || l.height < 1 || n < 1 || claimed > double(max_table_bytes)) {
    throw ReadError(path + ": " + std::to_string(l.width) + "x" + std::to_string(l.height) + " with " + std::to_string(n) +
                    " channels is not a table brdfbake reads");
  }
}

/// Decodes one chunk (a block of scanlines, or a tile) into `pixels` as floats, interleaved in
/// `l.names` order, its first pixel at (x0, y0) from the data window's origin; OpenEXRCore converts
/// half and uint to float.
void decode_chunk(exr_const_context_t ctxt, const exr_chunk_info_t& chunk, int64_t x0, int64_t y0, const ExrLayout& l,
                  std::vector<float>& pixels, exr_decode_pipeline_t& decoder, bool first, const CoreStream& stream,
                  const std::string& path) {
  const auto check = [&](exr_result_t r) { check_read(r, stream, path); };
  check(first ? exr_decoding_initialize(ctxt, 0, &chunk, &decoder) : exr_decoding_update(ctxt, 0, &chunk, &decoder));
  const int64_t n = static_cast<int64_t>(l.names.size());
  if (x0 < 0 || y0 < 0 || x0 + chunk.width > l.width || y0 + chunk.height > l.height) {
    throw ReadError(path + ": not a readable EXR file (a chunk lies outside the data window)");
  }
  for (int c = 0; c < decoder.channel_count; ++c) {
    exr_coding_channel_info_t& ch = decoder.channels[c];
    const int64_t column = std::find(l.names.begin(), l.names.end(), ch.channel_name) - l.names.begin();
    ch.decode_to_ptr = reinterpret_cast<uint8_t*>(pixels.data() + (y0 * l.width + x0) * n + column);
    ch.user_pixel_stride = static_cast<int32_t>(sizeof(float) * n);
    ch.user_line_stride = static_cast<int32_t>(sizeof(float) * n * l.width);
    ch.user_data_type = EXR_PIXEL_FLOAT;
    ch.user_bytes_per_element = sizeof(float);
  }
  check(exr_decoding_choose_default_routines(ctxt, 0, &decoder));
  check(exr_decoding_run(ctxt, 0, &decoder));
}

/// Every pixel of the part (scanline, or tiled at its full-resolution level) as floats.
std::vector<float> read_pixels(exr_const_context_t ctxt, const ExrLayout& l, const CoreStream& stream, const std::string& path) {
  const auto check = [&](exr_result_t r) { check_read(r, stream, path); };
  std::vector<float> pixels(static_cast<size_t>(l.width * l.height) * l.names.size());
  exr_storage_t storage;
  check(exr_get_storage(ctxt, 0, &storage));
  CorePipeline<exr_decode_pipeline_t, exr_decoding_destroy> owned{ctxt, {}};
  exr_decode_pipeline_t& decoder = owned.p;
  bool first = true;
  if (storage == EXR_STORAGE_SCANLINE) {
    int32_t lines = 0;
    check(exr_get_scanlines_per_chunk(ctxt, 0, &lines));
    for (int64_t y = l.window.min.y; y <= l.window.max.y; y += lines, first = false) {
      exr_chunk_info_t chunk;
      check(exr_read_scanline_chunk_info(ctxt, 0, static_cast<int>(y), &chunk));
      decode_chunk(ctxt, chunk, 0, y - l.window.min.y, l, pixels, decoder, first, stream, path);
    }
  } else if (storage == EXR_STORAGE_TILED) {
    int32_t tile_w = 0, tile_h = 0;
    check(exr_get_tile_sizes(ctxt, 0, 0, 0, &tile_w, &tile_h));
    for (int64_t ty = 0; ty * tile_h < l.height; ++ty) {
      for (int64_t tx = 0; tx * tile_w < l.width; ++tx, first = false) {
        exr_chunk_info_t chunk;
        check(exr_read_tile_chunk_info(ctxt, 0, static_cast<int>(tx), static_cast<int>(ty), 0, 0, &chunk));
        decode_chunk(ctxt, chunk, tx * tile_w, ty * tile_h, l, pixels, decoder, first, stream, path);
      }
    }
  } else {
    throw ReadError(path + ": a deep EXR part is not a table brdfbake reads");
  }
  return pixels;
}

/// The part's string attributes, sorted by name.
std::vector<std::pair<std::string, std::string>> string_attributes(exr_const_context_t ctxt, const CoreStream& stream,
                                                                   const std::string& path) {
  const auto check = [&](exr_result_t r) { check_read(r, stream, path); };
  int32_t count = 0;
  check(exr_get_attribute_count(ctxt, 0, &count));
  std::vector<std::pair<std::string, std::string>> keys;
  for (int32_t i = 0; i < count; ++i) {
    const exr_attribute_t* a = nullptr;
    check(exr_get_attribute_by_index(ctxt, 0, EXR_ATTR_LIST_SORTED_ORDER, i, &a));
    if (a->type == EXR_ATTR_STRING && a->string) keys.push_back({a->name, std::string(a->string->str, static_cast<size_t>(a->string->length))});
  }
  return keys;
}

}  // namespace

Table decode_exr(const std::string& bytes, const std::string& path, Precision* pixels_type) {
  check_exr_header(bytes, path);
  CoreStream stream;
  stream.read = &bytes;
  exr_context_initializer_t init = stream.initializer();
  // OpenEXRCore's own limits on what a header may claim, checked as it is read; far above any
  // table (2-D at most 4096 wide, 3-D stacked 256 x 65536).
  init.max_image_width = init.max_image_height = 1 << 16;
  init.max_tile_width = init.max_tile_height = 1 << 12;
  CoreContext file;
  check_read(exr_start_read(&file.ctxt, path.c_str(), &init), stream, path);
  int parts = 0;
  check_read(exr_get_count(file.ctxt, &parts), stream, path);
  if (parts != 1) throw ReadError(path + ": a multi-part EXR file is not a table brdfbake reads");
  const ExrLayout l = read_layout(file.ctxt, stream, path);
  check_claimed_size(l, bytes.size(), path);
  const std::vector<float> pixels = read_pixels(file.ctxt, l, stream, path);
  const std::vector<std::pair<std::string, std::string>> keys = string_attributes(file.ctxt, stream, path);
  Table t;
  t.axes = {Axis{"x", "x", Mapping::linear, Grid::texel_center, static_cast<int>(l.width)}};
  const int64_t depth = stacked_slices(keys, l.height);
  if (l.height > 1) t.axes.push_back(Axis{"y", "y", Mapping::linear, Grid::texel_center, static_cast<int>(l.height / depth)});
  if (depth > 1) t.axes.push_back(Axis{"z", "z", Mapping::linear, Grid::texel_center, static_cast<int>(depth)});
  for (const std::string& c : l.names) t.channels.push_back({c, ""});
  t.values.assign(pixels.begin(), pixels.end());
  t.error.assign(t.values.size(), 0.0);
  t.storage = l.all_half ? Precision::half : Precision::float32;
  if (pixels_type) *pixels_type = l.any_half ? Precision::half : Precision::float32;
  apply_description(t, keys, l.names);
  snap_to_unorm(t);
  return t;
}

}  // namespace brdfbake
