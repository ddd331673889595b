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
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/header_fields.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/sample_decoding.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/internal/vti_arrays.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <istream>
#include <optional>
#include <streambuf>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace io {

using Ptree = boost::property_tree::ptree;

inline std::optional<std::string> xml_attribute(const Ptree& node, const char* name)
{
  if(const auto a = node.get_child_optional(std::string("<xmlattr>.") + name))
    return a->data();
  return std::nullopt;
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

// Reads a .vti file in named steps: the XML (cut before appended raw data),
// the file's data layout, the image's frame, its pieces, then each piece's
// array into the volume.
class Vti_reader
{
public:
  Vti_reader(const std::string& path, const Volume_read_options& options) : file_(path), options_(options) {}

  Scalar_volume operator()()
  {
    parse_xml(xml_text());
    read_layout();
    read_frame();
    find_pieces();
    find_appended_offsets();
    const std::string type_name = xml_attribute(*pieces_[0].array, "type").value_or("");
    // The names VTK writes and reads (exact case).
    static const Type_spelling types[] = {
      {"Int8", Sample_type::int8},     {"UInt8", Sample_type::uint8},   {"Int16", Sample_type::int16},
      {"UInt16", Sample_type::uint16}, {"Int32", Sample_type::int32},   {"UInt32", Sample_type::uint32},
      {"Int64", Sample_type::int64},   {"UInt64", Sample_type::uint64}, {"Float32", Sample_type::float32},
      {"Float64", Sample_type::float64}};
    const std::optional<Sample_type> sample = spelled(type_name, types);
    if(!sample)
      file_.fail("DataArray " + shown(name_) + ": type " + shown(type_name) + " is not supported");
    const Grid grid = check_grid(file_, counts(whole_), *sample, options_);
    // Before allocating: no encoding stores more than a byte of samples per
    // byte of the file (ascii and base64 fewer), zlib at most 1032.
    const std::uint64_t ratio = layout_.compressed ? 1032 : 1;
    if(grid.bytes / ratio > file_.size())
      file_.fail("data is truncated: the " + std::to_string(grid.points) + " samples of the WholeExtent " +
                 shown(whole_text_) + " cannot be stored in a file of " + std::to_string(file_.size()) + " bytes");
    Scalar_volume v = make_volume(grid, *sample);
    read_pieces(v, grid, *sample, type_name);
    set_geometry(file_, v, frame());
    return v;
  }

private:
  struct Piece
  {
    std::array<std::int64_t, 6> extent;
    const Ptree* array;
  };

  // The XML: the file up to the opening tag of AppendedData, if any (its raw
  // bytes follow a '_' and are not XML), closed again so that it parses.
  std::string xml_text()
  {
    const std::string tag = "<AppendedData";
    std::uint64_t found = file_.size();
    std::string prefix;
    prefix.reserve(std::size_t(std::min<std::uint64_t>(file_.size(), std::uint64_t(1) << 26)));
    for(std::uint64_t at = 0; at < file_.size() && found == file_.size();) {
      const std::string chunk = file_.read_prefix(io_chunk_bytes, at);
      prefix += chunk;
      const std::size_t from =
        prefix.size() > chunk.size() + tag.size() ? prefix.size() - chunk.size() - tag.size() : 0;
      const std::size_t p = prefix.find(tag, from);
      if(p != std::string::npos)
        found = p;
      at += chunk.size();
    }
    if(found == file_.size())
      return prefix;
    // The tag's '>' and the '_' after it may lie in the next chunk.
    auto more = [&]() {
      const std::string chunk = file_.read_prefix(io_chunk_bytes, prefix.size());
      prefix += chunk;
      return !chunk.empty();
    };
    std::size_t close;
    while((close = prefix.find('>', std::size_t(found))) == std::string::npos)
      if(!more())
        file_.fail("the AppendedData tag is not closed");
    if(prefix[close - 1] == '/') // <AppendedData/>: no data
      return prefix.substr(0, close + 1) + "</VTKFile>";
    std::size_t underscore = close + 1;
    for(;;) {
      while(underscore < prefix.size() && std::isspace(static_cast<unsigned char>(prefix[underscore])))
        ++underscore;
      if(underscore < prefix.size() || !more())
        break;
    }
    if(underscore >= prefix.size() || prefix[underscore] != '_')
      file_.fail("AppendedData: the data does not start with '_'");
    appended_start_ = underscore + 1;
    appended_end_ = file_.size();
    return prefix.substr(0, close + 1) + "</AppendedData></VTKFile>";
  }

  // Element nesting deeper than this is refused before parsing: the parser
  // recurses once per level (a VTK file needs six).
  static constexpr int max_xml_depth = 64;

  // Fails if elements nest deeper than max_xml_depth. Comments, CDATA,
  // declarations and quoted attribute values may hold '<' and '>'.
  void check_xml_depth(const std::string& xml) const
  {
    const auto skip_past = [&](std::size_t from, const char* end) {
      const std::size_t e = xml.find(end, from);
      return e == std::string::npos ? xml.size() : e + std::strlen(end);
    };
    int depth = 0;
    for(std::size_t i = xml.find('<'); i < xml.size(); i = xml.find('<', i)) {
      if(xml.compare(i, 4, "<!--") == 0) {
        i = skip_past(i + 4, "-->");
      } else if(xml.compare(i, 9, "<![CDATA[") == 0) {
        i = skip_past(i + 9, "]]>");
      } else if(xml.compare(i, 2, "<?") == 0) {
        i = skip_past(i + 2, "?>");
      } else if(xml.compare(i, 2, "<!") == 0) {
        i = skip_past(i + 2, ">");
      } else if(xml.compare(i, 2, "</") == 0) {
        --depth;
        i = skip_past(i + 2, ">");
      } else {
        char quote = 0;
        std::size_t j = i + 1;
        for(; j < xml.size() && (quote || xml[j] != '>'); ++j)
          if(quote ? xml[j] == quote : (xml[j] == '"' || xml[j] == '\''))
            quote = quote ? 0 : xml[j];
        if(j < xml.size() && xml[j - 1] != '/' && ++depth > max_xml_depth)
          file_.fail("malformed XML: elements nest deeper than " + std::to_string(max_xml_depth) + " levels");
        i = j + 1;
      }
    }
  }

  void parse_xml(std::string xml)
  {
    check_xml_depth(xml);
    try {
      // Read from the string itself: the parser copies it once into its own
      // buffer, an istringstream would add a second copy.
      struct View : std::streambuf
      {
        explicit View(std::string& s) { setg(&s[0], &s[0], &s[0] + s.size()); }
      } view(xml);
      std::istream in(&view);
      boost::property_tree::read_xml(in, tree_);
    } catch(const boost::property_tree::xml_parser_error& e) {
      file_.fail("malformed XML: " + e.message() + " at line " + std::to_string(e.line()));
    }
  }

  // The VTKFile attributes (dataset type, byte order, header type,
  // compressor) and the encoding of the appended data.
  void read_layout()
  {
    const auto root = tree_.get_child_optional("VTKFile");
    if(!root)
      file_.fail("not a VTK XML file: no VTKFile element");
    root_ = &*root;
    const std::string type = xml_attribute(*root_, "type").value_or("");
    if(type != "ImageData")
      file_.fail("VTKFile type " + shown(type) + " is not supported (ImageData expected)");
    layout_.order = host_is_little_endian() ? Byte_order::little : Byte_order::big; // as VTK without byte_order
    if(const auto bo = xml_attribute(*root_, "byte_order")) {
      if(*bo == "BigEndian")
        layout_.order = Byte_order::big;
      else if(*bo == "LittleEndian")
        layout_.order = Byte_order::little;
      else
        file_.fail("byte_order " + shown(*bo) + " is not LittleEndian or BigEndian");
    }
    if(const auto ht = xml_attribute(*root_, "header_type")) {
      if(*ht == "UInt64")
        layout_.header_bytes = 8;
      else if(*ht != "UInt32")
        file_.fail("header_type " + shown(*ht) + " is not UInt32 or UInt64");
    }
    if(const auto c = xml_attribute(*root_, "compressor")) {
      if(*c == "vtkZLibDataCompressor")
        layout_.compressed = true;
      else if(!c->empty())
        file_.fail("compressor " + shown(*c) + " is not supported (vtkZLibDataCompressor or none); save the file "
                                               "with zlib compression or without compression");
    }
    if(appended_start_ > 0) {
      const auto section = root_->get_child_optional("AppendedData");
      if(!section)
        file_.fail("the AppendedData element is not inside VTKFile");
      const std::string encoding = xml_attribute(*section, "encoding").value_or("");
      appended_base64_ = encoding == "base64";
      if(!appended_base64_ && encoding != "raw")
        file_.fail("AppendedData: encoding " + shown(encoding) + " is not supported (raw or base64)");
    }
  }

  // WholeExtent, Spacing, Origin and Direction of the ImageData element.
  void read_frame()
  {
    const auto image = root_->get_child_optional("ImageData");
    if(!image)
      file_.fail("no ImageData element");
    image_ = &*image;
    const auto whole_text = xml_attribute(*image_, "WholeExtent");
    if(!whole_text)
      file_.fail("ImageData has no WholeExtent");
    whole_text_ = *whole_text;
    whole_ = vti_extent(file_, whole_text_, "WholeExtent");
    if(const auto s = xml_attribute(*image_, "Spacing")) {
      const std::vector<double> v = parse_list(file_, words(*s), 3, "Spacing", parse_finite);
      std::copy(v.begin(), v.end(), spacing_.begin());
    }
    if(const auto o = xml_attribute(*image_, "Origin")) {
      const std::vector<double> v = parse_list(file_, words(*o), 3, "Origin", parse_finite);
      std::copy(v.begin(), v.end(), origin_.begin());
    }
    // Direction: a row-major 3x3 matrix whose column a is the direction of
    // index axis a (VTK 9); point = Origin + Direction (Spacing * index).
    if(const auto d = xml_attribute(*image_, "Direction")) {
      const std::vector<double> v = parse_list(file_, words(*d), 9, "Direction", parse_finite);
      std::copy(v.begin(), v.end(), direction_.begin());
    }
  }

  // In `piece`'s `group` (PointData or CellData), the active scalars when
  // `by_active` (else the first one-component array), or the array of the
  // name chosen in the first piece.
  const Ptree* find_array(const Ptree& piece, const char* group, bool by_active) const
  {
    const auto g = piece.get_child_optional(group);
    if(!g)
      return nullptr;
    const std::string active = by_active ? xml_attribute(*g, "Scalars").value_or("") : name_;
    for(const auto& a : *g) {
      if(a.first != "DataArray")
        continue;
      const std::string n = xml_attribute(a.second, "Name").value_or("");
      const std::string comps = xml_attribute(a.second, "NumberOfComponents").value_or("1");
      if(!active.empty() ? n == active : comps == "1")
        return &a.second;
    }
    if(!active.empty())
      file_.fail(std::string(group) + ": no DataArray named " + shown(active));
    return nullptr;
  }

  // The pieces, and in each the array: the same kind (point or cell data)
  // and name throughout, chosen in the first piece.
  void find_pieces()
  {
    for(const auto& child : *image_) {
      if(child.first != "Piece")
        continue;
      const Ptree& piece = child.second;
      const auto extent_text = xml_attribute(piece, "Extent");
      if(!extent_text)
        file_.fail("Piece " + std::to_string(pieces_.size()) + " has no Extent");
      const std::array<std::int64_t, 6> e = vti_extent(file_, *extent_text, "Piece Extent");
      for(std::size_t i = 0; i < 3; ++i)
        if(e[2 * i] < whole_[2 * i] || e[2 * i + 1] > whole_[2 * i + 1])
          file_.fail("Piece Extent " + shown(*extent_text) + " is not inside the WholeExtent " + shown(whole_text_));
      const Ptree* array = nullptr;
      if(pieces_.empty()) {
        array = find_array(piece, "PointData", true);
        if(!array) {
          array = find_array(piece, "CellData", true);
          cells_ = array != nullptr;
        }
        if(!array)
          file_.fail("no one-component DataArray in the PointData or CellData of the first Piece");
        name_ = xml_attribute(*array, "Name").value_or("");
      } else {
        array = find_array(piece, cells_ ? "CellData" : "PointData", false);
        if(!array)
          file_.fail("Piece " + std::to_string(pieces_.size()) + " has no array " + shown(name_));
      }
      pieces_.push_back({e, array});
    }
    if(pieces_.empty())
      file_.fail("ImageData has no Piece");
  }

  // The offsets of every appended array, where each one's base64 text ends.
  void find_appended_offsets()
  {
    for(const auto& child : *image_)
      if(child.first == "Piece")
        for(const auto& group : child.second)
          for(const auto& a : group.second)
            if(a.first == "DataArray") {
              std::uint64_t x = 0;
              if(to_number(xml_attribute(a.second, "offset").value_or(""), x))
                offsets_.push_back(x);
            }
  }

  // Samples per axis: points, or cells (an axis along which the whole
  // extent is flat keeps one; a piece flat along another axis has no cell).
  std::vector<std::uint64_t> counts(const std::array<std::int64_t, 6>& e) const
  {
    std::vector<std::uint64_t> n(3);
    for(std::size_t a = 0; a < 3; ++a) {
      const std::uint64_t span = std::uint64_t(e[2 * a + 1] - e[2 * a]);
      const bool flat_whole = whole_[2 * a + 1] == whole_[2 * a];
      if(cells_ && span == 0 && !flat_whole)
        file_.fail("Piece Extent " + extent_string(e) + " is flat along axis " + std::to_string(a) +
                   ": no cells there");
      n[a] = cells_ ? std::max<std::uint64_t>(span, 1) : span + 1;
    }
    return n;
  }

  // Each piece's array into the volume. One piece over the whole extent (the
  // usual file): its samples are the volume's; otherwise each piece is copied
  // in and the coverage checked.
  void read_pieces(Scalar_volume& v, const Grid& grid, Sample_type sample, const std::string& type_name)
  {
    const bool whole_piece = pieces_.size() == 1 && pieces_[0].extent == whole_;
    std::vector<char> covered(whole_piece ? 0 : std::size_t(grid.points), 0);
    std::vector<double> values;
    for(std::size_t k = 0; k < pieces_.size(); ++k) {
      const Ptree& a = *pieces_[k].array;
      const std::string what =
        "DataArray " + shown(name_) + (pieces_.size() > 1 ? " of Piece " + std::to_string(k) : "");
      if(xml_attribute(a, "NumberOfComponents").value_or("1") != "1")
        file_.fail(what + " has " + *xml_attribute(a, "NumberOfComponents") + " components (1 expected)");
      if(xml_attribute(a, "type").value_or("") != type_name)
        file_.fail(what + " is of type " + shown(xml_attribute(a, "type").value_or("")) + ", not " + type_name +
                   " as in the first Piece");
      const std::vector<std::uint64_t> n = counts(pieces_[k].extent);
      for(std::size_t c = 0; c < 3; ++c) // inside the volume (checked for points by the extents already)
        if(std::uint64_t(pieces_[k].extent[2 * c] - whole_[2 * c]) + n[c] > v.size[c])
          file_.fail(what + ": its extent " + extent_string(pieces_[k].extent) + " reaches beyond the WholeExtent");
      if(whole_piece)
        values.swap(v.values);
      values.resize(std::size_t(n[0] * n[1] * n[2]));
      read_array(a, what, sample, values);
      if(whole_piece) {
        values.swap(v.values);
        continue;
      }
      place_piece(v, pieces_[k].extent, n, values, covered);
    }
    for(std::size_t p = 0; p < covered.size(); ++p)
      if(!covered[p])
        file_.fail("the Pieces do not cover the WholeExtent " + shown(whole_text_) + ": sample " +
                   std::to_string(p) + " is in none");
  }

  // The values of one DataArray: ascii, binary (base64) or appended.
  void read_array(const Ptree& a, const std::string& what, Sample_type sample, std::vector<double>& values)
  {
    const std::string format = xml_attribute(a, "format").value_or("");
    if(format == "ascii") {
      const std::string& text = a.data();
      const std::uint64_t found = count_words(text, white_space);
      if(found != values.size())
        file_.fail(what + ": " + std::to_string(found) + " values, " + std::to_string(values.size()) +
                   " expected for its extent");
      const std::size_t bad = decode_text_samples(file_, text, 0, values.size(), sample, values.data());
      if(bad < values.size())
        file_.fail(what + ": value " + std::to_string(bad) + " is NaN or infinite");
      return;
    }
    std::optional<Vti_bytes> bytes;
    if(format == "binary") {
      const std::string& text = a.data();
      bytes.emplace(decode_base64(file_, text.data(), text.data() + text.size(), what));
    } else if(format == "appended") {
      if(appended_start_ == 0)
        file_.fail(what + " is appended but the file has no AppendedData");
      const std::uint64_t offset = parse_u64(file_, xml_attribute(a, "offset").value_or(""), what + " offset");
      const std::uint64_t section = appended_end_ - appended_start_;
      if(offset >= section)
        file_.fail(what + ": offset " + std::to_string(offset) + " is beyond the end of the file");
      if(appended_base64_) {
        // Up to the next array's offset (or the end of the section).
        std::uint64_t next = section;
        for(const std::uint64_t x : offsets_)
          if(x > offset)
            next = std::min(next, x);
        std::vector<unsigned char> text;
        file_.read_exact(appended_start_ + offset, next - offset, text, "appended data");
        const char* t = reinterpret_cast<const char*>(text.data());
        bytes.emplace(decode_base64(file_, t, t + text.size(), what));
      } else
        bytes.emplace(file_, appended_start_ + offset);
    } else
      file_.fail(what + ": format " + shown(format) + " is not supported (ascii, binary or appended)");
    const std::vector<unsigned char> raw =
      vti_samples(file_, *bytes, layout_, values.size() * sample_type_size(sample), what);
    const std::size_t bad = decode_samples(raw.data(), values.size(), sample, layout_.order, values.data());
    if(bad < values.size())
      file_.fail(what + ": value " + std::to_string(bad) + " is NaN or infinite");
  }

  // The values of a piece of extent `e` into the whole extent (x fastest).
  void place_piece(Scalar_volume& v, const std::array<std::int64_t, 6>& e, const std::vector<std::uint64_t>& n,
                   const std::vector<double>& values, std::vector<char>& covered) const
  {
    std::size_t i = 0;
    for(std::uint64_t z = 0; z < n[2]; ++z)
      for(std::uint64_t y = 0; y < n[1]; ++y) {
        const std::size_t row = v.index(std::uint64_t(e[0] - whole_[0]), std::uint64_t(e[2] - whole_[2]) + y,
                                        std::uint64_t(e[4] - whole_[4]) + z);
        std::copy(values.begin() + std::ptrdiff_t(i), values.begin() + std::ptrdiff_t(i + n[0]),
                  v.values.begin() + std::ptrdiff_t(row));
        if(!covered.empty())
          std::fill(covered.begin() + std::ptrdiff_t(row), covered.begin() + std::ptrdiff_t(row + n[0]), 1);
        i += std::size_t(n[0]);
      }
  }

  // Point (i, j, k) of the extent is at Origin + Direction (Spacing *
  // index); a cell sample at the centre of its cell.
  Axis_frame frame() const
  {
    Axis_frame f;
    f.origin = origin_;
    for(std::size_t a = 0; a < 3; ++a) {
      const bool flat = whole_[2 * a + 1] == whole_[2 * a];
      const double start = double(whole_[2 * a]) + (cells_ && !flat ? 0.5 : 0.0);
      for(std::size_t c = 0; c < 3; ++c) {
        f.axes[a][c] = spacing_[a] * direction_[3 * c + a];
        f.origin[c] += start * f.axes[a][c];
      }
    }
    return f;
  }

  Input_file file_;
  const Volume_read_options& options_;
  Ptree tree_;
  const Ptree* root_ = nullptr;
  const Ptree* image_ = nullptr;
  Vti_layout layout_;
  std::uint64_t appended_start_ = 0, appended_end_ = 0;
  bool appended_base64_ = false;
  std::string whole_text_;
  std::array<std::int64_t, 6> whole_{};
  std::array<double, 3> spacing_{{1, 1, 1}}, origin_{{0, 0, 0}};
  std::array<double, 9> direction_{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  std::vector<Piece> pieces_;
  bool cells_ = false;
  std::string name_;
  std::vector<std::uint64_t> offsets_;
};

} // namespace io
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
  return internal::io::Vti_reader(path, options)();
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTI_H
