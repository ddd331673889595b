// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section 5.4: the largest independent set of a bipartite conflict graph
// (cuts on the left, fills on the right) with the smallest total weight, as
// a minimum s-t cut (Proposition 5.2): s -> cut (W - w), cut -> fill (inf),
// fill -> t (W - w). Each connected component of the conflict graph is
// solved on its own, with its own integer scaling of the weights, so the
// int64 capacities never overflow and most components need no flow at all.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_BIPARTITE_INDEPENDENT_SET_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_BIPARTITE_INDEPENDENT_SET_H

#include <CGAL/Topological_simplification/exceptions.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

struct Independent_set
{
  std::vector<bool> left, right; // selected cuts, selected fills
  std::int64_t flow = 0;         // sum of the max-flow values of the components solved by flow
};

using Conflict_edges = std::vector<std::pair<std::size_t, std::size_t>>;

inline void check_weights(const std::vector<double>& weights, const char* what)
{
  for(double w : weights)
    if(!(w >= 0) || !std::isfinite(w))
      throw Invalid_input(std::string("cut/fill selection: a ") + what + " has a negative or non-finite weight");
}

// The connected components of the conflict graph (vertex ids: left 0..nl-1,
// right nl..n-1), each with its vertices and its edges (compressed rows).
struct Conflict_components
{
  std::size_t count = 0;
  std::vector<std::size_t> vertex_start, vertices, edge_start, edges;

  Conflict_components(std::size_t nl, std::size_t nr, const Conflict_edges& conflicts)
    : vertices(nl + nr), edges(conflicts.size())
  {
    const std::size_t n = nl + nr;
    std::vector<std::size_t> parent(n); // union-find
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t x) {
      while(parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return x;
    };
    for(const auto& e : conflicts) {
      if(e.first >= nl || e.second >= nr)
        throw Invalid_input("cut/fill selection: a conflict edge refers to a missing cut or fill");
      const std::size_t a = find(e.first), b = find(nl + e.second);
      if(a != b)
        parent[std::max(a, b)] = std::min(a, b);
    }
    std::vector<std::size_t> component(n), index_of_root(n, std::size_t(-1));
    for(std::size_t v = 0; v < n; ++v) {
      const std::size_t r = find(v);
      if(index_of_root[r] == std::size_t(-1))
        index_of_root[r] = count++;
      component[v] = index_of_root[r];
    }
    group(component, vertex_start, vertices);
    std::vector<std::size_t> edge_component(conflicts.size());
    for(std::size_t i = 0; i < conflicts.size(); ++i)
      edge_component[i] = component[conflicts[i].first];
    group(edge_component, edge_start, edges);
  }

private:
  // The items i of each component k = key[i], in order: out[start[k]..start[k+1]).
  void group(const std::vector<std::size_t>& key, std::vector<std::size_t>& start, std::vector<std::size_t>& out) const
  {
    start.assign(count + 1, 0);
    for(std::size_t k : key)
      ++start[k + 1];
    for(std::size_t c = 0; c < count; ++c)
      start[c + 1] += start[c];
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for(std::size_t i = 0; i < key.size(); ++i)
      out[next[key[i]]++] = i;
  }
};

