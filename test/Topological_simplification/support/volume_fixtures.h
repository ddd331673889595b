// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Independent writers of volume files for the reader tests, written from the
// format specifications: samples are encoded byte by byte with shifts (never
// the readers' decoder), headers are spelled out as the specs show them, and
// compression goes through zlib's deflate.

#ifndef TOPOSIMP_TEST_SUPPORT_VOLUME_FIXTURES_H
#define TOPOSIMP_TEST_SUPPORT_VOLUME_FIXTURES_H

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fixtures {

enum class Kind { int8, uint8, int16, uint16, int32, uint32, int64, uint64, float16, float32, float64 };

inline int kind_bytes(Kind k)
{
  switch(k) {
  case Kind::int8: case Kind::uint8: return 1;
  case Kind::int16: case Kind::uint16: case Kind::float16: return 2;
  case Kind::int32: case Kind::uint32: case Kind::float32: return 4;
  default: return 8;
  }
}

inline const char* kind_name(Kind k)
{
  static const char* names[] = {"int8", "uint8", "int16", "uint16", "int32", "uint32",
                                "int64", "uint64", "float16", "float32", "float64"};
  return names[int(k)];
}

// Sample values that reach each type's extremes and have distinct bytes, so
// that a wrong size, sign or byte order changes them.
inline std::vector<double> interesting_values(Kind k)
{
  switch(k) {
  case Kind::int8: return {-128, 127, 0, -1, 1, 42, -77};
  case Kind::uint8: return {0, 255, 1, 128, 42, 200};
  case Kind::int16: return {-32768, 32767, 0, -1, 258, -1000, 12345};
  case Kind::uint16: return {0, 65535, 1, 258, 40000, 513};
  case Kind::int32: return {-2147483648.0, 2147483647.0, 0, -1, 16909060, -123456789};
  case Kind::uint32: return {0, 4294967295.0, 1, 16909060, 3000000000.0};
  case Kind::int64: return {-9007199254740992.0, 9007199254740992.0, 0, -1, 72623859790382856.0};
  case Kind::uint64: return {0, 18446744073709549568.0, 1, 72623859790382856.0};
  case Kind::float16: return {1.0, -2.0, 0.5, 65504.0, -0.0, 5.9604644775390625e-08, 0.333251953125};
  case Kind::float32: return {1.5, -2.25, 1e30f, -1e-30f, 0, 3.14159274101257324, 16777216.0};
  case Kind::float64: return {1.5, -2.25, 1e300, -1e-300, 0, 3.141592653589793, 123456.789};
  }
  return {};
}

// The value of point n of a fixture of `count` points.
inline std::vector<double> pattern(Kind k, std::size_t count)
{
  const std::vector<double> t = interesting_values(k);
  std::vector<double> v(count);
  for(std::size_t n = 0; n < count; ++n)
    v[n] = t[(n * 7 + n / 5) % t.size()];
  return v;
}

inline std::uint16_t half_bits(double x)
{
  // Only the values of interesting_values(float16), spelled from the IEEE 754 binary16 layout.
  if(x == 1.0) return 0x3C00;
  if(x == -2.0) return 0xC000;
  if(x == 0.5) return 0x3800;
  if(x == 65504.0) return 0x7BFF;
  if(x == 0.0) return std::signbit(x) ? 0x8000 : 0x0000;
  if(x == 5.9604644775390625e-08) return 0x0001;
  if(x == 0.333251953125) return 0x3555;
  throw std::logic_error("half_bits: no encoding for this value");
}

// Appends `x` as a sample of kind `k` in the given byte order.
inline void put_sample(std::string& out, Kind k, double x, bool big)
{
  std::uint64_t bits = 0;
  const int n = kind_bytes(k);
  switch(k) {
  case Kind::float16: bits = half_bits(x); break;
  case Kind::float32: { const float f = float(x); std::uint32_t b; std::memcpy(&b, &f, 4); bits = b; break; }
  case Kind::float64: std::memcpy(&bits, &x, 8); break;
  case Kind::uint64: bits = std::uint64_t(x); break;
  default: bits = std::uint64_t(std::int64_t(x)); break; // two's complement, low bytes kept
  }
  for(int i = 0; i < n; ++i) {
    const int shift = 8 * (big ? n - 1 - i : i);
    out += char((bits >> shift) & 0xFF);
  }
}

inline std::string encode(Kind k, const std::vector<double>& values, bool big)
{
  std::string s;
  for(double x : values)
    put_sample(s, k, x, big);
  return s;
}

template <class T>
inline void put_int(std::string& out, T value, int bytes, bool big)
{
  const std::uint64_t bits = std::uint64_t(value);
  for(int i = 0; i < bytes; ++i)
    out += char((bits >> (8 * (big ? bytes - 1 - i : i))) & 0xFF);
}

// zlib (gzip = false) or gzip (gzip = true) stream of `data`.
inline std::string deflate_bytes(const std::string& data, bool gzip)
{
  z_stream s;
  std::memset(&s, 0, sizeof(s));
  if(deflateInit2(&s, 6, Z_DEFLATED, gzip ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("deflateInit2");
  std::string out(deflateBound(&s, uLong(data.size())) + 64, '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  s.avail_in = uInt(data.size());
  s.next_out = reinterpret_cast<Bytef*>(&out[0]);
  s.avail_out = uInt(out.size());
  if(deflate(&s, Z_FINISH) != Z_STREAM_END)
    throw std::runtime_error("deflate");
  out.resize(s.total_out);
  deflateEnd(&s);
  return out;
}

inline void write_file(const std::string& path, const std::string& bytes)
{
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), std::streamsize(bytes.size()));
  if(!f)
    throw std::runtime_error("cannot write " + path);
}

inline std::string read_file(const std::string& path)
{
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// A fresh folder for one test's files.
inline std::string scratch_dir(const std::string& name)
{
  const auto p = std::filesystem::temp_directory_path() / ("toposimp_io_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

// ---------------------------------------------------------------- NRRD
inline const char* nrrd_type_spelling(Kind k, int variant)
{
  static const char* a[] = {"int8", "uchar", "short", "ushort", "int", "uint", "longlong", "ulonglong", "", "float", "double"};
  static const char* b[] = {"signed char", "unsigned char", "signed short int", "unsigned short int", "int32_t",
                            "unsigned int", "int64", "uint64_t", "", "float", "double"};
  return (variant ? b : a)[int(k)];
}

// MetaImage ElementType of a kind.
inline const char* met_type(Kind k)
{
  static const char* a[] = {"MET_CHAR", "MET_UCHAR", "MET_SHORT", "MET_USHORT", "MET_INT", "MET_UINT",
                            "MET_LONG_LONG", "MET_ULONG_LONG", "", "MET_FLOAT", "MET_DOUBLE"};
  return a[int(k)];
}

// NumPy descr kind+size of a kind.
inline const char* npy_code(Kind k)
{
  static const char* a[] = {"i1", "u1", "i2", "u2", "i4", "u4", "i8", "u8", "f2", "f4", "f8"};
  return a[int(k)];
}

// A .npy file: magic, version, little-endian header length, the dict padded
// with spaces to a multiple of 64 bytes and ended by '\n', then the data.
inline std::string npy_file(int major, const std::string& descr, bool fortran, const std::vector<std::uint64_t>& shape,
                            const std::string& data)
{
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") + ", 'shape': (";
  for(std::size_t i = 0; i < shape.size(); ++i)
    dict += std::to_string(shape[i]) + (shape.size() == 1 || i + 1 < shape.size() ? ", " : "");
  dict += "), }";
  const std::size_t prefix = major == 1 ? 10 : 12;
  while((prefix + dict.size() + 1) % 64 != 0)
    dict += ' ';
  dict += '\n';
  std::string s = "\x93NUMPY";
  s += char(major);
  s += char(0);
  put_int(s, dict.size(), major == 1 ? 2 : 4, false);
  return s + dict + data;
}

// A 1024-byte MRC2014 header (words as in the EMDB/CCP-EM specification).
struct Mrc_header
{
  std::int32_t n[3] = {1, 1, 1}, mode = 2, start[3] = {0, 0, 0}, m[3] = {1, 1, 1};
  float cell[3] = {1, 1, 1}, angles[3] = {90, 90, 90};
  std::int32_t map[3] = {1, 2, 3};
  std::int32_t nsymbt = 0;
  float origin[3] = {0, 0, 0};
  bool big = false;
  bool stamp = true; // write the machine stamp
};

inline std::string mrc_header_bytes(const Mrc_header& h)
{
  std::string s;
  auto w = [&](std::int32_t v) { put_int(s, std::uint32_t(v), 4, h.big); };
  auto r = [&](float f) { std::uint32_t b; std::memcpy(&b, &f, 4); put_int(s, b, 4, h.big); };
  for(int a = 0; a < 3; ++a) w(h.n[a]);           // 1-3 NX NY NZ
  w(h.mode);                                       // 4 MODE
  for(int a = 0; a < 3; ++a) w(h.start[a]);        // 5-7 NXSTART...
  for(int a = 0; a < 3; ++a) w(h.m[a]);            // 8-10 MX MY MZ
  for(int a = 0; a < 3; ++a) r(h.cell[a]);         // 11-13 CELLA
  for(int a = 0; a < 3; ++a) r(h.angles[a]);       // 14-16 CELLB
  for(int a = 0; a < 3; ++a) w(h.map[a]);          // 17-19 MAPC MAPR MAPS
  r(0); r(1); r(0.5f);                             // 20-22 DMIN DMAX DMEAN
  w(1);                                            // 23 ISPG
  w(h.nsymbt);                                     // 24 NSYMBT
  for(int i = 25; i <= 49; ++i) w(i == 28 ? 20140 : 0); // EXTRA, NVERSION at 28
  for(int a = 0; a < 3; ++a) r(h.origin[a]);       // 50-52 ORIGIN
  s += "MAP ";                                     // 53 MAP
  if(h.stamp)                                      // 54 MACHST
    s += h.big ? std::string("\x11\x11\x00\x00", 4) : std::string("\x44\x44\x00\x00", 4);
  else
    s += std::string(4, '\0');
  r(0.1f);                                         // 55 RMS
  w(1);                                            // 56 NLABL
  std::string label = "written by the toposimp test fixtures";
  label.resize(800, ' ');
  s += label;
  return s;
}

// ------------------------------------------------------------ VTK XML image data

// RFC 4648 base64 with '=' padding.
inline std::string base64(const std::string& bytes)
{
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for(std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = std::uint8_t(bytes[i]), b1 = i + 1 < bytes.size() ? std::uint8_t(bytes[i + 1]) : 0,
                        b2 = i + 2 < bytes.size() ? std::uint8_t(bytes[i + 2]) : 0;
    const std::uint32_t w = (b0 << 16) | (b1 << 8) | b2;
    out += alphabet[(w >> 18) & 63];
    out += alphabet[(w >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(w >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[w & 63] : '=';
  }
  return out;
}

inline const char* vti_type_name(Kind k)
{
  static const char* names[] = {"Int8",  "UInt8",  "Int16", "UInt16",  "Int32",  "UInt32",
                                "Int64", "UInt64", "none",  "Float32", "Float64"};
  return names[int(k)];
}

struct Vti_options
{
  std::string format = "binary";     // ascii, binary or appended
  std::string encoding = "raw";      // of the appended data: raw or base64
  bool compressed = false;           // vtkZLibDataCompressor
  std::size_t block_bytes = 32768;   // uncompressed bytes per compressed block
  bool header64 = false;             // header_type UInt64
  bool big = false;                  // BigEndian
  bool split_streams = false;        // uncompressed: header and data as two base64 streams (VTK writes one)
  bool cell_data = false;            // the samples are cell data
  bool active_scalars = true;        // PointData Scalars="v" (else v is the first one-component array)
};

// What VTK stores for one array: the header (a byte count, or the block
// table of the compressed layout) and the payload.
inline std::pair<std::string, std::string> vti_stored(const std::string& data, const Vti_options& o)
{
  const int w = o.header64 ? 8 : 4;
  std::string head, payload;
  if(!o.compressed) {
    put_int(head, data.size(), w, o.big);
    return {head, data};
  }
  const std::size_t n = (data.size() + o.block_bytes - 1) / o.block_bytes;
  std::vector<std::string> blocks;
  for(std::size_t b = 0; b < n; ++b)
    blocks.push_back(deflate_bytes(data.substr(b * o.block_bytes, o.block_bytes), false));
  put_int(head, n, w, o.big);
  put_int(head, o.block_bytes, w, o.big);
  put_int(head, data.size() % o.block_bytes, w, o.big); // as VTK: 0 when the last block is full
  for(const std::string& z : blocks) {
    put_int(head, z.size(), w, o.big);
    payload += z;
  }
  return {head, payload};
}

inline std::string extent_text(const std::array<long, 6>& e)
{
  std::string s;
  for(int i = 0; i < 6; ++i)
    s += (i ? " " : "") + std::to_string(e[std::size_t(i)]);
  return s;
}

// A .vti file of kind `k` over `whole` (x0 x1 y0 y1 z0 z1) whose sample at
// index (i, j, k) of the whole extent (points, or cells with
// `o.cell_data`), counted from its start, is value(i, j, k); split into the
// `pieces` given (each an extent). Each piece also holds a one-component
// array "other" of zeros before "v" (with active scalars) or a
// three-component array "vec" before it (without), so that the wrong choice
// of array shows.
template <class Value>
std::string vti_file(Kind k, const std::array<long, 6>& whole, const std::vector<std::array<long, 6>>& pieces,
                     Value&& value, const Vti_options& o, const std::string& spacing = "0.5 1 2",
                     const std::string& origin = "1 2 3")
{
  std::string appended;
  // `data`: the samples' bytes; `text`: the same values as ascii (from the
  // caller's doubles: reading them back from the bytes would be a decoder).
  auto element = [&](const std::string& name, int components, const std::string& data, const std::string& text) {
    std::string e = std::string("      <DataArray type=\"") + vti_type_name(k) + "\" Name=\"" + name + "\"" +
                    (components != 1 ? " NumberOfComponents=\"" + std::to_string(components) + "\"" : "") +
                    " format=\"" + o.format + "\"";
    if(o.format == "appended")
      e += " offset=\"" + std::to_string(appended.size()) + "\"";
    e += ">";
    if(o.format == "ascii") {
      e += "\n        " + text + "\n      ";
    } else {
      const auto [head, payload] = vti_stored(data, o);
      // VTK: one stream for uncompressed data, two (header, blocks) for compressed data.
      const std::string b64 = o.compressed || o.split_streams ? base64(head) + base64(payload) : base64(head + payload);
      if(o.format == "binary")
        e += "\n        " + b64 + "\n      ";
      else
        appended += o.encoding == "base64" ? b64 : head + payload;
    }
    return e + "</DataArray>\n";
  };
  std::string xml = std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"") +
                    (o.big ? "BigEndian" : "LittleEndian") + "\" header_type=\"" + (o.header64 ? "UInt64" : "UInt32") +
                    "\"" + (o.compressed ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n" +
                    "  <ImageData WholeExtent=\"" + extent_text(whole) + "\" Origin=\"" + origin + "\" Spacing=\"" +
                    spacing + "\" Direction=\"1 0 0 0 1 0 0 0 1\">\n";
  for(const auto& p : pieces) {
    std::array<long, 3> n;
    for(int a = 0; a < 3; ++a) {
      const long span = p[std::size_t(2 * a + 1)] - p[std::size_t(2 * a)];
      n[std::size_t(a)] = o.cell_data ? std::max(span, 1L) : span + 1;
    }
    std::string data, text;
    std::size_t count = 0;
    for(long z = 0; z < n[2]; ++z)
      for(long y = 0; y < n[1]; ++y)
        for(long x = 0; x < n[0]; ++x) {
          const double v = value(x + p[0] - whole[0], y + p[2] - whole[2], z + p[4] - whole[4]);
          put_sample(data, k, v, o.big);
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.17g%s", v, count % 7 == 6 ? "\n" : " ");
          text += buf;
          ++count;
        }
    const char* group = o.cell_data ? "CellData" : "PointData";
    xml += "  <Piece Extent=\"" + extent_text(p) + "\">\n    <" + group +
           (o.active_scalars ? " Scalars=\"v\"" : "") + ">\n";
    // The distractor holds zeros, one per component and sample.
    const std::size_t zeros = (o.active_scalars ? 1 : 3) * count;
    std::string zero_data, zero_text;
    for(std::size_t i = 0; i < zeros; ++i) {
      put_sample(zero_data, k, 0, o.big);
      zero_text += "0 ";
    }
    xml += o.active_scalars ? element("other", 1, zero_data, zero_text) : element("vec", 3, zero_data, zero_text);
    xml += element("v", 1, data, text) + "    </" + group + ">\n  </Piece>\n";
  }
  xml += "  </ImageData>\n";
  if(o.format == "appended")
    xml += "  <AppendedData encoding=\"" + o.encoding + "\">\n   _" + appended + "\n  </AppendedData>\n";
  return xml + "</VTKFile>\n";
}

// ------------------------------------------------------------ VolVis SLC

// One slice in the run-length code: runs of 3 or more equal bytes as
// (count, value), the rest as (0x80 | count, bytes...), counts up to 127,
// then a 0.
inline std::string slc_rle(const std::string& plane)
{
  std::string out, literal;
  auto flush = [&]() {
    for(std::size_t i = 0; i < literal.size(); i += 127) {
      const std::string part = literal.substr(i, 127);
      out += char(0x80 | part.size());
      out += part;
    }
    literal.clear();
  };
  for(std::size_t i = 0; i < plane.size();) {
    std::size_t j = i;
    while(j < plane.size() && plane[j] == plane[i] && j - i < 127)
      ++j;
    if(j - i >= 3) {
      flush();
      out += char(j - i);
      out += plane[i];
    } else
      literal.append(plane, i, j - i);
    i = j;
  }
  flush();
  return out + char(0);
}

// An SLC file of uint8 `values` (x fastest) with a 4 x 3 icon.
inline std::string slc_file(const std::array<std::uint64_t, 3>& dims, const std::vector<double>& values,
                            bool compressed, const std::string& spacing = "1.000000 2.000000 0.500000")
{
  std::string s = "11111\n" + std::to_string(dims[0]) + " " + std::to_string(dims[1]) + " " +
                  std::to_string(dims[2]) + " 8\n" + spacing + "\n1 6 0 " + (compressed ? "1" : "0") + "\n4 3 X";
  for(int i = 0; i < 3 * 12; ++i)
    s += char(i * 7);
  const std::size_t plane = std::size_t(dims[0] * dims[1]);
  for(std::uint64_t z = 0; z < dims[2]; ++z) {
    std::string p;
    for(std::size_t i = 0; i < plane; ++i)
      p += char(std::uint8_t(values[std::size_t(z) * plane + i]));
    if(compressed) {
      const std::string r = slc_rle(p);
      s += std::to_string(r.size()) + " X" + r;
    } else
      s += p;
  }
  return s;
}

} // namespace fixtures

#endif // TOPOSIMP_TEST_SUPPORT_VOLUME_FIXTURES_H
