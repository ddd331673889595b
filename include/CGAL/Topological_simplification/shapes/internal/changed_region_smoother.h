// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of smooth_changed_regions() (the method and why it keeps the
// topology are at the top of smooth_changed_regions.h): find the region,
// then passes over its movable vertices, each move kept only when it makes
// the surface smoother there and the guard finds no triangle that would
// flip, flatten or meet another one of its cell.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_CHANGED_REGION_SMOOTHER_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_CHANGED_REGION_SMOOTHER_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/Contouring_options.h>
#include <CGAL/Topological_simplification/shapes/internal/triangle_pair_intersection.h>
#include <CGAL/Topological_simplification/shapes/internal/vec3.h>
#include <CGAL/Topological_simplification/shapes/mesh_roughness.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

template <class Point>
class Changed_region_smoother
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using V = typename Mesh::Vertex_index;
  using F = typename Mesh::Face_index;
  // A triangle may not get flatter than this (twice its area over the sum
  // of its squared edges; 0.577 for an equilateral one), unless it was.
  static constexpr double flattest = 0.01;
  // A move must lower the angles around the vertex by this much (radians).
  static constexpr double min_gain = 1e-3;

public:
  Changed_region_smoother(Mesh& mesh, const Contour_tracks& tracks, unsigned ring, double margin,
                          const std::string& who)
    : m_(mesh), tracks_(tracks), ring_(ring), margin_(margin)
  {
    auto label = m_.template property_map<F, std::uint8_t>("f:label");
    if(!label.second)
      throw Invalid_input(who + "the mesh has no face property f:label (a contouring's)");
    label_ = label.first;
    // Dense indices from vertices and faces into the tracks (4 bytes each).
    track_of_.assign(m_.number_of_vertices() + m_.number_of_removed_vertices(), none);
    for(std::size_t k = 0; k < tracks_.tracks.size(); ++k) {
      const std::uint32_t v = tracks_.tracks[k].vertex;
      if(std::size_t(v) >= track_of_.size())
        throw Invalid_input(who + "the tracks name vertex " + std::to_string(v) + ", beyond the mesh");
      track_of_[v] = std::uint32_t(k);
    }
    entry_of_.assign(m_.number_of_faces() + m_.number_of_removed_faces(), none);
    for(std::size_t k = 0; k < tracks_.cells.size(); ++k) {
      const std::uint32_t f = tracks_.cells[k].face;
      if(std::size_t(f) >= entry_of_.size())
        throw Invalid_input(who + "the tracks name face " + std::to_string(f) + ", beyond the mesh");
      entry_of_[f] = std::uint32_t(k);
    }
  }

  // The changed faces, the vertices within `ring` rings of them, which of
  // those may move, the faces they carry and the faces of those faces' cells.
  void find_region()
  {
    for(F f : m_.faces())
      if(label_[f] != 0)
        changed_.push_back(f);
    std::vector<std::uint8_t> in_region(m_.number_of_vertices() + m_.number_of_removed_vertices(), 0);
    std::vector<V> layer, next;
    for(F f : changed_)
      for(V v : CGAL::vertices_around_face(m_.halfedge(f), m_))
        if(!in_region[std::size_t(v)]) {
          in_region[std::size_t(v)] = 1;
          layer.push_back(v);
        }
    std::vector<V> region = layer;
    for(unsigned r = 0; r < ring_; ++r) {
      next.clear();
      for(V v : layer)
        for(V w : CGAL::vertices_around_target(m_.halfedge(v), m_))
          if(!in_region[std::size_t(w)]) {
            in_region[std::size_t(w)] = 1;
            next.push_back(w);
          }
      region.insert(region.end(), next.begin(), next.end());
      layer.swap(next);
    }
    region_vertices_ = region.size();
    // In index order, which is the contourer's order in space: the passes
    // then walk the mesh's arrays mostly forwards.
    std::sort(region.begin(), region.end());
    mover_of_.assign(in_region.size(), -1);
    movers_.reserve(region.size());
    affected_of_.assign(entry_of_.size(), none);
    for(V v : region)
      add_mover(v);
  }

  // One pass over the movers, one at a time: each tries the normal
  // component of its Laplacian (weight w, then w / 2) along its track (a
  // polygon centre: towards the mean of its polygon), and keeps the first
  // trial that lowers the angles between adjacent face normals on the edges
  // it changes and that the guard accepts. Moving within the surface
  // changes nothing of its shape, so only the normal component counts.
  void step(double w)
  {
    if(active_.empty())
      active_.assign(movers_.size(), 1);
    for(std::size_t i = 0; i < movers_.size(); ++i) {
      // A vertex is tried again only when it or a neighbour moved since.
      if(!active_[i])
        continue;
      active_[i] = 0;
      const Mover& x = movers_[i];
      const Vec3 p = point(x.v);
      Vec3 target;
      if(!laplacian_target(i, w, target) || !prepare(i))
        continue;
      const double before = local_energy(x.v);
      bool kept = false, guarded = false;
      for(double f : {1.0, 0.5, 0.25}) {
        set_point(x.v, {p[0] + f * (target[0] - p[0]), p[1] + f * (target[1] - p[1]), p[2] + f * (target[2] - p[2])});
        if(!(local_energy(x.v) < before - min_gain))
          continue;
        if(guard_ok(i)) {
          kept = true;
          break;
        }
        guarded = true;
      }
      if(!kept)
        set_point(x.v, p);
      rejected_ += guarded && !kept;
      if(kept) {
        active_[i] = 1;
        for(V u : CGAL::vertices_around_target(m_.halfedge(x.v), m_))
          if(mover_of_[std::size_t(u)] >= 0)
            active_[std::size_t(mover_of_[std::size_t(u)])] = 1;
      }
    }
  }

  std::size_t changed_faces() const { return changed_.size(); }
  std::size_t region_vertices() const { return region_vertices_; }
  // Movers not found fixed by prepare() (those never tried count as free).
  std::size_t movable_vertices() const
  {
    return std::size_t(std::count_if(movers_.begin(), movers_.end(),
                                     [](const Mover& x) { return x.state != Mover::fixed; }));
  }
  std::size_t rejected_moves() const { return rejected_; }
  std::size_t guard_tests() const { return tests_; }

  // The mean angle between adjacent face normals over the changed faces.
  double changed_roughness() const
  {
    const auto normal = [&](F g) { return face_unit_normal(m_, g); };
    double sum = 0;
    std::size_t n = 0;
    for(F f : changed_) {
      double degrees = 0;
      if(mean_angle_to_neighbours(m_, f, normal, degrees)) {
        sum += degrees;
        ++n;
      }
    }
    return n ? sum / double(n) : 0;
  }

  // The vertices that moved (with where they were), the longest move, and
  // how many of them are not where they may be: off their track (by more
  // than rounding) or nearer an end than the margin allows.
  std::size_t moved_vertices(std::vector<std::pair<V, Point>>* moved_from, double& largest,
                             std::size_t& off_track) const
  {
    std::size_t n = 0;
    largest = 0;
    off_track = 0;
    for(const Mover& x : movers_) {
      const Vec3 p = point(x.v);
      if(p == x.start)
        continue;
      ++n;
      if(!x.centre) {
        const double dd = dot3(x.d, x.d), t = dot3(sub3(p, x.a), x.d) / dd;
        const Vec3 off = sub3(sub3(p, x.a), {t * x.d[0], t * x.d[1], t * x.d[2]});
        // Rounding grows with the coordinates, not only with the track.
        off_track += dot3(off, off) > 1e-18 * (dd + dot3(x.a, x.a)) || t < x.lo - 1e-9 || t > x.hi + 1e-9;
      }
      const Vec3 d = sub3(p, x.start);
      largest = std::max(largest, std::sqrt(dot3(d, d)));
      if(moved_from)
        moved_from->emplace_back(x.v, Point(x.start[0], x.start[1], x.start[2]));
    }
    return n;
  }

