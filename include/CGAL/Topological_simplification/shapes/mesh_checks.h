// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Checks of an output triangle mesh, and the Betti numbers of the solid it
// bounds computed from the mesh alone.
//
// For a compact solid M in R^3 whose boundary is the disjoint union of closed
// orientable surfaces ("shells") S_i of genus g_i: each component of M has
// exactly one outer shell, so b0 = the number of outer shells; H_2 of a
// component with k shells has rank k - 1, so b2 = the number of inner shells
// (voids); and chi(M) = chi(dM) / 2 = sum (1 - g_i) = b0 - b1 + b2 gives
// b1 = sum g_i (each handle shows once, on an outer or on an inner shell).
// A shell is outer when it lies inside an even number of other shells: a
// segment from its lowest vertex (smallest x) to far outside crosses the
// other shells, and the parity of the number of crossings (exact predicates;
// a new direction when the segment touches an edge or vertex) is the parity
// of its nesting depth. Outward orientation then means: the signed volume of
// every outer shell is positive, of every inner shell negative.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_CHECKS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_CHECKS_H

#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/shapes/internal/self_intersections.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// One connected component of a mesh.
struct Mesh_shell
{
  std::size_t vertices = 0;         ///< vertices of the shell
  std::size_t edges = 0;            ///< edges of the shell
  std::size_t faces = 0;            ///< faces of the shell
  long long euler_characteristic = 0; ///< V - E + F
  long long genus = 0;        ///< (2 - chi) / 2; meaningful for a closed orientable shell
  bool outer = true;          ///< nested in an even number of other shells
  double signed_volume = 0;   ///< positive when the normals point away from the enclosed region
};

/// \ingroup PkgTopologicalSimplificationShapes
/// The result of `check_mesh()`. A failed check is reported, never hidden:
/// `valid()` is the conjunction, `failures()` names what failed.
struct Mesh_check_report
{
  std::size_t vertices = 0;               ///< vertices of the mesh
  std::size_t edges = 0;                  ///< edges of the mesh
  std::size_t faces = 0;                  ///< faces of the mesh
  bool triangle_mesh = true;              ///< every face is a triangle
  std::size_t border_edges = 0;           ///< halfedges without a face
  bool closed = true;                     ///< no border edge (CGAL::is_closed)
  std::size_t non_manifold_edges = 0;     ///< pairs of distinct edges joining the same two vertices
  bool edge_manifold = true;              ///< no non-manifold edge
  std::size_t non_manifold_vertices = 0;  ///< vertices whose faces form several umbrellas
  bool vertex_manifold = true;            ///< no non-manifold vertex
  bool self_intersection_checked = true;  ///< false when skipped (`count_self_intersections` off and not closed)
  std::size_t self_intersecting_pairs = 0; ///< intersecting face pairs (1 when only detected, not counted)
  bool self_intersection_free = true;      ///< no intersecting face pair, with the semantics and count of `PMP::self_intersections`
  bool nesting_determined = true;         ///< every shell's nesting parity was found
  std::size_t misoriented_shells = 0;     ///< shells whose signed volume has the wrong sign for their nesting
  bool oriented_outward = true;           ///< closed and no misoriented shell
  std::size_t components = 0;             ///< connected components (shells)
  std::vector<Mesh_shell> shells;         ///< one per component
  bool betti_valid = false;               ///< the mesh passed the checks the Betti numbers rely on
  std::array<std::size_t, 3> betti{{0, 0, 0}}; ///< of the solid bounded by the mesh

  /// Whether every check passed.
  bool valid() const
  {
    return triangle_mesh && closed && edge_manifold && vertex_manifold && self_intersection_checked &&
           self_intersection_free && nesting_determined && oriented_outward && betti_valid;
  }

  /// The names of the failed checks, comma-separated ("" when valid).
  std::string failures() const
  {
    std::string s;
    auto add = [&](bool ok, const char* name) {
      if(!ok)
        s += (s.empty() ? "" : ", ") + std::string(name);
    };
    add(triangle_mesh, "not a triangle mesh");
    add(closed, "not closed");
    add(edge_manifold, "not edge-manifold");
    add(vertex_manifold, "not vertex-manifold");
    add(self_intersection_checked, "self-intersections not checked");
    add(self_intersection_free, "self-intersecting");
    add(nesting_determined, "nesting undetermined");
    add(oriented_outward, "not oriented outward");
    add(betti_valid, "Betti numbers not determined");
    return s;
  }