// The minimum s-t cut of one component with conflicts: its `m` vertices
// `members` (ids as in Conflict_components, `nl` left ones), of weights
// `weight(v)`, and its edges `component_edges` (indices into `conflicts`).
// Calls select(v) for the vertices of the independent set; returns the flow.
template <class Weight, class Select>
std::int64_t select_by_minimum_cut(const std::size_t* members, std::size_t m, const std::size_t* component_edges,
                                   std::size_t edge_count, const Conflict_edges& conflicts, std::size_t nl,
                                   Weight weight, Select select, std::vector<std::size_t>& local)
{
  using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
  using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_color_t, boost::default_color_type,
                    boost::property<boost::vertex_distance_t, long,
                                    boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor>>>,
    boost::property<boost::edge_capacity_t, std::int64_t,
                    boost::property<boost::edge_residual_capacity_t, std::int64_t,
                                    boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;
  // Integer weights: the component's largest weight maps to `scale`, chosen
  // so that m * (m * scale + 1) < 2^62.
  double wmax = 0;
  for(std::size_t i = 0; i < m; ++i)
    wmax = std::max(wmax, weight(members[i]));
  const double mm = double(m);
  const double scale = std::floor(std::min(std::ldexp(1.0, 40), std::ldexp(1.0, 61) / (mm * (mm + 1))));
  std::vector<std::int64_t> w(m);
  std::int64_t total = 1; // the margin that keeps every capacity positive
  for(std::size_t i = 0; i < m; ++i) {
    w[i] = wmax > 0 ? std::int64_t(std::llround(weight(members[i]) / wmax * scale)) : 0;
    total += w[i];
  }
  Graph g(m + 2);
  const std::size_t s = m, t = m + 1;
  auto cap = boost::get(boost::edge_capacity, g);
  auto rev = boost::get(boost::edge_reverse, g);
  auto add_edge = [&](std::size_t u, std::size_t v, std::int64_t capacity) {
    const auto e1 = boost::add_edge(u, v, g).first;
    const auto e2 = boost::add_edge(v, u, g).first;
    cap[e1] = capacity;
    cap[e2] = 0;
    rev[e1] = e2;
    rev[e2] = e1;
  };
  const std::int64_t infinite = std::int64_t(m) * total + 1; // more than any finite cut
  for(std::size_t i = 0; i < m; ++i) {
    const std::size_t v = members[i];
    local[v] = i;
    if(v < nl)
      add_edge(s, i, total - w[i]);
    else
      add_edge(i, t, total - w[i]);
  }
  for(std::size_t k = 0; k < edge_count; ++k) {
    const auto& ed = conflicts[component_edges[k]];
    add_edge(local[ed.first], local[nl + ed.second], infinite);
  }
  const std::int64_t flow = boost::boykov_kolmogorov_max_flow(g, s, t);
  // Source side (black) = reachable from s in the residual graph.
  auto color = boost::get(boost::vertex_color, g);
  for(std::size_t i = 0; i < m; ++i) {
    const std::size_t v = members[i];
    const bool source_side = boost::get(color, i) == boost::black_color;
    if((v < nl) == source_side)
      select(v);
  }
  return flow;
}

// Edges (l, r): left vertex l conflicts with right vertex r. Weights are
// finite and non-negative.
inline Independent_set minimum_weight_maximum_independent_set(const std::vector<double>& left_weight,
                                                              const std::vector<double>& right_weight,
                                                              const Conflict_edges& edges)
{
  check_weights(left_weight, "cut");
  check_weights(right_weight, "fill");
  const std::size_t nl = left_weight.size(), nr = right_weight.size();
  const Conflict_components components(nl, nr, edges);
  Independent_set result;
  result.left.assign(nl, false);
  result.right.assign(nr, false);
  auto weight = [&](std::size_t v) { return v < nl ? left_weight[v] : right_weight[v - nl]; };
  auto select = [&](std::size_t v) {
    if(v < nl)
      result.left[v] = true;
    else
      result.right[v - nl] = true;
  };
  std::vector<std::size_t> local(nl + nr);
  for(std::size_t c = 0; c < components.count; ++c) {
    const std::size_t b = components.vertex_start[c], e = components.vertex_start[c + 1];
    const std::size_t eb = components.edge_start[c], ee = components.edge_start[c + 1];
    if(eb == ee) { // no conflict: keep everything
      for(std::size_t i = b; i < e; ++i)
        select(components.vertices[i]);
      continue;
    }
    result.flow += select_by_minimum_cut(components.vertices.data() + b, e - b, components.edges.data() + eb, ee - eb,
                                         edges, nl, weight, select, local);
  }
  return result;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_BIPARTITE_INDEPENDENT_SET_H
