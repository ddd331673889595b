// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The NIfTI-1 and NIfTI-2 headers as one table of fields per version: where
// each field is and how wide, read in either byte order and written
// little-endian; the data types; the version and byte order told by
// sizeof_hdr; the names of the files.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_NIFTI_HEADER_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_NIFTI_HEADER_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

enum class Nifti_kind : unsigned char { u8, i16, i32, i64, f32, f64 };

inline std::size_t nifti_kind_size(Nifti_kind k)
{
  switch(k) {
  case Nifti_kind::u8: return 1;
  case Nifti_kind::i16: return 2;
  case Nifti_kind::i32: case Nifti_kind::f32: return 4;
  default: return 8;
  }
}

// A numeric field (or the first of an array of them).
struct Nifti_field
{
  std::uint16_t offset;
  Nifti_kind kind;
};

// Where the fields of one version are (offsets from the NIfTI-1 and NIfTI-2
// definitions; text fields are NUL-padded).
struct Nifti_layout
{
  int version;
  std::uint16_t header_bytes;   // sizeof_hdr
  std::uint16_t magic;          // 4 bytes (NIfTI-1) or 8 (NIfTI-2)
  Nifti_field dim;              // 8
  Nifti_field intent_p;         // 3
  Nifti_field intent_code, datatype, bitpix;
  Nifti_field pixdim;           // 8
  Nifti_field vox_offset, scl_slope, scl_inter, xyzt_units, qform_code, sform_code;
  Nifti_field quatern, qoffset; // 3 each
  Nifti_field srow;             // 12: srow_x, srow_y, srow_z
  std::uint16_t descrip, intent_name;
};

inline const Nifti_layout& nifti_layout(int version)
{
  using K = Nifti_kind;
  static const Nifti_layout one{1, 348, 344, {40, K::i16}, {56, K::f32}, {68, K::i16}, {70, K::i16}, {72, K::i16},
                                {76, K::f32}, {108, K::f32}, {112, K::f32}, {116, K::f32}, {123, K::u8},
                                {252, K::i16}, {254, K::i16}, {256, K::f32}, {268, K::f32}, {280, K::f32}, 148, 328};
  static const Nifti_layout two{2, 540, 4, {16, K::i64}, {80, K::f64}, {504, K::i32}, {12, K::i16}, {14, K::i16},
                                {104, K::f64}, {168, K::i64}, {176, K::f64}, {184, K::f64}, {500, K::i32},
                                {344, K::i32}, {348, K::i32}, {352, K::f64}, {376, K::f64}, {400, K::f64}, 240, 508};
  return version == 2 ? two : one;
}

constexpr std::size_t nifti_descrip_bytes = 80, nifti_intent_name_bytes = 16;

// The version told by the first four bytes (sizeof_hdr, 348 or 540, in
// either byte order), 0 when they are neither; `big` says the order.
inline int nifti_version_of(const unsigned char* p, bool& big)
{
  for(bool b : {false, true}) {
    const std::int32_t n = load_in_order<std::int32_t>(p, b);
    if(n == 348 || n == 540) {
      big = b;
      return n == 348 ? 1 : 2;
    }
  }
  return 0;
}

// A header's bytes read through its layout and byte order.
class Nifti_reader_fields
{
public:
  Nifti_reader_fields(const unsigned char* bytes, const Nifti_layout& layout, bool big)
    : p_(bytes), layout_(layout), big_(big)
  {}

  const Nifti_layout& layout() const { return layout_; }

  std::int64_t integer(Nifti_field f, int i = 0) const
  {
    const unsigned char* q = p_ + f.offset + std::size_t(i) * nifti_kind_size(f.kind);
    switch(f.kind) {
    case Nifti_kind::u8: return *q;
    case Nifti_kind::i16: return load_in_order<std::int16_t>(q, big_);
    case Nifti_kind::i32: return load_in_order<std::int32_t>(q, big_);
    case Nifti_kind::i64: return load_in_order<std::int64_t>(q, big_);
    default: return std::int64_t(real(f, i));
    }
  }

  double real(Nifti_field f, int i = 0) const
  {
    const unsigned char* q = p_ + f.offset + std::size_t(i) * nifti_kind_size(f.kind);
    if(f.kind == Nifti_kind::f32)
      return double(load_in_order<float>(q, big_));
    if(f.kind == Nifti_kind::f64)
      return load_in_order<double>(q, big_);
    return double(integer(f, i));
  }