  /// A JSON object with every field (shells summarized by their genera).
  std::string to_json() const
  {
    std::ostringstream o;
    auto b = [](bool x) { return x ? "true" : "false"; };
    o << "{\"vertices\": " << vertices << ", \"edges\": " << edges << ", \"faces\": " << faces
      << ", \"triangle_mesh\": " << b(triangle_mesh) << ", \"closed\": " << b(closed)
      << ", \"border_edges\": " << border_edges << ", \"edge_manifold\": " << b(edge_manifold)
      << ", \"non_manifold_edges\": " << non_manifold_edges << ", \"vertex_manifold\": " << b(vertex_manifold)
      << ", \"non_manifold_vertices\": " << non_manifold_vertices
      << ", \"manifold\": " << b(edge_manifold && vertex_manifold)
      << ", \"self_intersections\": " << (self_intersection_checked ? (self_intersection_free ? "false" : "true") : "null")
      << ", \"self_intersecting_pairs\": " << self_intersecting_pairs
      << ", \"oriented_outward\": " << b(oriented_outward) << ", \"misoriented_shells\": " << misoriented_shells
      << ", \"nesting_determined\": " << b(nesting_determined) << ", \"components\": " << components
      << ", \"outer_shells\": " << betti[0] << ", \"genera\": [";
    for(std::size_t i = 0; i < shells.size(); ++i)
      o << (i ? ", " : "") << shells[i].genus;
    o << "], \"betti_valid\": " << b(betti_valid) << ", \"betti\": ";
    if(betti_valid)
      o << "[" << betti[0] << ", " << betti[1] << ", " << betti[2] << "]";
    else
      o << "null";
    o << ", \"valid\": " << b(valid()) << "}";
    return o.str();
  }

