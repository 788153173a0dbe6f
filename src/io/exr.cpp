// SPDX-License-Identifier: MIT
#include "io/exr.h"

#include <Imath/half.h>
#include <OpenEXR/IexBaseExc.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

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

/// OpenEXR's output stream, into memory: OpenEXR writes a file in hundreds of small pieces and
/// seeks back to fill in its offset table, and the bytes go to the AtomicFile's descriptor in one
/// write at the end (flush()). OpenEXR never opens the temporary again by name, which a link could
/// redirect.
class BufferedOutput : public Imf::OStream {
 public:
  explicit BufferedOutput(const AtomicFile& file) : Imf::OStream(file.temp_path().c_str()) {}
  void write(const char c[], int n) override {
    const size_t end = at_ + static_cast<size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::copy(c, c + n, bytes_.begin() + static_cast<std::ptrdiff_t>(at_));
    at_ = end;
  }
  uint64_t tellp() override { return at_; }
  void seekp(uint64_t pos) override { at_ = static_cast<size_t>(std::min<uint64_t>(pos, bytes_.size())); }
  void flush(AtomicFile& file) const { file.write(bytes_.data(), bytes_.size()); }

 private:
  std::vector<char> bytes_;
  size_t at_ = 0;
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

// A 3-D table is stored as its z slices one below the other (slice 0 at the top): an image of
// width x (height * depth) pixels; brdfbake:axis.z says so and the reader splits it again.
void write_exr(const Table& t, const std::string& path) {
  const int w = t.width(), h = t.height() * t.depth(), n = t.channel_count();
  Imf::Header header(w, h);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.lineOrder() = Imf::INCREASING_Y;  // row 0 of the table (the lowest roughness) first
  const std::vector<std::string> names = file_channel_names(n);
  const Imf::PixelType type = t.storage == Precision::half ? Imf::HALF : Imf::FLOAT;
  for (const std::string& c : names) header.channels().insert(c, Imf::Channel(type));
  header.insert("oiio:ColorSpace", Imf::StringAttribute("Raw"));
  for (const auto& [key, value] : describe(t)) header.insert(key, Imf::StringAttribute(value));
  if (const std::string note = unorm_note(t); !note.empty()) header.insert("brdfbake:exr_pixels", Imf::StringAttribute(note));

  // The frame buffer must hold the channels' own type: round to half (to nearest even) here.
  const bool is_half = t.storage == Precision::half;
  std::vector<float> floats;
  std::vector<half> halves;
  for (double v : t.values) {
    if (is_half) halves.push_back(half(static_cast<float>(v)));
    else floats.push_back(static_cast<float>(stored_value(v, is_unorm(t.storage) ? t.storage : Precision::float32)));
  }
  char* base = is_half ? reinterpret_cast<char*>(halves.data()) : reinterpret_cast<char*>(floats.data());
  const size_t size = is_half ? sizeof(half) : sizeof(float);
  Imf::FrameBuffer frame;
  for (int c = 0; c < n; ++c) frame.insert(names[c], Imf::Slice(type, base + c * size, size * n, size * n * w));
  AtomicFile file(path);
  BufferedOutput stream(file);
  try {
    Imf::OutputFile out(stream, header);  // its destructor writes the offset table: before flush()
    out.setFrameBuffer(frame);
    out.writePixels(h);
  } catch (const std::exception& e) {
    throw OutputError("cannot write " + path + ": " + e.what());
  }
  stream.flush(file);
  file.commit();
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

/// A file's bytes as OpenEXR reads a file: read_table has read the file once, whatever it was
/// (a pipe cannot be opened again by name).
class MemoryStream : public Imf::IStream {
 public:
  MemoryStream(const std::string& bytes, const std::string& path) : Imf::IStream(path.c_str()), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (n < 0 || static_cast<uint64_t>(n) > bytes_.size() - at_) throw Iex::InputExc("unexpected end of file");
    std::memcpy(c, bytes_.data() + at_, static_cast<size_t>(n));
    at_ += static_cast<size_t>(n);
    return at_ < bytes_.size();
  }
  uint64_t tellg() override { return at_; }
  void seekg(uint64_t pos) override { at_ = static_cast<size_t>(std::min<uint64_t>(pos, bytes_.size())); }

 private:
  const std::string& bytes_;
  size_t at_ = 0;
};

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

Table decode_exr(const std::string& bytes, const std::string& path, Precision* pixels_type) {
  // OpenEXR sizes its line-offset table and line buffers from the header's data window as it opens
  // the file, before the checks below can run: a hostile 2 kB header made it allocate and clear
  // hundreds of MB. Its own limit (checked while the header is read) stops that first; it is far
  // above any table (2-D at most 4096 wide, 3-D stacked 256 x 65536).
  Imf::Header::setMaxImageSize(1 << 16, 1 << 16);
  Imf::Header::setMaxTileSize(1 << 12, 1 << 12);
  check_exr_header(bytes, path);
  const uint64_t file_bytes = bytes.size();
  try {
    MemoryStream stream(bytes, path);
    Imf::InputFile in(stream);
    const Imf::Header& h = in.header();
    const Imath::Box2i dw = h.dataWindow();
    const int64_t w = int64_t(dw.max.x) - dw.min.x + 1, ht = int64_t(dw.max.y) - dw.min.y + 1;
    std::vector<std::string> names;
    bool all_half = true, any_half = false;
    for (auto c = h.channels().begin(); c != h.channels().end(); ++c) {
      names.push_back(c.name());
      all_half = all_half && c.channel().type == Imf::HALF;
      any_half = any_half || c.channel().type == Imf::HALF;
      if (c.channel().xSampling != 1 || c.channel().ySampling != 1) {
        throw ReadError(one_line(path + ": channel " + c.name() + " is subsampled: not a table"));
      }
    }
    std::stable_sort(names.begin(), names.end(),
                     [](const std::string& a, const std::string& b) { return channel_rank(a) < channel_rank(b); });
    const int64_t n = static_cast<int64_t>(names.size());
    // A header may claim more values than its file can hold even compressed (ZIP and PIZ expand
    // at most ~1000x): refused before allocating, so a 2 kB file cannot ask for 2 GiB.
    // In double: the product of three header fields cannot overflow there.
    const double claimed = double(std::max<int64_t>(w, 0)) * double(std::max<int64_t>(ht, 0)) * double(n) * sizeof(float);
    if (claimed > 2048 * double(file_bytes) + double(1 << 20)) {
      throw ReadError(path + ": its header claims " + format_number(claimed, 3) + " bytes of values, more than its " +
                      format_number(double(file_bytes)) + " bytes can hold");
    }
    if (w < 1 || ht < 1 || n < 1 || claimed > double(max_table_bytes)) {
      throw ReadError(path + ": " + std::to_string(w) + "x" + std::to_string(ht) + " with " + std::to_string(n) +
                      " channels is not a table brdfbake reads");
    }
    std::vector<float> pixels(static_cast<size_t>(w * ht * n));
    Imf::FrameBuffer frame;
    // Slice::Make places the data window's origin (which may be negative) at pixels.data()
    // without forming an out-of-range pointer (found by the EXR fuzzer under UBSan).
    for (int64_t c = 0; c < n; ++c) {
      frame.insert(names[c], Imf::Slice::Make(Imf::FLOAT, pixels.data() + c, dw, sizeof(float) * n, sizeof(float) * n * w));
    }
    in.setFrameBuffer(frame);
    in.readPixels(dw.min.y, dw.max.y);
    std::vector<std::pair<std::string, std::string>> keys;
    for (auto a = h.begin(); a != h.end(); ++a) {
      if (const auto* sa = dynamic_cast<const Imf::StringAttribute*>(&a.attribute())) keys.push_back({a.name(), sa->value()});
    }
    Table t;
    t.axes = {Axis{"x", "x", Mapping::linear, Grid::texel_center, static_cast<int>(w)}};
    const int64_t depth = stacked_slices(keys, ht);
    if (ht > 1) t.axes.push_back(Axis{"y", "y", Mapping::linear, Grid::texel_center, static_cast<int>(ht / depth)});
    if (depth > 1) t.axes.push_back(Axis{"z", "z", Mapping::linear, Grid::texel_center, static_cast<int>(depth)});
    for (const std::string& c : names) t.channels.push_back({c, ""});
    t.values.assign(pixels.begin(), pixels.end());
    t.error.assign(t.values.size(), 0.0);
    t.storage = all_half ? Precision::half : Precision::float32;
    if (pixels_type) *pixels_type = any_half ? Precision::half : Precision::float32;
    apply_description(t, keys, names);
    snap_to_unorm(t);
    return t;
  } catch (const ReadError&) {
    throw;
  } catch (const std::exception& e) {
    throw ReadError(one_line(path + ": not a readable EXR file (" + first_line(e.what()) + ")"));
  }
}

}  // namespace brdfbake
