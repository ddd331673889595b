// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NIfTI-1 and NIfTI-2 writer: `.nii`, `.nii.gz`, `.hdr`/`.img` pairs (both
// gzip-compressed for `.hdr.gz`). The metadata of a volume read from NIfTI is
// written back unchanged while the volume's frame still agrees with it;
// otherwise, and for other volumes, a sform and qform of the volume's frame.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_NIFTI_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_NIFTI_H

#include <CGAL/Topological_simplification/shapes/io/internal/nifti_frame.h>
#include <CGAL/Topological_simplification/shapes/io/internal/nifti_header.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_writing.h>

#include <memory>
#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// A file written raw or as one gzip stream.
class Maybe_gzip_file
{
public:
  Maybe_gzip_file(const std::string& path, bool gz) : file_(path)
  {
    if(gz)
      z_ = std::make_unique<Deflate_stream>(path, true,
                                            [this](const unsigned char* p, std::size_t n) { file_.write(p, n); });
  }
  void write(const unsigned char* p, std::size_t n)
  {
    if(z_)
      z_->write(p, n);
    else
      file_.write(p, n);
  }
  void close()
  {
    if(z_)
      z_->finish();
    file_.close();
  }

private:
  Output_file file_;
  std::unique_ptr<Deflate_stream> z_;
};

// The frame of the volume in the file's index order: each axis reversed where
// it points against the metadata's axis (a reader flipped it), so that the
// file's voxels keep their order.
inline Axis_frame nifti_file_frame(const Scalar_volume& v, const Axis_frame& meta, std::array<bool, 3>& flips)
{
  Axis_frame f;
  f.origin = v.origin;
  for(std::size_t a = 0; a < 3; ++a)
    for(std::size_t c = 0; c < 3; ++c)
      f.axes[a][c] = v.direction[3 * c + a] * v.spacing[a];
  for(std::size_t a = 0; a < 3; ++a) {
    const double along = f.axes[a][0] * meta.axes[a][0] + f.axes[a][1] * meta.axes[a][1] + f.axes[a][2] * meta.axes[a][2];
    flips[a] = v.nifti && along < 0 && v.size[a] > 1;
    if(!flips[a])
      continue;
    for(std::size_t c = 0; c < 3; ++c) {
      f.origin[c] += f.axes[a][c] * double(v.size[a] - 1);
      f.axes[a][c] = -f.axes[a][c];
    }
  }
  return f;
}

// The metadata to write: the volume's own when its frame agrees, else a new
// sform and qform of the frame with the same codes (scanner, 1, for a volume
// of another format, or codes that could not hold it).
inline Nifti_metadata nifti_metadata_to_write(const Scalar_volume& v, std::array<bool, 3>& flips)
{
  Nifti_metadata m = v.nifti ? *v.nifti : Nifti_metadata{};
  const Axis_frame frame = nifti_file_frame(v, nifti_frame(m), flips);
  if(v.nifti && nifti_frames_agree(nifti_frame(m), frame, v.size))
    return m;
  const bool codes = m.qform_code > 0 || m.sform_code > 0;
  const bool qform = store_nifti_frame(m, frame);
  if(!codes)
    m.qform_code = m.sform_code = 1;
  if(!qform)
    m.qform_code = 0;
  if(m.sform_code <= 0)
    m.sform_code = qform ? 0 : 1;
  return m;
}

// The sample type and scaling: the metadata's scaling when the type holds
// the stored samples exactly, else none.
inline Sample_layout nifti_sample_layout(const std::string& path, const Scalar_volume& v,
                                         const Volume_write_options& o, Nifti_metadata& m)
{
  std::vector<Sample_type> types;
  for(const Nifti_datatype& d : nifti_datatypes())
    types.push_back(d.type);
  Sample_layout l;
  const bool scaled = std::isfinite(m.scl_slope) && m.scl_slope != 0 && !(m.scl_slope == 1 && m.scl_inter == 0);
  const std::optional<Sample_type> wanted = o.type ? o.type : source_sample_type(v);
  if(scaled && wanted && std::find(types.begin(), types.end(), *wanted) != types.end()) {
    const Value_scaling s{m.scl_slope, std::isfinite(m.scl_inter) ? m.scl_inter : 0.0};
    if(first_value_not_held(v.values, *wanted, s) == v.values.size()) {
      l.type = *wanted;
      l.scaling = s;
      return l;
    }
  }
  m.scl_slope = m.scl_inter = 0;
  l.type = choose_sample_type(path, v, o, types, "NIfTI");
  return l;
}

