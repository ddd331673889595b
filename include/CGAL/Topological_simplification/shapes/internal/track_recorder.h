// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How both contourings fill a Contour_tracks: each vertex and triangle made
// while the cell being contoured is near a change, in creation order (so
// both lists come out sorted by index).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TRACK_RECORDER_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TRACK_RECORDER_H

#include <CGAL/Topological_simplification/shapes/Contouring_options.h>

#include <array>
#include <cstddef>
#include <cstdint>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

class Track_recorder
{
public:
  explicit Track_recorder(Contour_tracks* out) : out_(out)
  {
    if(out_) {
      out_->tracks.clear();
      out_->cells.clear();
    }
  }

  bool enabled() const { return out_ != nullptr; }

  // Whether what is made now is near a change (set per contoured cell).
  void set_near(bool near) { near_ = near; }

  void vertex(std::size_t v, const std::array<double, 3>& from, const std::array<double, 3>& to, Vertex_track kind)
  {
    if(out_ && near_)
      out_->tracks.push_back(Contour_tracks::Track{std::uint32_t(v), kind, from, to});
  }

  void triangle(std::size_t t, std::uint64_t cell)
  {
    if(out_ && near_)
      out_->cells.push_back(Contour_tracks::Face_cell{std::uint32_t(t), cell});
  }

  // Triangles become faces in order unless Surface_mesh refused one (a
  // bug): then the face indices no longer match, and nothing may move.
  void finish(std::size_t rejected_faces)
  {
    if(out_ && rejected_faces > 0) {
      out_->tracks.clear();
      out_->cells.clear();
    }
  }

private:
  Contour_tracks* out_;
  bool near_ = true;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TRACK_RECORDER_H
