// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// VTK XML image data writer (`.vti`): one piece, the point data's active
// scalars appended raw, uncompressed or in zlib blocks (vtkZLibDataCompressor,
// UInt64 headers); Origin, Spacing and Direction.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_VTI_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_VTI_H

#include <CGAL/Topological_simplification/shapes/io/internal/volume_writing.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// The samples as VTK's zlib blocks: the block table (count, block size, size
// of the last block, each block's compressed size) and the blocks.
inline std::vector<unsigned char> vti_blocks(const std::string& path, const Scalar_volume& v, const Sample_layout& l)
{
  const std::size_t block_size = std::size_t(1) << 16;
  const std::uint64_t total = v.number_of_voxels() * sample_type_size(l.type);
  std::vector<std::uint64_t> table{(total + block_size - 1) / block_size, block_size, total % block_size};
  std::vector<unsigned char> blocks, block;
  block.reserve(block_size);
  auto flush = [&] {
    const std::vector<unsigned char> z = deflated(path, block.data(), block.size());
    table.push_back(z.size());
    blocks.insert(blocks.end(), z.begin(), z.end());
    block.clear();
  };
  write_samples(v, l.type, l.order, [&](const unsigned char* p, std::size_t n) {
    while(n > 0) {
      const std::size_t k = std::min(n, block_size - block.size());
      block.insert(block.end(), p, p + k);
      p += k;
      n -= k;
      if(block.size() == block_size)
        flush();
    }
  });
  if(!block.empty())
    flush();
  std::vector<unsigned char> out(8 * table.size());
  for(std::size_t i = 0; i < table.size(); ++i)
    store_in_order(out.data() + 8 * i, table[i], false);
  out.insert(out.end(), blocks.begin(), blocks.end());
  return out;
}

inline Volume_write_report write_vti(const std::string& path, const Scalar_volume& v, const Volume_write_options& o)
{
  Volume_write_report r;
  const bool zlib = compressed(o);
  static const char* names[] = {"Int8",  "UInt8",  "Int16", "UInt16",  "Int32",  "UInt32",
                                "Int64", "UInt64", "",      "Float32", "Float64"};
  const Sample_layout l{choose_sample_type(path, v, o, all_but_float16(), "VTK XML")};
  r.type = l.type;
  std::string extent;
  for(std::size_t a = 0; a < 3; ++a)
    extent += std::string(a ? " " : "") + "0 " + std::to_string(v.size[a] - 1);
  std::string x = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                  "header_type=\"UInt64\"" +
                  std::string(zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n  <ImageData WholeExtent=\"" +
                  extent + "\" Origin=\"" + numbers_text(v.origin.data(), 3) + "\" Spacing=\"" +
                  numbers_text(v.spacing.data(), 3) + "\" Direction=\"" + numbers_text(v.direction.data(), 9) +
                  "\">\n    <Piece Extent=\"" + extent + "\">\n      <PointData Scalars=\"values\">\n"
                  "        <DataArray type=\"" + names[int(l.type)] +
                  "\" Name=\"values\" format=\"appended\" offset=\"0\"/>\n      </PointData>\n    </Piece>\n"
                  "  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _";
  write_header_and_samples(r, path, x, path, [&](Output_file& f) {
    if(zlib) {
      const std::vector<unsigned char> b = vti_blocks(path, v, l);
      f.write(b.data(), b.size());
    } else {
      unsigned char count[8];
      store_in_order(count, std::uint64_t(v.number_of_voxels() * sample_type_size(l.type)), false);
      f.write(count, 8);
      write_payload(f, v, l, false);
    }
    f.write("\n  </AppendedData>\n</VTKFile>\n");
  });
  return r;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_VTI_H
