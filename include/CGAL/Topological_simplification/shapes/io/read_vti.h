// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// VTK XML image data reader (`.vti`, what ParaView and VTK write): the XML
// structure through Boost.PropertyTree; the data inline (ascii, or binary
// base64) or appended (raw or base64), uncompressed or zlib-compressed in
// blocks, with 32- or 64-bit headers, either byte order, one or several
// pieces. Appended raw data is not XML, so only the part of the file before
// it goes to the XML parser and the data is read from the file at its offset.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTI_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTI_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_io_support.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <array>
#include <optional>
#include <istream>
#include <streambuf>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace volume_io {

using Ptree = boost::property_tree::ptree;

inline std::optional<std::string> xml_attribute(const Ptree& node, const char* name)
{
  if(const auto a = node.get_child_optional(std::string("<xmlattr>.") + name))
    return a->data();
  return std::nullopt;
}

// The names VTK writes and reads (exact case).
inline std::optional<Sample_type> vti_type(const std::string& t)
{
  if(t == "Int8") return Sample_type::int8;
  if(t == "UInt8") return Sample_type::uint8;
  if(t == "Int16") return Sample_type::int16;
  if(t == "UInt16") return Sample_type::uint16;
  if(t == "Int32") return Sample_type::int32;
  if(t == "UInt32") return Sample_type::uint32;
  if(t == "Int64") return Sample_type::int64;
  if(t == "UInt64") return Sample_type::uint64;
  if(t == "Float32") return Sample_type::float32;
  if(t == "Float64") return Sample_type::float64;
  return std::nullopt;
}

// Base64 text from `begin` to `end` (whitespace skipped). VTK encodes the
// header of compressed data and the blocks as two streams, each with its own
// padding, so a quantum that ends in '=' may be followed by another stream
// (uncompressed data is one stream).
// Stops at the first character that is neither base64 nor whitespace (the
// end of an appended section).
inline std::vector<unsigned char> decode_base64(const Input_file& f, const char* begin, const char* end,
                                                const std::string& what)
{
  // 0-63 a digit, 64 '=', 65 blank, 66 anything else.
  struct Table
  {
    unsigned char v[256];
    Table()
    {
      for(int c = 0; c < 256; ++c)
        v[c] = 66;
      for(int i = 0; i < 26; ++i) {
        v['A' + i] = static_cast<unsigned char>(i);
        v['a' + i] = static_cast<unsigned char>(26 + i);
      }
      for(int i = 0; i < 10; ++i)
        v['0' + i] = static_cast<unsigned char>(52 + i);
      v[int('+')] = 62;
      v[int('/')] = 63;
      v[int('=')] = 64;
      for(char c : {' ', '\n', '\r', '\t'})
        v[static_cast<unsigned char>(c)] = 65;
    }
  };
  static const Table table;
  std::vector<unsigned char> out(std::size_t(end - begin) / 4 * 3 + 3);
  std::size_t o = 0;
  unsigned quantum[4];
  int have = 0;
  for(const char* p = begin; p < end; ++p) {
    const unsigned v = table.v[static_cast<unsigned char>(*p)];
    if(v >= 65) {
      if(v == 65)
        continue;
      break;
    }
    quantum[have++] = v;
    if(have < 4)
      continue;
    have = 0;
    if(quantum[3] < 64) { // the common case: no padding
      const unsigned w = (quantum[0] << 18) | (quantum[1] << 12) | (quantum[2] << 6) | quantum[3];
      if((quantum[0] | quantum[1] | quantum[2]) >= 64)
        f.fail(what + ": misplaced '=' in the base64 data");
      out[o++] = static_cast<unsigned char>(w >> 16);
      out[o++] = static_cast<unsigned char>(w >> 8);
      out[o++] = static_cast<unsigned char>(w);
      continue;
    }
    if(quantum[0] == 64 || quantum[1] == 64)
      f.fail(what + ": misplaced '=' in the base64 data");
    out[o++] = static_cast<unsigned char>((quantum[0] << 2) | (quantum[1] >> 4));
    if(quantum[2] != 64)
      out[o++] = static_cast<unsigned char>(((quantum[1] & 15) << 4) | (quantum[2] >> 2));
  }
  if(have != 0)
    f.fail(what + ": the base64 data ends in the middle of a group of 4 characters");
  out.resize(o);
  return out;
}