inline std::vector<unsigned char> nifti_header_bytes(const Scalar_volume& v, const Nifti_metadata& m, int version,
                                                     Sample_type type, bool single_file)
{
  Nifti_writer_fields h(nifti_layout(version));
  const Nifti_layout& l = h.layout();
  h.put(l.dim, v.dimension, 0);
  for(int a = 1; a < 8; ++a)
    h.put(l.dim, a <= 3 ? double(v.size[std::size_t(a - 1)]) : 1.0, a);
  h.put(l.datatype, nifti_datatype_code(type));
  h.put(l.bitpix, 8.0 * double(sample_type_size(type)));
  for(int i = 0; i < 8; ++i)
    h.put(l.pixdim, m.pixdim[std::size_t(i)], i);
  h.put(l.vox_offset, single_file ? l.header_bytes + 4.0 : 0.0);
  h.put(l.scl_slope, m.scl_slope);
  h.put(l.scl_inter, m.scl_inter);
  h.put(l.xyzt_units, m.xyzt_units);
  h.put(l.intent_code, m.intent_code);
  h.put(l.qform_code, m.qform_code);
  h.put(l.sform_code, m.sform_code);
  for(int i = 0; i < 3; ++i) {
    h.put(l.intent_p, m.intent_p[std::size_t(i)], i);
    h.put(l.quatern, m.quatern[std::size_t(i)], i);
    h.put(l.qoffset, m.qoffset[std::size_t(i)], i);
  }
  for(int i = 0; i < 12; ++i)
    h.put(l.srow, m.srow[std::size_t(i)], i);
  h.put_text(l.descrip, nifti_descrip_bytes, m.descrip);
  h.put_text(l.intent_name, nifti_intent_name_bytes, m.intent_name);
  const std::string magic = version == 2 ? std::string(single_file ? "n+2" : "ni2") + std::string("\0\r\n\032\n", 5)
                                         : std::string(single_file ? "n+1" : "ni1");
  std::copy(magic.begin(), magic.end(), h.bytes().begin() + l.magic);
  if(version == 1)
    h.bytes()[38] = 'r'; // `regular`, as Analyze readers expect
  return h.bytes();
}

inline Volume_write_report write_nifti(const std::string& path, const Scalar_volume& v, const Volume_write_options& o)
{
  Volume_write_report r;
  int version = o.nifti_version ? o.nifti_version : v.nifti ? v.nifti->version : 1;
  if(version != 1 && version != 2)
    throw Volume_write_error(path, "NIfTI version " + std::to_string(version) + " (1 or 2 expected)");
  const bool large = *std::max_element(v.size.begin(), v.size.end()) > 32767;
  if(large && o.nifti_version == 1)
    throw Volume_write_error(path, "NIfTI-1 sizes are at most 32767: use NIfTI-2");
  if(large)
    version = 2;
  std::array<bool, 3> flips{};
  Nifti_metadata m = nifti_metadata_to_write(v, flips);
  Sample_layout l = nifti_sample_layout(path, v, o, m);
  l.flips = flips;
  r.type = l.type;
  const bool gz = lower_extension(path) == ".gz";
  const auto [stem, ext] = nifti_stem(path);
  const bool single = ext == ".nii";
  const std::vector<unsigned char> header = nifti_header_bytes(v, m, version, l.type, single);
  const std::string header_path = single ? path : stem + ".hdr" + (gz ? ".gz" : "");
  Maybe_gzip_file out(header_path, gz);
  out.write(header.data(), header.size());
  r.files.push_back(header_path);
  auto samples_to = [&](Maybe_gzip_file& f) {
    write_samples(v, l.type, l.order, [&](const unsigned char* p, std::size_t n) { f.write(p, n); }, l.flips,
                  l.scaling);
  };
  if(single) {
    const unsigned char no_extension[4] = {0, 0, 0, 0};
    out.write(no_extension, 4);
    samples_to(out);
  } else {
    const std::string data_path = stem + ".img" + (gz ? ".gz" : "");
    Maybe_gzip_file data(data_path, gz);
    samples_to(data);
    data.close();
    r.files.push_back(data_path);
  }
  out.close();
  return r;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_NIFTI_H