  /// A one-line human-readable summary.
  std::string to_string() const
  {
    std::ostringstream o;
    o << vertices << " vertices, " << faces << " faces, " << components << " components; ";
    if(betti_valid)
      o << "solid Betti numbers " << betti[0] << " " << betti[1] << " " << betti[2] << "; ";
    o << (valid() ? "all checks passed" : "FAILED: " + failures());
    return o.str();
  }
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `check_mesh()`.
struct Mesh_check_options
{
  /// Count all intersecting face pairs (`PMP::self_intersections`) rather
  /// than stopping at the first (`PMP::does_self_intersect`).
  bool count_self_intersections = true;
};

namespace internal {

// Parity of the number of crossings of the segment o-q with the faces of
// other shells; -1 when the segment touches an edge or a vertex.
template <class Point, class Tree, class Mesh, class ComponentMap>
int crossing_parity(const Point& o, const Point& q, std::size_t shell, const Tree& tree, const Mesh& mesh,
                    const ComponentMap& component)
{
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using Segment = typename K::Segment_3;
  std::vector<typename Tree::Primitive_id> hits;
  tree.all_intersected_primitives(Segment(o, q), std::back_inserter(hits));
  int parity = 0;
  for(auto f : hits) {
    if(std::size_t(get(component, f)) == shell)
      continue;
    auto h = mesh.halfedge(f);
    const Point& a = mesh.point(mesh.source(h));
    const Point& b = mesh.point(mesh.target(h));
    const Point& c = mesh.point(mesh.target(mesh.next(h)));
    const auto s1 = CGAL::orientation(a, b, c, o), s2 = CGAL::orientation(a, b, c, q);
    if(s1 == CGAL::COPLANAR)
      continue; // o lies on another shell only if the mesh self-intersects
    if(s2 == CGAL::COPLANAR)
      return -1;
    if(s1 == s2)
      continue;
    const auto t1 = CGAL::orientation(o, q, a, b), t2 = CGAL::orientation(o, q, b, c),
               t3 = CGAL::orientation(o, q, c, a);
    const bool any_pos = t1 == CGAL::POSITIVE || t2 == CGAL::POSITIVE || t3 == CGAL::POSITIVE;
    const bool any_neg = t1 == CGAL::NEGATIVE || t2 == CGAL::NEGATIVE || t3 == CGAL::NEGATIVE;
    if(any_pos && any_neg)
      continue; // misses the triangle
    if(t1 == CGAL::COPLANAR || t2 == CGAL::COPLANAR || t3 == CGAL::COPLANAR)
      return -1; // through an edge or a vertex
    parity ^= 1;
  }
  return parity;
}

// Edge-manifold: in a halfedge structure an edge has at most two faces, so a
// non-manifold edge shows as several edges between the same vertices.
// Vertex-manifold: the faces around every vertex form one umbrella.
template <class Point>
void check_manifoldness(const CGAL::Surface_mesh<Point>& mesh, Mesh_check_report& r)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  std::vector<std::uint32_t> targets;
  for(typename Mesh::Vertex_index v : mesh.vertices()) {
    targets.clear();
    if(mesh.halfedge(v) == Mesh::null_halfedge())
      continue;
    for(auto h : CGAL::halfedges_around_source(v, mesh)) // every edge at v once
      targets.push_back(std::uint32_t(mesh.target(h)));
    std::sort(targets.begin(), targets.end());
    for(std::size_t i = 1; i < targets.size(); ++i)
      if(targets[i] == targets[i - 1] && std::uint32_t(v) < targets[i])
        ++r.non_manifold_edges;
  }
  r.edge_manifold = r.non_manifold_edges == 0;
  // PMP::non_manifold_vertices is linear (is_non_manifold_vertex is linear per call).
  std::vector<typename Mesh::Halfedge_index> umbrellas;
  CGAL::Polygon_mesh_processing::non_manifold_vertices(mesh, std::back_inserter(umbrellas));
  std::vector<std::uint32_t> pinched;
  for(auto h : umbrellas)
    pinched.push_back(std::uint32_t(mesh.target(h)));
  std::sort(pinched.begin(), pinched.end());
  r.non_manifold_vertices = std::size_t(std::unique(pinched.begin(), pinched.end()) - pinched.begin());
  r.vertex_manifold = r.non_manifold_vertices == 0;
}

// The shells (components through edges, `component` per face): their
// counts, genera, signed volumes, and lowest vertices (`lowest`).
template <class Point, class ComponentMap>
void measure_shells(const CGAL::Surface_mesh<Point>& mesh, ComponentMap component, Mesh_check_report& r,
                    std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index>& lowest)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using V = typename Mesh::Vertex_index;
  using F = typename Mesh::Face_index;
  r.components = r.faces ? std::size_t(CGAL::Polygon_mesh_processing::connected_components(mesh, component)) : 0;
  r.shells.assign(r.components, Mesh_shell());
  std::vector<std::size_t> vertex_component(std::size_t(mesh.num_vertices()) + 1, r.components);
  lowest.assign(r.components, V());
  for(F f : mesh.faces()) {
    const std::size_t c = get(component, f);
    ++r.shells[c].faces;
    for(V v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if(vertex_component[std::size_t(v)] == r.components) {
        vertex_component[std::size_t(v)] = c;
        ++r.shells[c].vertices;
      }
      // Outside the test above: shells that touch at a vertex each get one.
      if(lowest[c] == V() || mesh.point(v) < mesh.point(lowest[c]))
        lowest[c] = v;
    }
  }
  for(auto e : mesh.edges()) {
    auto h = mesh.halfedge(e);
    F f = mesh.face(h);
    if(f == Mesh::null_face())
      f = mesh.face(mesh.opposite(h));
    if(f != Mesh::null_face())
      ++r.shells[get(component, f)].edges;
  }
  for(F f : mesh.faces()) {
    auto h = mesh.halfedge(f);
    const std::size_t c = get(component, f);
    const Point& o = mesh.point(lowest[c]);
    const Point& a = mesh.point(mesh.source(h));
    const Point& b = mesh.point(mesh.target(h));
    const Point& p = mesh.point(mesh.target(mesh.next(h)));
    const auto u = a - o, v = b - o, w = p - o;
    r.shells[c].signed_volume += CGAL::to_double(CGAL::scalar_product(u, CGAL::cross_product(v, w))) / 6.0;
  }
  for(auto& s : r.shells) {
    s.euler_characteristic = (long long)s.vertices - (long long)s.edges + (long long)s.faces;
    s.genus = (2 - s.euler_characteristic) / 2;
  }
}