// The bytes of one DataArray: decoded base64 in memory, or a range of the
// file (appended raw data), read as needed.
class Vti_bytes
{
public:
  explicit Vti_bytes(std::vector<unsigned char> bytes) : memory_(std::move(bytes)) {}
  Vti_bytes(Input_file& file, std::uint64_t offset) : file_(&file), position_(offset) {}

  // The next `n` bytes into `out`.
  void take(std::uint64_t n, std::vector<unsigned char>& out, const Input_file& f, const std::string& what)
  {
    if(file_) {
      file_->read_exact(position_, n, out, what.c_str());
      position_ += n;
      return;
    }
    if(n > memory_.size() - position_)
      f.fail(what + " is truncated: " + std::to_string(n) + " bytes expected, " +
             std::to_string(memory_.size() - position_) + " found");
    out.assign(memory_.begin() + std::ptrdiff_t(position_), memory_.begin() + std::ptrdiff_t(position_ + n));
    position_ += n;
  }

private:
  std::vector<unsigned char> memory_;
  Input_file* file_ = nullptr;
  std::uint64_t position_ = 0;
};

struct Vti_layout
{
  Byte_order order = Byte_order::little;
  int header_bytes = 4; // UInt32 or UInt64
  bool compressed = false;
};

inline std::uint64_t vti_word(const unsigned char* p, const Vti_layout& l)
{
  const bool swap = (l.order == Byte_order::little) != host_is_little_endian();
  return l.header_bytes == 8 ? load_sample<std::uint64_t>(p, swap) : load_sample<std::uint32_t>(p, swap);
}

// The `expected` bytes of samples of one DataArray after its header: one
// byte count when uncompressed; block count, block size, size of the last
// block and each block's compressed size when compressed, then the blocks,
// each a zlib stream.
inline std::vector<unsigned char> vti_samples(const Input_file& f, Vti_bytes& in, const Vti_layout& l,
                                              std::uint64_t expected, const std::string& what)
{
  std::vector<unsigned char> head, out;
  const int w = l.header_bytes;
  if(!l.compressed) {
    in.take(std::uint64_t(w), head, f, what + " header");
    const std::uint64_t n = vti_word(head.data(), l);
    if(n != expected)
      f.fail(what + ": its header says " + std::to_string(n) + " bytes, " + std::to_string(expected) +
             " expected for its extent and type");
    in.take(n, out, f, what);
    return out;
  }
  in.take(3 * std::uint64_t(w), head, f, what + " compression header");
  const std::uint64_t blocks = vti_word(head.data(), l), block = vti_word(head.data() + w, l),
                      last = vti_word(head.data() + 2 * w, l);
  std::uint64_t total = 0;
  if(blocks > 0) {
    const std::uint64_t last_size = last == 0 ? block : last;
    if(block == 0 || last_size > block || __builtin_mul_overflow(blocks - 1, block, &total) ||
       __builtin_add_overflow(total, last_size, &total))
      f.fail(what + ": inconsistent compression header (" + std::to_string(blocks) + " blocks of " +
             std::to_string(block) + " bytes, the last of " + std::to_string(last) + ")");
  }
  if(total != expected)
    f.fail(what + ": its compression header says " + std::to_string(total) + " bytes, " +
           std::to_string(expected) + " expected for its extent and type");
  std::vector<unsigned char> sizes;
  if(blocks > (std::uint64_t(1) << 40) / std::uint64_t(w))
    f.fail(what + ": " + std::to_string(blocks) + " compressed blocks is not plausible");
  in.take(blocks * std::uint64_t(w), sizes, f, what + " compression header");
  out.reserve(std::size_t(expected));
  std::vector<unsigned char> z;
  for(std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t zn = vti_word(sizes.data() + b * std::uint64_t(w), l);
    const std::uint64_t n = b + 1 < blocks ? block : expected - (blocks - 1) * block;
    in.take(zn, z, f, what + " block " + std::to_string(b));
    inflate_stream(f, z.data(), z.size(), 0, n,
                   [&](const unsigned char* data, std::size_t k) { out.insert(out.end(), data, data + k); });
  }
  return out;
}

inline std::string extent_string(const std::array<std::int64_t, 6>& e)
{
  std::string s;
  for(int i = 0; i < 6; ++i)
    s += (i ? " " : "'") + std::to_string(e[std::size_t(i)]);
  return s + "'";
}