private:
  // A vertex that may move: along a (the inside end) + t d, t in [lo, hi],
  // or a polygon centre, the mean of its neighbours.
  struct Mover
  {
    enum State : std::uint8_t { unknown, ready, fixed };
    V v;
    bool centre;
    State state; // whether its faces are known to allow moves (prepare())
    Vec3 a, d;
    double lo, hi;
    Vec3 start;
  };

  Vec3 point(V v) const
  {
    const Point& p = m_.point(v);
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  void set_point(V v, const Vec3& p) { m_.point(v) = Point(p[0], p[1], p[2]); }

  // Makes v a mover if it has a track on which it may move.
  void add_mover(V v)
  {
    if(track_of_[std::size_t(v)] == none)
      return;
    const Contour_tracks::Track& track = tracks_.tracks[track_of_[std::size_t(v)]];
    if(track.kind == Vertex_track::fixed)
      return;
    Mover x{v, track.kind == Vertex_track::polygon_centre, Mover::unknown, {0, 0, 0}, {0, 0, 0}, 0, 0, point(v)};
    if(!x.centre) {
      x.a = track.from;
      x.d = sub3(track.to, track.from);
      const double dd = dot3(x.d, x.d);
      if(!(dd > 0) || !std::isfinite(dd))
        return;
      const double t0 = dot3(sub3(x.start, x.a), x.d) / dd;
      x.lo = std::min(t0, margin_);
      x.hi = std::max(t0, 1 - margin_);
    }
    mover_of_[std::size_t(v)] = std::int32_t(movers_.size());
    movers_.push_back(x);
  }

  // Before mover i first moves: whether every face around it has a known,
  // real cell (none beyond the border of a simplicial complex), and if so
  // its faces' normals and shapes as contoured. (A face is registered before
  // any of its vertices first moves, so these are the contour's.)
  bool prepare(std::size_t i)
  {
    Mover& x = movers_[i];
    if(x.state != Mover::unknown)
      return x.state == Mover::ready;
    x.state = Mover::fixed;
    for(F f : CGAL::faces_around_target(m_.halfedge(x.v), m_))
      if(f == Mesh::null_face() || entry_of_[std::size_t(f)] == none ||
         tracks_.cells[entry_of_[std::size_t(f)]].cell == Contour_tracks::virtual_cell)
        return false;
    for(F f : CGAL::faces_around_target(m_.halfedge(x.v), m_)) {
      std::uint32_t& known = affected_of_[std::size_t(f)];
      if(known != none)
        continue;
      known = std::uint32_t(affected_.size());
      affected_.push_back(f);
      const std::array<Vec3, 3> t = triangle(vertex_ids(f));
      const Vec3 n = cross3(sub3(t[1], t[0]), sub3(t[2], t[0]));
      normal0_.push_back(n);
      quality0_.push_back(quality(t, n));
    }
    x.state = Mover::ready;
    return true;
  }

  std::array<Vec3, 3> triangle(const std::array<std::uint32_t, 3>& x) const
  {
    return {point(V(x[0])), point(V(x[1])), point(V(x[2]))};
  }

  // The entries of the tracks' cells that share face f's cell.
  std::pair<std::size_t, std::size_t> cell_run(F f) const
  {
    const auto& cells = tracks_.cells;
    const std::size_t e = entry_of_[std::size_t(f)];
    std::size_t b = e, end = e + 1;
    while(b > 0 && cells[b - 1].cell == cells[e].cell)
      --b;
    while(end < cells.size() && cells[end].cell == cells[e].cell)
      ++end;
    return {b, end};
  }

  std::array<std::uint32_t, 3> vertex_ids(F f) const
  {
    std::array<std::uint32_t, 3> t;
    int i = 0;
    for(V v : CGAL::vertices_around_face(m_.halfedge(f), m_))
      if(i < 3)
        t[std::size_t(i++)] = std::uint32_t(v);
    return t;
  }

  static double quality(const std::array<Vec3, 3>& t, const Vec3& n)
  {
    double edges = 0;
    for(int i = 0; i < 3; ++i) {
      const Vec3 e = sub3(t[std::size_t((i + 1) % 3)], t[std::size_t(i)]);
      edges += dot3(e, e);
    }
    return edges > 0 ? std::sqrt(dot3(n, n)) / edges : 0;
  }

  // Where the Laplacian step of weight w takes mover i (false: nowhere).
  bool laplacian_target(std::size_t i, double w, Vec3& target) const
  {
    const Mover& x = movers_[i];
    const Vec3 p = point(x.v);
    // The mean of the neighbours, and the normal from the fan around v.
    Vec3 c{0, 0, 0}, n{0, 0, 0};
    std::size_t k = 0;
    for(auto h : CGAL::halfedges_around_target(m_.halfedge(x.v), m_)) {
      const Vec3 q = point(m_.source(h)), r = point(m_.target(m_.next(h)));
      const Vec3 a = cross3(sub3(r, p), sub3(q, p));
      for(int e = 0; e < 3; ++e) {
        c[e] += q[e];
        n[e] += a[e];
      }
      ++k;
    }
    for(int e = 0; e < 3; ++e)
      c[e] /= double(k);
    if(x.centre) {
      target = c;
      const Vec3 m = sub3(c, p);
      return dot3(m, m) > 1e-6 * dot3(n, n) / (k > 0 ? double(k) : 1.0); // about 1e-3 of an edge
    }
    const double nn = dot3(n, n), along = dot3(x.d, n);
    // A track nearly within the surface cannot carry a normal move.
    if(!(nn > 0) || along * along < 0.25 * nn * dot3(x.d, x.d))
      return false;
    const double t0 = dot3(sub3(p, x.a), x.d) / dot3(x.d, x.d);
    const double t = std::clamp(t0 + w * dot3(sub3(c, p), n) / along, x.lo, x.hi);
    target = {x.a[0] + t * x.d[0], x.a[1] + t * x.d[1], x.a[2] + t * x.d[2]};
    return std::fabs(t - t0) > 1e-3; // less is not worth a look
  }

  // The sum of the angles between the normals of adjacent faces over the
  // edges whose angle depends on v: those at v and those opposite it.
  double local_energy(V v) const
  {
    const auto normal = [&](typename Mesh::Halfedge_index h) {
      const Vec3 a = point(m_.source(h)), b = point(m_.target(h)), c = point(m_.target(m_.next(h)));
      const Vec3 n = cross3(sub3(b, a), sub3(c, a));
      const double len = std::sqrt(dot3(n, n));
      return len > 0 ? Vec3{n[0] / len, n[1] / len, n[2] / len} : Vec3{0, 0, 0};
    };
    const auto angle = [](const Vec3& n, const Vec3& m) { return fast_acos(std::clamp(dot3(n, m), -1.0, 1.0)); };
    double e = 0;
    for(auto h : CGAL::halfedges_around_target(m_.halfedge(v), m_)) {
      const Vec3 n = normal(h);
      const auto across = m_.opposite(h), opposite_v = m_.opposite(m_.next(m_.next(h)));
      e += angle(n, normal(across)) + angle(n, normal(opposite_v));
    }
    return e;
  }

  // acos within 7e-5 (Abramowitz and Stegun 4.4.45): the energy only
  // compares trials, and acos is most of its cost.
  static double fast_acos(double x)
  {
    const double a = std::fabs(x);
    const double r = std::sqrt(1 - a) * (1.5707288 + a * (-0.2121144 + a * (0.0742610 - 0.0187293 * a)));
    return x < 0 ? 3.14159265358979323846 - r : r;
  }

  // Whether the faces of mover i are all ok where it is now.
  bool guard_ok(std::size_t i)
  {
    for(F f : CGAL::faces_around_target(m_.halfedge(movers_[i].v), m_))
      if(!face_ok(affected_of_[std::size_t(f)]))
        return false;
    return true;
  }

  // Whether affected face i may stay as it is now: not flipped, not
  // flatter than it may get, meeting no other face of its cell.
  bool face_ok(std::size_t i)
  {
    const F f = affected_[i];
    const std::array<std::uint32_t, 3> x = vertex_ids(f);
    const std::array<Vec3, 3> t = triangle(x);
    const Vec3 n = cross3(sub3(t[1], t[0]), sub3(t[2], t[0]));
    if(!(dot3(n, normal0_[i]) > 0) || quality(t, n) < std::min(quality0_[i], flattest))
      return false;
    const auto point_of = [&](std::uint32_t v) -> const Point& { return m_.point(V(v)); };
    const auto run = cell_run(f);
    for(std::size_t k = run.first; k < run.second; ++k) {
      const F g(tracks_.cells[k].face);
      if(g == f)
        continue;
      ++tests_;
      std::size_t exact = 0;
      if(triangles_meet_improperly(x, vertex_ids(g), point_of, [] { return true; }, exact))
        return false;
    }
    return true;
  }

  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  Mesh& m_;
  const Contour_tracks& tracks_;
  unsigned ring_;
  double margin_;
  typename Mesh::template Property_map<F, std::uint8_t> label_;
  std::vector<std::uint32_t> track_of_;      // per vertex: its index in tracks_.tracks, or none
  std::vector<std::uint32_t> entry_of_;      // per face: its index in tracks_.cells, or none
  std::vector<F> changed_;
  std::size_t region_vertices_ = 0;
  std::vector<Mover> movers_;
  std::vector<std::int32_t> mover_of_;       // per vertex: its index in movers_, or -1
  std::vector<std::uint8_t> active_;         // movers to try in the next pass
  std::vector<F> affected_;                  // faces of prepared movers
  std::vector<std::uint32_t> affected_of_;   // per face: its index in affected_, or none
  std::vector<Vec3> normal0_;                // their normals before smoothing
  std::vector<double> quality0_;             // and their shape
  std::size_t rejected_ = 0, tests_ = 0;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_CHANGED_REGION_SMOOTHER_H
