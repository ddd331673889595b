// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Test-only model of CellComplex: an explicit simplicial complex built from
// its top simplices, every face derived, facets and co-facets in
// compressed-row form. It shows that the concept, and every test written
// against it, is not cubical-only.

#ifndef TOPOSIMP_TEST_EXPLICIT_SIMPLICIAL_COMPLEX_H
#define TOPOSIMP_TEST_EXPLICIT_SIMPLICIAL_COMPLEX_H

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace toposimp_test {

class Explicit_simplicial_complex
{
public:
  using Cell = std::uint32_t;
  using Simplex = std::vector<Cell>; // sorted vertex ids
  using Point = std::array<double, 3>;

  // `top` lists simplices as vertex tuples; faces of every dimension are derived.
  Explicit_simplicial_complex(const std::vector<Simplex>& top, std::vector<Point> points = {})
    : points_(std::move(points))
  {
    std::map<Simplex, Cell> ids; // test-only: clarity over speed
    std::vector<Simplex> all;
    for(Simplex s : top) {
      std::sort(s.begin(), s.end());
      add_closure(s, all);
    }
    std::sort(all.begin(), all.end(), [](const Simplex& a, const Simplex& b) {
      return a.size() != b.size() ? a.size() < b.size() : a < b;
    });
    all.erase(std::unique(all.begin(), all.end()), all.end());
    simplices_ = all;
    for(Cell c = 0; c < Cell(all.size()); ++c)
      ids[all[c]] = c;
    dimension_ = all.empty() ? -1 : int(all.back().size()) - 1;
    for(const Simplex& s : all)
      if(s.size() == 1)
        ++number_of_vertices_;
    // Facets in CSR form, then co-facets by transposition.
    facet_start_.push_back(0);
    for(const Simplex& s : all) {
      if(s.size() > 1)
        for(std::size_t i = 0; i < s.size(); ++i) {
          Simplex f = s;
          f.erase(f.begin() + std::ptrdiff_t(i));
          facets_.push_back(ids.at(f));
        }
      facet_start_.push_back(Cell(facets_.size()));
    }
    std::vector<Cell> count(all.size() + 1, 0);
    for(Cell f : facets_)
      ++count[f + 1];
    for(std::size_t i = 1; i < count.size(); ++i)
      count[i] += count[i - 1];
    cofacet_start_ = count;
    cofacets_.resize(facets_.size());
    for(Cell c = 0; c < Cell(all.size()); ++c)
      for(Cell j = facet_start_[c]; j < facet_start_[c + 1]; ++j)
        cofacets_[count[facets_[j]]++] = c;
  }

  int dimension() const { return dimension_; }
  Cell number_of_cells() const { return Cell(simplices_.size()); }
  Cell number_of_vertices() const { return number_of_vertices_; }
  int cell_dimension(Cell c) const { return int(simplices_[c].size()) - 1; }
  // Vertices are the first cells (sorted by size, then by tuple), so the cell
  // of vertex v is v when the vertex ids are 0..n-1.
  Cell vertex_cell(Cell v) const { return v; }
  const Simplex& simplex(Cell c) const { return simplices_[c]; }
  Point point(Cell v) const { return points_.empty() ? Point{double(v), 0, 0} : points_[v]; }

  template <class F>
  void for_each_facet(Cell c, F&& f) const
  {
    for(Cell j = facet_start_[c]; j < facet_start_[c + 1]; ++j)
      f(facets_[j]);
  }
  template <class F>
  void for_each_cofacet(Cell c, F&& f) const
  {
    for(Cell j = cofacet_start_[c]; j < cofacet_start_[c + 1]; ++j)
      f(cofacets_[j]);
  }
  template <class F>
  void for_each_vertex(Cell c, F&& f) const
  {
    for(Cell v : simplices_[c])
      f(v);
  }

private:
  static void add_closure(const Simplex& s, std::vector<Simplex>& out)
  {
    const std::size_t k = s.size();
    for(std::uint32_t mask = 1; mask < (1u << k); ++mask) {
      Simplex f;
      for(std::size_t i = 0; i < k; ++i)
        if(mask & (1u << i))
          f.push_back(s[i]);
      out.push_back(f);
    }
  }

  std::vector<Simplex> simplices_;
  std::vector<Point> points_;
  std::vector<Cell> facet_start_, facets_, cofacet_start_, cofacets_;
  int dimension_ = -1;
  Cell number_of_vertices_ = 0;
};

// Kuhn (Freudenthal) triangulation of a grid of n_0 x ... x n_{D-1} vertices:
// each cube is split into D! simplices along monotone lattice paths, so the
// result is a triangulated D-ball; vertex ids are linear grid indices.
template <int D>
Explicit_simplicial_complex kuhn_triangulation(const std::array<std::uint32_t, D>& n)
{
  std::array<std::uint32_t, D> stride;
  std::uint32_t total = 1;
  for(int i = 0; i < D; ++i) {
    stride[i] = total;
    total *= n[i];
  }
  std::vector<Explicit_simplicial_complex::Simplex> top;
  std::array<int, D> perm;
  std::array<std::uint32_t, D> x{};
  auto next = [&]() {
    for(int i = 0; i < D; ++i) {
      if(++x[i] + 1 < n[i])
        return true;
      x[i] = 0;
    }
    return false;
  };
  bool any = true;
  for(int i = 0; i < D; ++i)
    any = any && n[i] >= 2;
  if(!any) { // degenerate grid: only lower-dimensional pieces; keep the vertices
    for(std::uint32_t v = 0; v < total; ++v)
      top.push_back({v});
    return Explicit_simplicial_complex(top);
  }
  do {
    std::uint32_t base = 0;
    for(int i = 0; i < D; ++i)
      base += x[i] * stride[i];
    for(int i = 0; i < D; ++i)
      perm[i] = i;
    do {
      Explicit_simplicial_complex::Simplex s{base};
      std::uint32_t v = base;
      for(int i = 0; i < D; ++i) {
        v += stride[perm[i]];
        s.push_back(v);
      }
      top.push_back(s);
    } while(std::next_permutation(perm.begin(), perm.end()));
  } while(next());
  return Explicit_simplicial_complex(top);
}

} // namespace toposimp_test

#endif // TOPOSIMP_TEST_EXPLICIT_SIMPLICIAL_COMPLEX_H
