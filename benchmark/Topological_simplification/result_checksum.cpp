// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Checksums of the results on the benchmark inputs, to show that a change
// that should not alter any result (a restructuring, a faster kernel) alters
// none: build it before and after, run both, compare the lines.
//
// - persistence: every pair (dimension, birth, death) and the generator and
//   co-generator of every active pair, on the persistence_benchmark inputs;
// - Step 2: the cut and filled cells (with their pair and iteration), and
//   the final filter order, on the simplification_benchmark inputs, a 2D
//   image, a 4D grid and a Delaunay triangulation, for every measure;
// - pipelines: Betti numbers, changed cells and the output mesh (points,
//   faces and labels, bit for bit) of simplify_volume() on the
//   pipeline_benchmark inputs and of simplify_mesh() on meshes of the data.
//
//   result_checksum [--quick]     (--quick: the cases under a few seconds)

#include "benchmark_support.h"

#include <CGAL/topological_simplification.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using namespace toposimp_bench;

namespace {

// FNV-1a over the bytes of the values given to add().
class Hash
{
public:
  template <class T>
  void add(const T& x)
  {
    static_assert(std::is_trivially_copyable<T>::value, "bytes only");
    const unsigned char* p = reinterpret_cast<const unsigned char*>(&x);
    for(std::size_t i = 0; i < sizeof(T); ++i)
      h_ = (h_ ^ p[i]) * 1099511628211ull;
  }
  std::string hex() const
  {
    char b[20];
    std::snprintf(b, sizeof b, "%016llx", (unsigned long long)h_);
    return b;
  }

private:
  std::uint64_t h_ = 14695981039346656037ull;
};

template <class Complex, class Index>
std::string persistence_hash(const Complex& K, const TS::Filtration<Index>& f)
{
  const auto P = TS::compute_persistence(K, f);
  Hash pairs, gens;
  for(const auto& p : P.pairs()) {
    pairs.add(p.dimension);
    pairs.add(std::uint64_t(p.birth));
    pairs.add(std::uint64_t(p.death));
  }
  for(int k = 0; k < K.dimension(); ++k)
    for(std::size_t i : P.active_pairs(k)) {
      gens.add(i);
      for(auto c : P.generator(i))
        gens.add(std::uint64_t(c));
      gens.add(std::uint64_t(-1));
      if(!P.pairs()[i].is_essential())
        for(auto c : P.cogenerator(i))
          gens.add(std::uint64_t(c));
      gens.add(std::uint64_t(-2));
    }
  return std::to_string(P.pairs().size()) + " pairs " + pairs.hex() + " generators " + gens.hex();
}

template <class Result>
std::string step2_hash(const Result& r)
{
  Hash changes, order;
  for(const auto* log : {&r.cut_cells, &r.filled_cells})
    for(const auto& c : *log) {
      changes.add(std::uint64_t(c.cell));
      changes.add(int(c.kind));
      changes.add(c.dimension);
      changes.add(std::uint64_t(c.birth));
      changes.add(std::uint64_t(c.death));
      changes.add(c.iteration);
    }
  for(std::size_t p = 0; p < r.filtration.size(); ++p) {
    order.add(std::uint64_t(r.filtration.cell(p)));
    order.add(r.filtration.time_at(p));
  }
  std::string betti;
  for(std::size_t b : r.betti)
    betti += (betti.empty() ? "" : ",") + std::to_string(b);
  return "betti (" + betti + ") " + std::to_string(r.iterations.size()) + " iterations " + (r.maximal ? "maximal" : "not maximal") +
         " cut " + std::to_string(r.cut_cells.size()) + " filled " + std::to_string(r.filled_cells.size()) + " changes " +
         changes.hex() + " order " + order.hex();
}

template <class Mesh>
std::string mesh_hash(const Mesh& m)
{
  Hash h;
  for(auto v : m.vertices()) {
    const auto& p = m.point(v);
    h.add(p.x());
    h.add(p.y());
    h.add(p.z());
  }
  auto label = m.template property_map<typename Mesh::Face_index, std::uint8_t>("f:label");
  for(auto f : m.faces()) {
    for(auto v : vertices_around_face(m.halfedge(f), m))
      h.add(std::uint32_t(v));
    if(label.second)
      h.add(label.first[f]);
  }
  return std::to_string(m.number_of_vertices()) + " vertices " + std::to_string(m.number_of_faces()) + " faces mesh " +
         h.hex();
}

template <class Result>
std::string pipeline_hash(const Result& r)
{
  std::string s = "(";
  for(std::size_t k = 0; k < r.input_betti.size(); ++k)
    s += (k ? "," : "") + std::to_string(r.input_betti[k]);
  s += ")->(";
  for(std::size_t k = 0; k < r.betti.size(); ++k)
    s += (k ? "," : "") + std::to_string(r.betti[k]);
  return s + ") " + (r.success() ? "ok" : "NOT ok") + " cut " + std::to_string(r.cut_cells) + " filled " +
         std::to_string(r.filled_cells) + " " + mesh_hash(r.mesh);
}

void line(const std::string& name, const std::string& text)
{
  std::printf("%-34s %s\n", name.c_str(), text.c_str());
  std::fflush(stdout);
}

std::vector<float> read_raw(const std::string& path, std::size_t n, bool is_float)
{
  std::FILE* in = std::fopen(path.c_str(), "rb");
  std::vector<float> v(n);
  bool ok = in != nullptr;
  if(ok && is_float)
    ok = std::fread(v.data(), 4, n, in) == n;
  else if(ok) {
    std::vector<unsigned char> b(n);
    ok = std::fread(b.data(), 1, n, in) == n;
    for(std::size_t i = 0; i < n; ++i)
      v[i] = float(b[i]);
  }
  if(in)
    std::fclose(in);
  if(!ok)
    throw std::runtime_error("cannot read " + path);
  return v;
}

// A field on a grid of any dimension: the sum of a few random waves.
template <int D>
std::vector<double> wave_field(const std::array<std::uint64_t, D>& n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.3, 1.5);
  std::uint64_t total = 1;
  for(auto x : n)
    total *= x;
  std::array<double, D> k1, k2;
  for(int a = 0; a < D; ++a) {
    k1[std::size_t(a)] = u(rng);
    k2[std::size_t(a)] = u(rng);
  }
  std::vector<double> v(total);
  std::normal_distribution<double> noise(0, 0.15);
  for(std::uint64_t i = 0; i < total; ++i) {
    std::uint64_t r = i;
    double s1 = 0, s2 = 0;
    for(int a = 0; a < D; ++a) {
      const double x = double(r % n[std::size_t(a)]);
      r /= n[std::size_t(a)];
      s1 += k1[std::size_t(a)] * x;
      s2 += k2[std::size_t(a)] * x;
    }
    v[i] = std::sin(s1) * std::cos(0.7 * s2) + noise(rng);
  }
  return v;
}

