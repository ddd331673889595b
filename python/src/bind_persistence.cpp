// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// betti_numbers() and persistence() of arrays of 1 to 4 dimensions: the
// cubical complex of the array's samples (its vertices, or its top cells),
// the lower-star or top-cell filtration, and the library's persistence,
// with each pair's birth and death given at the sample whose value made
// the cell appear.

#include "bindings.h"
#include "numpy_volume.h"

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/filtration/top_cell_filtration.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/shapes/internal/volume_grid.h>

#include <pybind11/stl.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace toposimp_python {

namespace {

// The sample of the array whose value is cell c's time: the highest vertex
// of c (samples at the vertices), or the lowest top cell on it (samples at
// the top cells). Its numpy index is written to `out`, D entries.
template <int D>
void critical_sample(const TS::Cubical_complex<D>& K, const TS::Volume_view& v, std::uint64_t c, bool top,
                     std::int64_t* out)
{
  std::array<std::uint64_t, 4> best{{0, 0, 0, 0}}, at{{0, 0, 0, 0}};
  bool found = false;
  double best_value = 0;
  TS::internal::for_each_voxel_cell_of(K.coordinates(c), K.khalimsky_sizes(), top ? 1 : 0,
                                       [&](const std::array<std::uint64_t, std::size_t(D)>& w) {
    for(int a = 0; a < D; ++a)
      at[std::size_t(a)] = w[std::size_t(a)] / 2; // (w - 1) / 2 for the odd ones
    const double value = v.value(at[0], at[1], at[2], at[3]);
    if(!found || (top ? value < best_value : value > best_value)) {
      found = true;
      best_value = value;
      best = at;
    }
  });
  for(int a = 0; a < D; ++a)
    out[D - 1 - a] = std::int64_t(best[std::size_t(a)]);
}

// The Betti numbers of the shape, and the pairs of positive persistence and
// the essential classes as columns: dim, birth, death (value units; death
// +-inf for an essential class), birth_index and death_index (numpy indices
// of `dimension` entries each; -1 for none), active.
struct Diagram
{
  int dimension = 0;
  std::vector<std::size_t> betti;
  std::vector<std::int8_t> dim;
  std::vector<double> birth, death;
  std::vector<std::int64_t> birth_index, death_index;
  std::vector<std::uint8_t> active;
};

template <int D, class Index>
Diagram persistence_of(const TS::Volume_view& v, const TS::Level_set& ls, bool top, bool betti_only)
{
  typename TS::Cubical_complex<D>::Coordinates counts;
  for(int a = 0; a < D; ++a)
    counts[std::size_t(a)] = v.size[std::size_t(a)] + (top ? 1 : 0);
  const TS::Cubical_complex<D> K(counts);
  const TS::internal::View_samples samples(v);
  const TS::Filtration<Index> F = top ? TS::make_top_cell_filtration<Index>(K, samples, ls.iso, ls.inside)
                                      : TS::make_lower_star_filtration<Index>(K, samples, ls.iso, ls.inside);
  TS::Persistence_options o;
  o.generators = o.cogenerators = false;
  o.all_pairs = !betti_only;
  const TS::Persistence<TS::Cubical_complex<D>, Index> P(K, F, o);
  Diagram out;
  out.dimension = D;
  out.betti = P.betti_numbers();
  out.betti.resize(std::size_t(D)); // b_D of a subcomplex of a box is 0
  if(betti_only)
    return out;
  const double sign = ls.inside == TS::Inside::below ? 1.0 : -1.0; // value = iso + sign * time
  auto& dim = out.dim;
  auto& birth = out.birth;
  auto& death = out.death;
  auto& birth_index = out.birth_index;
  auto& death_index = out.death_index;
  auto& active = out.active;
  for(const auto& p : P.pairs()) {
    const double b = P.birth_time(p), d = P.death_time(p);
    if(!p.is_essential() && !(d > b))
      continue; // zero persistence: not in a diagram
    dim.push_back(std::int8_t(p.dimension));
    birth.push_back(ls.iso + sign * b);
    death.push_back(p.is_essential() ? sign * std::numeric_limits<double>::infinity() : ls.iso + sign * d);
    active.push_back(P.is_active(p) ? 1 : 0);
    birth_index.resize(birth_index.size() + D);
    critical_sample<D>(K, v, std::uint64_t(p.birth), top, &birth_index[birth_index.size() - D]);
    death_index.resize(death_index.size() + D, -1);
    if(!p.is_essential())
      critical_sample<D>(K, v, std::uint64_t(p.death), top, &death_index[death_index.size() - D]);
  }
  return out;
}

template <int D>
Diagram persistence_in(const TS::Volume_view& v, const TS::Level_set& ls, bool top, bool betti_only)
{
  std::uint64_t cells = 1;
  for(int a = 0; a < D; ++a)
    cells *= 2 * (v.size[std::size_t(a)] + (top ? 1 : 0)) - 1;
  if(cells < std::uint64_t(std::numeric_limits<std::uint32_t>::max()) - 1)
    return persistence_of<D, std::uint32_t>(v, ls, top, betti_only);
  return persistence_of<D, std::uint64_t>(v, ls, top, betti_only);
}

// persistence(a, iso, inside, top_cells, betti_only): the dict of columns.
py::dict persistence(const py::array& a, double iso, const std::string& inside, bool top, bool betti_only)
{
  const TS::Volume_view v = view_of(a, "a", 4, false);
  const TS::Level_set ls = level_set_of(iso, inside);
  Diagram d;
  {
    py::gil_scoped_release free_python;
    d = v.dimension == 1   ? persistence_in<1>(v, ls, top, betti_only)
        : v.dimension == 2 ? persistence_in<2>(v, ls, top, betti_only)
        : v.dimension == 3 ? persistence_in<3>(v, ls, top, betti_only)
                           : persistence_in<4>(v, ls, top, betti_only);
  }
  py::dict out;
  out["betti"] = d.betti;
  if(betti_only)
    return out;
  const py::ssize_t n = py::ssize_t(d.dim.size()), D = d.dimension;
  out["dim"] = numpy_of(std::move(d.dim), {n});
  out["birth"] = numpy_of(std::move(d.birth), {n});
  out["death"] = numpy_of(std::move(d.death), {n});
  out["birth_index"] = numpy_of(std::move(d.birth_index), {n, D});
  out["death_index"] = numpy_of(std::move(d.death_index), {n, D});
  out["active"] = numpy_of(std::move(d.active), {n});
  return out;
}

} // namespace

void bind_persistence(py::module_& m)
{
  m.def("_persistence", &persistence, py::arg("a"), py::arg("iso"), py::arg("inside"), py::arg("top_cells"),
        py::arg("betti_only"));
}

} // namespace toposimp_python