// Integers of an Extent attribute: x0 x1 y0 y1 z0 z1, each pair increasing.
inline std::array<std::int64_t, 6> vti_extent(const Input_file& f, const std::string& text, const std::string& what)
{
  const std::vector<std::int64_t> e = parse_list(f, words(text), 6, what, parse_i64);
  std::array<std::int64_t, 6> r;
  for(int i = 0; i < 6; ++i)
    r[std::size_t(i)] = e[std::size_t(i)];
  const std::int64_t limit = std::int64_t(1) << 62; // differences stay in range
  for(int a = 0; a < 3; ++a) {
    if(r[std::size_t(2 * a + 1)] < r[std::size_t(2 * a)])
      f.fail(what + " " + shown(text) + ": the end along axis " + std::to_string(a) + " is below its start");
    if(r[std::size_t(2 * a)] < -limit || r[std::size_t(2 * a + 1)] > limit)
      f.fail(what + " " + shown(text) + ": an index beyond +-2^62");
  }
  return r;
}

} // namespace volume_io
} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a VTK XML image data file (`.vti`, `type="ImageData"`): `WholeExtent`, `Origin`,
/// `Spacing`, `Direction` (the `direction` of the volume: a row-major matrix whose column `a`
/// is the direction of index axis `a`), and one or several
/// `Piece`s placed by their `Extent`. The array read is the point data's active scalars
/// (`PointData Scalars="name"`), else its first one-component array; a file with cell data
/// only gives one sample per cell, at the cell centres. Every encoding VTK writes: `ascii`,
/// `binary` (base64, inline) and `appended` (`raw` or `base64`), uncompressed or compressed
/// with `vtkZLibDataCompressor` (any block size), `header_type` UInt32 or UInt64, `byte_order`
/// LittleEndian or BigEndian. Types Int8 to UInt64, Float32, Float64.
///
/// \throws Volume_read_error on malformed XML, another dataset type, another compressor
/// (LZ4, LZMA), an array of several components, pieces that do not cover the whole extent,
/// sizes that disagree with the extent, truncated or corrupt data, NaN or infinite values.
inline Scalar_volume read_vti(const std::string& path, const Volume_read_options& options = {})
{
  using namespace internal::volume_io;
  Input_file file(path);

  // The XML: the file up to the opening tag of AppendedData, if any (its raw
  // bytes follow a '_' and are not XML), closed again so that it parses.
  std::string xml;
  std::uint64_t appended_start = 0, appended_end = 0;
  bool appended_base64 = false;
  {
    const std::string tag = "<AppendedData";
    std::uint64_t found = file.size();
    std::string prefix;
    prefix.reserve(std::size_t(std::min<std::uint64_t>(file.size(), std::uint64_t(1) << 26)));
    for(std::uint64_t at = 0; at < file.size() && found == file.size();) {
      const std::string chunk = file.read_prefix(io_chunk_bytes, at);
      prefix += chunk;
      const std::size_t from = prefix.size() > chunk.size() + tag.size() ? prefix.size() - chunk.size() - tag.size() : 0;
      const std::size_t p = prefix.find(tag, from);
      if(p != std::string::npos)
        found = p;
      at += chunk.size();
    }
    if(found == file.size()) {
      xml = std::move(prefix);
    } else {
      // The tag's '>' and the '_' after it may lie in the next chunk.
      auto more = [&]() {
        const std::string chunk = file.read_prefix(io_chunk_bytes, prefix.size());
        prefix += chunk;
        return !chunk.empty();
      };
      std::size_t close;
      while((close = prefix.find('>', std::size_t(found))) == std::string::npos)
        if(!more())
          file.fail("the AppendedData tag is not closed");
      if(prefix[close - 1] == '/') { // <AppendedData/>: no data
        xml = prefix.substr(0, close + 1) + "</VTKFile>";
      } else {
        std::size_t underscore = close + 1;
        for(;;) {
          while(underscore < prefix.size() && std::isspace(static_cast<unsigned char>(prefix[underscore])))
            ++underscore;
          if(underscore < prefix.size() || !more())
            break;
        }
        if(underscore >= prefix.size() || prefix[underscore] != '_')
          file.fail("AppendedData: the data does not start with '_'");
        appended_start = underscore + 1;
        appended_end = file.size();
        xml = prefix.substr(0, close + 1) + "</AppendedData></VTKFile>";
      }
    }
  }
  Ptree tree;
  try {
    // Read from the string itself: the parser copies it once into its own
    // buffer, an istringstream would add a second copy.
    struct View : std::streambuf
    {
      explicit View(std::string& s) { setg(&s[0], &s[0], &s[0] + s.size()); }
    } view(xml);
    std::istream in(&view);
    boost::property_tree::read_xml(in, tree);
  } catch(const boost::property_tree::xml_parser_error& e) {
    file.fail("malformed XML: " + e.message() + " at line " + std::to_string(e.line()));
  }
  std::string().swap(xml);
  const auto root = tree.get_child_optional("VTKFile");
  if(!root)
    file.fail("not a VTK XML file: no VTKFile element");
  const std::string type = xml_attribute(*root, "type").value_or("");
  if(type != "ImageData")
    file.fail("VTKFile type " + shown(type) + " is not supported (ImageData expected)");
  Vti_layout layout;
  layout.order = host_is_little_endian() ? Byte_order::little : Byte_order::big; // as VTK without byte_order
  if(const auto bo = xml_attribute(*root, "byte_order")) {
    if(*bo == "BigEndian")
      layout.order = Byte_order::big;
    else if(*bo == "LittleEndian")
      layout.order = Byte_order::little;
    else
      file.fail("byte_order " + shown(*bo) + " is not LittleEndian or BigEndian");
  }
  if(const auto ht = xml_attribute(*root, "header_type")) {
    if(*ht == "UInt64")
      layout.header_bytes = 8;
    else if(*ht != "UInt32")
      file.fail("header_type " + shown(*ht) + " is not UInt32 or UInt64");
  }
  if(const auto c = xml_attribute(*root, "compressor")) {
    if(*c == "vtkZLibDataCompressor")
      layout.compressed = true;
    else if(!c->empty())
      file.fail("compressor " + shown(*c) + " is not supported (vtkZLibDataCompressor or none); save the file "
                                            "with zlib compression or without compression");
  }
  if(appended_start > 0) {
    const auto section = root->get_child_optional("AppendedData");
    if(!section)
      file.fail("the AppendedData element is not inside VTKFile");
    const std::string encoding = xml_attribute(*section, "encoding").value_or("");
    appended_base64 = encoding == "base64";
    if(!appended_base64 && encoding != "raw")
      file.fail("AppendedData: encoding " + shown(encoding) + " is not supported (raw or base64)");
  }
  const auto image = root->get_child_optional("ImageData");
  if(!image)
    file.fail("no ImageData element");
  const auto whole_text = xml_attribute(*image, "WholeExtent");
  if(!whole_text)
    file.fail("ImageData has no WholeExtent");
  const std::array<std::int64_t, 6> whole = vti_extent(file, *whole_text, "WholeExtent");
  std::array<double, 3> spacing{{1, 1, 1}}, origin{{0, 0, 0}};
  if(const auto s = xml_attribute(*image, "Spacing")) {
    const std::vector<double> v = parse_list(file, words(*s), 3, "Spacing", parse_finite);
    std::copy(v.begin(), v.end(), spacing.begin());
  }
  if(const auto o = xml_attribute(*image, "Origin")) {
    const std::vector<double> v = parse_list(file, words(*o), 3, "Origin", parse_finite);
    std::copy(v.begin(), v.end(), origin.begin());
  }
  // Direction: a row-major 3x3 matrix whose column a is the direction of
  // index axis a (VTK 9); point = Origin + Direction (Spacing * index).
  std::array<double, 9> direction{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  if(const auto d = xml_attribute(*image, "Direction")) {
    const std::vector<double> v = parse_list(file, words(*d), 9, "Direction", parse_finite);
    std::copy(v.begin(), v.end(), direction.begin());
  }

  // The pieces, and in each the array: the same kind (point or cell data)
  // and name throughout, chosen in the first piece.
  struct Piece
  {
    std::array<std::int64_t, 6> extent;
    const Ptree* array;
  };
  std::vector<Piece> pieces;
  bool cells = false;
  std::string name;
  for(const auto& child : *image) {
    if(child.first != "Piece")
      continue;
    const Ptree& piece = child.second;
    const auto extent_text = xml_attribute(piece, "Extent");
    if(!extent_text)
      file.fail("Piece " + std::to_string(pieces.size()) + " has no Extent");
    const std::array<std::int64_t, 6> e = vti_extent(file, *extent_text, "Piece Extent");
    for(int i = 0; i < 3; ++i)
      if(e[std::size_t(2 * i)] < whole[std::size_t(2 * i)] || e[std::size_t(2 * i + 1)] > whole[std::size_t(2 * i + 1)])
        file.fail("Piece Extent " + shown(*extent_text) + " is not inside the WholeExtent " + shown(*whole_text));
    auto find_array = [&](const char* group, bool by_active) -> const Ptree* {
      const auto g = piece.get_child_optional(group);
      if(!g)
        return nullptr;
      const std::string active = by_active ? xml_attribute(*g, "Scalars").value_or("") : name;
      for(const auto& a : *g) {
        if(a.first != "DataArray")
          continue;
        const std::string n = xml_attribute(a.second, "Name").value_or("");
        const std::string comps = xml_attribute(a.second, "NumberOfComponents").value_or("1");
        if(!active.empty() ? n == active : comps == "1")
          return &a.second;
      }
      if(!active.empty())
        file.fail(std::string(group) + ": no DataArray named " + shown(active));
      return nullptr;
    };
    const Ptree* array = nullptr;
    if(pieces.empty()) {
      array = find_array("PointData", true);
      if(!array) {
        array = find_array("CellData", true);
        cells = array != nullptr;
      }
      if(!array)
        file.fail("no one-component DataArray in the PointData or CellData of the first Piece");
      name = xml_attribute(*array, "Name").value_or("");
    } else {
      array = find_array(cells ? "CellData" : "PointData", false);
      if(!array)
        file.fail("Piece " + std::to_string(pieces.size()) + " has no array " + shown(name));
    }
    pieces.push_back({e, array});
  }
  if(pieces.empty())
    file.fail("ImageData has no Piece");
  // The offsets of every appended array, where each one's base64 text ends.
  std::vector<std::uint64_t> offsets;
  for(const auto& child : *image)
    if(child.first == "Piece")
      for(const auto& group : child.second)
        for(const auto& a : group.second)
          if(a.first == "DataArray") {
            std::uint64_t x = 0;
            if(to_u64(xml_attribute(a.second, "offset").value_or(""), x))
              offsets.push_back(x);
          }

  // Samples per axis: points, or cells (an axis along which the whole
  // extent is flat keeps one; a piece flat along another axis has no cell).
  auto counts = [&](const std::array<std::int64_t, 6>& e) {
    std::vector<std::uint64_t> n(3);
    for(int a = 0; a < 3; ++a) {
      const std::uint64_t span = std::uint64_t(e[std::size_t(2 * a + 1)] - e[std::size_t(2 * a)]);
      const bool flat_whole = whole[std::size_t(2 * a + 1)] == whole[std::size_t(2 * a)];
      if(cells && span == 0 && !flat_whole)
        file.fail("Piece Extent " + extent_string(e) + " is flat along axis " + std::to_string(a) +
                  ": no cells there");
      n[std::size_t(a)] = cells ? std::max<std::uint64_t>(span, 1) : span + 1;
    }
    return n;
  };
  const std::string type_name = xml_attribute(*pieces[0].array, "type").value_or("");
  const std::optional<Sample_type> sample = vti_type(type_name);
  if(!sample)
    file.fail("DataArray " + shown(name) + ": type " + shown(type_name) + " is not supported");
  const Grid grid = check_grid(file, counts(whole), *sample, options);
  Scalar_volume v = make_volume(grid, *sample);
  // One piece over the whole extent (the usual file): its samples are the
  // volume's; otherwise each piece is copied in and the coverage checked.
  const bool whole_piece = pieces.size() == 1 && pieces[0].extent == whole;
  std::vector<char> covered(whole_piece ? 0 : std::size_t(grid.points), 0);

  std::vector<double> values;
  for(std::size_t k = 0; k < pieces.size(); ++k) {
    const Ptree& a = *pieces[k].array;
    const std::string what = "DataArray " + shown(name) + (pieces.size() > 1 ? " of Piece " + std::to_string(k) : "");
    if(xml_attribute(a, "NumberOfComponents").value_or("1") != "1")
      file.fail(what + " has " + *xml_attribute(a, "NumberOfComponents") + " components (1 expected)");
    if(xml_attribute(a, "type").value_or("") != type_name)
      file.fail(what + " is of type " + shown(xml_attribute(a, "type").value_or("")) + ", not " + type_name +
                " as in the first Piece");
    const std::vector<std::uint64_t> n = counts(pieces[k].extent);
    const std::uint64_t points = n[0] * n[1] * n[2];
    for(int a = 0; a < 3; ++a) // inside the volume (checked for points by the extents already)
      if(std::uint64_t(pieces[k].extent[std::size_t(2 * a)] - whole[std::size_t(2 * a)]) + n[std::size_t(a)] >
         v.size[std::size_t(a)])
        file.fail(what + ": its extent " + extent_string(pieces[k].extent) + " reaches beyond the WholeExtent");
    if(whole_piece)
      values.swap(v.values);
    values.resize(std::size_t(points));
    const std::string format = xml_attribute(a, "format").value_or("");
    if(format == "ascii") {
      const std::string& text = a.data();
      std::uint64_t found = 0;
      for(std::size_t i = 0; i < text.size();) {
        while(i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
          ++i;
        if(i < text.size())
          ++found;
        while(i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])))
          ++i;
      }
      if(found != points)
        file.fail(what + ": " + std::to_string(found) + " values, " + std::to_string(points) +
                  " expected for its extent");
      const std::size_t bad = decode_text_samples(file, text, 0, values.size(), *sample, values.data());
      if(bad < values.size())
        file.fail(what + ": value " + std::to_string(bad) + " is NaN or infinite");
    } else {
      std::optional<Vti_bytes> bytes;
      if(format == "binary") {
        const std::string& text = a.data();
        bytes.emplace(decode_base64(file, text.data(), text.data() + text.size(), what));
      } else if(format == "appended") {
        if(appended_start == 0)
          file.fail(what + " is appended but the file has no AppendedData");
        const std::uint64_t offset = parse_u64(file, xml_attribute(a, "offset").value_or(""), what + " offset");
        const std::uint64_t section = appended_end - appended_start;
        if(offset >= section)
          file.fail(what + ": offset " + std::to_string(offset) + " is beyond the end of the file");
        if(appended_base64) {
          // Up to the next array's offset (or the end of the section).
          std::uint64_t next = section;
          for(const std::uint64_t x : offsets)
            if(x > offset)
              next = std::min(next, x);
          std::vector<unsigned char> text;
          file.read_exact(appended_start + offset, next - offset, text, "appended data");
          const char* t = reinterpret_cast<const char*>(text.data());
          bytes.emplace(decode_base64(file, t, t + text.size(), what));
        } else
          bytes.emplace(file, appended_start + offset);
      } else
        file.fail(what + ": format " + shown(format) + " is not supported (ascii, binary or appended)");
      const std::vector<unsigned char> raw =
        vti_samples(file, *bytes, layout, points * sample_type_size(*sample), what);
      const std::size_t bad = decode_samples(raw.data(), values.size(), *sample, layout.order, values.data());
      if(bad < values.size())
        file.fail(what + ": value " + std::to_string(bad) + " is NaN or infinite");
    }
    if(whole_piece) {
      values.swap(v.values);
      continue;
    }
    // Into the whole extent (x fastest).
    const std::array<std::int64_t, 6>& e = pieces[k].extent;
    std::size_t i = 0;
    for(std::uint64_t z = 0; z < n[2]; ++z)
      for(std::uint64_t y = 0; y < n[1]; ++y) {
        const std::size_t row = v.index(std::uint64_t(e[0] - whole[0]), std::uint64_t(e[2] - whole[2]) + y,
                                        std::uint64_t(e[4] - whole[4]) + z);
        std::copy(values.begin() + std::ptrdiff_t(i), values.begin() + std::ptrdiff_t(i + n[0]),
                  v.values.begin() + std::ptrdiff_t(row));
        if(!covered.empty())
          std::fill(covered.begin() + std::ptrdiff_t(row), covered.begin() + std::ptrdiff_t(row + n[0]), 1);
        i += std::size_t(n[0]);
      }
  }
  for(std::size_t p = 0; p < covered.size(); ++p)
    if(!covered[p])
      file.fail("the Pieces do not cover the WholeExtent " + shown(*whole_text) + ": sample " + std::to_string(p) +
                " is in none");
  // Point (i, j, k) of the extent is at Origin + Direction (Spacing *
  // index); a cell sample at the centre of its cell.
  std::array<std::array<double, 3>, 3> axes;
  std::array<double, 3> first = origin;
  for(std::size_t a = 0; a < 3; ++a) {
    const bool flat = whole[2 * a + 1] == whole[2 * a];
    const double start = double(whole[2 * a]) + (cells && !flat ? 0.5 : 0.0);
    for(std::size_t c = 0; c < 3; ++c) {
      axes[a][c] = spacing[a] * direction[3 * c + a];
      first[c] += start * axes[a][c];
    }
  }
  set_geometry(file, v, axes, first);
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTI_H