  // A NUL-padded text field: its characters before the first NUL.
  std::string text(std::uint16_t offset, std::size_t n) const
  {
    const char* s = reinterpret_cast<const char*>(p_ + offset);
    return std::string(s, std::find(s, s + n, '\0'));
  }

private:
  const unsigned char* p_;
  const Nifti_layout& layout_;
  bool big_;
};

// A header being written, little-endian, through the layout of its version.
class Nifti_writer_fields
{
public:
  explicit Nifti_writer_fields(const Nifti_layout& layout) : layout_(layout), bytes_(layout.header_bytes, 0)
  {
    store_in_order<std::int32_t>(bytes_.data(), std::int32_t(layout.header_bytes), false);
  }

  const Nifti_layout& layout() const { return layout_; }
  std::vector<unsigned char>& bytes() { return bytes_; }

  // `value` converted to the field's kind (the caller checks the range).
  void put(Nifti_field f, double value, int i = 0)
  {
    unsigned char* q = bytes_.data() + f.offset + std::size_t(i) * nifti_kind_size(f.kind);
    switch(f.kind) {
    case Nifti_kind::u8: *q = static_cast<unsigned char>(value); break;
    case Nifti_kind::i16: store_in_order(q, std::int16_t(value), false); break;
    case Nifti_kind::i32: store_in_order(q, std::int32_t(value), false); break;
    case Nifti_kind::i64: store_in_order(q, std::int64_t(value), false); break;
    case Nifti_kind::f32: store_in_order(q, float(value), false); break;
    case Nifti_kind::f64: store_in_order(q, value, false); break;
    }
  }

  // At most n - 1 characters, NUL-padded.
  void put_text(std::uint16_t offset, std::size_t n, const std::string& s)
  {
    std::copy_n(s.begin(), std::min(s.size(), n - 1), bytes_.begin() + offset);
  }

private:
  const Nifti_layout& layout_;
  std::vector<unsigned char> bytes_;
};

// The name of `path` without its extension and a `.gz` after it, and that
// extension, lowercase: ("a/b", ".nii") for "a/b.nii.gz".
inline std::pair<std::string, std::string> nifti_stem(const std::string& path)
{
  std::string stem = path;
  if(lower_extension(stem) == ".gz")
    stem.resize(stem.size() - 3);
  const std::string ext = lower_extension(stem);
  stem.resize(stem.size() - ext.size());
  return {stem, ext};
}

// The NIfTI data type codes of the scalar sample types.
struct Nifti_datatype
{
  int code;
  Sample_type type;
};

inline const std::array<Nifti_datatype, 10>& nifti_datatypes()
{
  static const std::array<Nifti_datatype, 10> table{{{2, Sample_type::uint8},     {256, Sample_type::int8},
                                                     {4, Sample_type::int16},     {512, Sample_type::uint16},
                                                     {8, Sample_type::int32},     {768, Sample_type::uint32},
                                                     {1024, Sample_type::int64},  {1280, Sample_type::uint64},
                                                     {16, Sample_type::float32},  {64, Sample_type::float64}}};
  return table;
}

inline std::optional<Sample_type> nifti_sample_type(std::int64_t code)
{
  for(const Nifti_datatype& d : nifti_datatypes())
    if(d.code == code)
      return d.type;
  return std::nullopt;
}

inline int nifti_datatype_code(Sample_type t)
{
  for(const Nifti_datatype& d : nifti_datatypes())
    if(d.type == t)
      return d.code;
  return 0;
}

// Why a data type code that is not a scalar type is refused.
inline std::string nifti_unsupported_datatype(std::int64_t code)
{
  const std::string c = "datatype " + std::to_string(code);
  switch(code) {
  case 0: return c + " (unknown) is not a data type";
  case 1: return c + " (1-bit binary) is not supported";
  case 32: case 1792: case 2048: return c + " (complex) is not supported: one real scalar per voxel expected";
  case 128: case 2304: return c + " (RGB) is not supported: one scalar per voxel expected";
  case 1536: return c + " (float128) is not supported";
  default: return c + " is not a NIfTI data type";
  }
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_NIFTI_HEADER_H