// Nesting parity of each shell, by segments from its lowest vertex to far
// outside (see the top of this header).
template <class Point, class ComponentMap>
void find_nesting(const CGAL::Surface_mesh<Point>& mesh, const ComponentMap& component,
                  const std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index>& lowest, Mesh_check_report& r)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<typename CGAL::Kernel_traits<Point>::Kernel, Primitive>>;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.build();
  const auto box = tree.bbox();
  const double span = (box.xmax() - box.xmin()) + (box.ymax() - box.ymin()) + (box.zmax() - box.zmin()) + 1.0;
  static const double dirs[][3] = {{-1, 0.1234567, 0.0765432}, {-1, -0.0912345, 0.1543219},
                                   {-1, 0.2718281, -0.1414213}, {-1, -0.3141592, -0.2236067},
                                   {-1, 0.0577215, 0.4142135}, {-1, 0.6180339, -0.0301029}};
  for(std::size_t c = 0; c < r.components; ++c) {
    const Point& o = mesh.point(lowest[c]);
    int parity = -1;
    for(const auto& d : dirs) {
      const Point q(o.x() + 2 * span * d[0], o.y() + 2 * span * d[1], o.z() + 2 * span * d[2]);
      parity = crossing_parity(o, q, c, tree, mesh, component);
      if(parity >= 0)
        break;
    }
    if(parity < 0)
      r.nesting_determined = false;
    r.shells[c].outer = parity <= 0;
  }
}

// Orientation and Betti numbers from the shells and the other checks.
inline void set_orientation_and_betti_numbers(Mesh_check_report& r)
{
  for(const auto& s : r.shells)
    if((s.outer && !(s.signed_volume > 0)) || (!s.outer && !(s.signed_volume < 0)))
      ++r.misoriented_shells;
  r.oriented_outward = r.misoriented_shells == 0 && r.closed;

  r.betti_valid = r.triangle_mesh && r.closed && r.edge_manifold && r.vertex_manifold && r.self_intersection_free &&
                  r.nesting_determined;
  bool even = true;
  for(const auto& s : r.shells)
    even = even && (s.euler_characteristic % 2 == 0) && s.euler_characteristic <= 2;
  r.betti_valid = r.betti_valid && even;
  if(r.betti_valid) {
    for(const auto& s : r.shells) {
      ++r.betti[s.outer ? 0 : 2];
      r.betti[1] += std::size_t(s.genus);
    }
  }
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Checks a triangle mesh: closed, edge- and vertex-manifold, free of
/// self-intersections, every shell oriented outward, and the Betti numbers
/// of the solid it bounds (from components, genera and nesting of shells;
/// see the comment at the top of this header). Never throws on a bad mesh.
template <class Point>
Mesh_check_report check_mesh(const CGAL::Surface_mesh<Point>& mesh, const Mesh_check_options& options = Mesh_check_options())
{
  Mesh_check_report r;
  r.vertices = std::size_t(mesh.number_of_vertices());
  r.edges = std::size_t(mesh.number_of_edges());
  r.faces = std::size_t(mesh.number_of_faces());
  r.triangle_mesh = CGAL::is_triangle_mesh(mesh);
  for(auto h : mesh.halfedges())
    if(mesh.is_border(h))
      ++r.border_edges;
  r.closed = r.border_edges == 0 && CGAL::is_closed(mesh);

  // The self-intersection test (the longest check; same count as
  // PMP::self_intersections(), degenerate faces included) runs on a second
  // thread beside the other checks, which only read the mesh too.
  std::size_t degenerate_faces = 0;
  const bool test_self_intersections = r.triangle_mesh && r.faces > 0;
  if(!r.triangle_mesh)
    r.self_intersection_checked = false;
  auto self_intersection_test = [&]() {
    if(!test_self_intersections)
      return;
    internal::Self_intersection_statistics st;
    r.self_intersecting_pairs = internal::count_self_intersections(mesh, !options.count_self_intersections, &st);
    r.self_intersection_free = r.self_intersecting_pairs == 0;
    degenerate_faces = st.degenerate_faces;
  };
  std::vector<std::size_t> component_ids(std::size_t(mesh.num_faces()) + 1, 0);
  auto component = CGAL::make_property_map(component_ids);
  std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index> lowest; // per shell, its lowest vertex
  auto other_checks = [&]() {
    internal::check_manifoldness(mesh, r);
    internal::measure_shells(mesh, component, r, lowest);
  };
  internal::run_side_by_side(test_self_intersections && internal::use_second_thread(r.faces, 0, 100000),
                             other_checks, self_intersection_test);

  // A segment query cannot meet a degenerate face.
  if(r.components > 1 && degenerate_faces > 0)
    r.nesting_determined = false;
  else if(r.components > 1)
    internal::find_nesting(mesh, component, lowest, r);
  internal::set_orientation_and_betti_numbers(r);
  return r;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_CHECKS_H