template <class Complex, class Values>
void step2_cases(const std::string& name, const Complex& K, const Values& values, std::size_t keep_b1)
{
  const auto f = TS::make_lower_star_filtration(K, values);
  const std::vector<std::size_t> target{1, keep_b1};
  line(name + " persistence", persistence_hash(K, f));
  line(name + " time", step2_hash(TS::simplify(K, f, TS::Target::betti_numbers(target))));
  line(name + " size", step2_hash(TS::simplify(K, f, TS::Target::betti_numbers(target),
                                               CGAL::parameters::geometric_measure(TS::Size_measure()))));
  line(name + " prefer-fill", step2_hash(TS::simplify(K, f, TS::Target::betti_numbers(target),
                                                      CGAL::parameters::geometric_measure(TS::Prefer_fill_measure()))));
}

void delaunay_case()
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using DT = CGAL::Delaunay_triangulation_3<K>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<K::Point_3> pts;
  for(int i = 0; i < 3000; ++i)
    pts.emplace_back(u(rng), u(rng), u(rng));
  DT dt(pts.begin(), pts.end());
  const TS::Triangulation_3_complex<DT> C(dt);
  std::vector<double> values(C.number_of_vertices());
  for(std::size_t v = 0; v < values.size(); ++v) {
    const auto& p = C.point(v);
    // a noisy solid torus around the z axis
    const double r = std::hypot(p.x(), p.y()) - 0.6;
    values[v] = std::hypot(r, p.z()) - 0.3 + 0.1 * std::sin(17 * p.x() + 5 * p.y() * p.z());
  }
  step2_cases("delaunay 3000", C, values, 1);
  // Rougher: spurious handles, voids and specks to remove.
  for(std::size_t v = 0; v < values.size(); ++v) {
    const auto& p = C.point(v);
    values[v] += 0.2 * std::sin(23 * p.x() + 1) * std::sin(19 * p.y() + 2) * std::sin(21 * p.z() + 3);
  }
  step2_cases("delaunay 3000 rough", C, values, 0);
}

} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && !std::strcmp(argv[1], "--quick");
  const std::string data = TOPOSIMP_SHARED_DATA_DIR;

  // Persistence on the persistence_benchmark inputs.
  for(std::uint64_t n : quick ? std::vector<std::uint64_t>{64} : std::vector<std::uint64_t>{128})
    for(double scale : {4.0, 12.0}) {
      const TS::Cubical_complex<3> grid({n, n, n});
      const auto f = TS::make_lower_star_filtration(grid, smooth_random_field(n, scale, 42));
      line("noise " + std::to_string(n) + " s" + std::to_string(int(scale)) + " persistence", persistence_hash(grid, f));
    }
  struct Vol
  {
    const char* file;
    std::array<std::uint64_t, 3> dims;
    bool is_float;
    double iso;
  };
  const Vol volumes[] = {{"neghip_66x66x66_uint8.raw", {66, 66, 66}, false, 40},
                         {"ironProt_68x68x68_uint8.raw", {68, 68, 68}, false, 128},
                         {"hydrogen_64x64x64_float32le.raw", {64, 64, 64}, true, 0.05},
                         {"vase_115x101x75_uint8.raw", {115, 101, 75}, false, 100}};
  for(const Vol& v : volumes) {
    const std::string path = data + "/converted/" + v.file;
    if(!std::filesystem::exists(path))
      continue;
    const TS::Cubical_complex<3> grid(v.dims);
    const auto f = TS::make_lower_star_filtration(grid, read_raw(path, v.dims[0] * v.dims[1] * v.dims[2], v.is_float),
                                                  v.iso, TS::Inside::above);
    line(std::string(v.file).substr(0, std::string(v.file).find('_')) + " persistence", persistence_hash(grid, f));
  }

  // Step 2 on the simplification_benchmark inputs, and other complexes.
  for(std::uint64_t n : quick ? std::vector<std::uint64_t>{64} : std::vector<std::uint64_t>{128, 192}) {
    const TS::Cubical_complex<3> grid({n, n, n});
    const auto f = TS::make_lower_star_filtration(grid, smooth_random_field(n, 6.0, 7));
    line("step 2 noise " + std::to_string(n), step2_hash(TS::simplify(grid, f, TS::Target::betti_numbers({1, 0, 0}))));
  }
  step2_cases("2d 120x90", TS::Cubical_complex<2>({120, 90}), wave_field<2>({120, 90}, 3), 4);
  step2_cases("4d 9^4", TS::Cubical_complex<4>({9, 9, 9, 9}), wave_field<4>({9, 9, 9, 9}, 5), 2);
  delaunay_case();

  // The volume pipeline on the pipeline_benchmark inputs.
  for(std::uint64_t n : quick ? std::vector<std::uint64_t>{64} : std::vector<std::uint64_t>{128, 192}) {
    TS::Scalar_volume v;
    v.dimension = 3;
    v.size = {n, n, n};
    const auto field = smooth_random_field(n, 8.0, 5);
    v.values.assign(field.begin(), field.end());
    TS::Shape_simplification_options opt;
    opt.target = TS::Target::betti_numbers({1, 0, 0});
    line("volume noise " + std::to_string(n), pipeline_hash(TS::simplify_volume(v, TS::Level_set{}, opt)));
  }
  for(const Vol& v : volumes) {
    const std::string path = data + "/converted/" + v.file;
    if(!std::filesystem::exists(path))
      continue;
    TS::Scalar_volume vol;
    vol.dimension = 3;
    vol.size = v.dims;
    const auto values = read_raw(path, v.dims[0] * v.dims[1] * v.dims[2], v.is_float);
    vol.values.assign(values.begin(), values.end());
    TS::Shape_simplification_options opt;
    opt.target = TS::Target::betti_numbers({1, 0, 0});
    line("volume " + std::string(v.file).substr(0, std::string(v.file).find('_')),
         pipeline_hash(TS::simplify_volume(vol, TS::Level_set{v.iso, TS::Inside::above}, opt)));
  }

  // The mesh pipeline, both complexes.
  struct Mesh_case
  {
    const char* file;
    TS::Mesh_complex complex;
    double resolution;
  };
  const std::vector<Mesh_case> meshes =
    quick ? std::vector<Mesh_case>{{"eight.off", TS::Mesh_complex::tetrahedral, 24}, {"torus.off", TS::Mesh_complex::cubical, 32}}
          : std::vector<Mesh_case>{{"eight.off", TS::Mesh_complex::tetrahedral, 0},
                                   {"fertility.off", TS::Mesh_complex::tetrahedral, 0},
                                   {"knot.off", TS::Mesh_complex::tetrahedral, 0},
                                   {"fertility.off", TS::Mesh_complex::cubical, 96},
                                   {"torus.off", TS::Mesh_complex::cubical, 0}};
  for(const auto& m : meshes) {
    const std::string path = data + "/meshes/closed/" + m.file;
    if(!std::filesystem::exists(path) || (m.complex == TS::Mesh_complex::tetrahedral && !TS::has_tetrahedral_mesh_route()))
      continue;
    TS::Mesh_simplification_options opt;
    opt.complex = m.complex;
    opt.resolution = m.resolution;
    opt.simplification.target = TS::Target::betti_numbers({1, 0, 0});
    const auto r = TS::simplify_mesh(TS::read_mesh(path), opt);
    line(std::string("mesh ") + m.file + " " + TS::to_string(m.complex), pipeline_hash(r.simplification));
  }
  return 0;
}
