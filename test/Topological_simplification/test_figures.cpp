// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Pictures of results: render_mesh_views() against geometry (a sphere's
// views are discs of the projected area; a labelled cube shows each colour
// only from the side its faces face; the axes point where matplotlib's views
// put them), write_png() against libpng's own reader, and the HTML report's
// mesh blocks decoded by Boost's base64 decoder (the browser itself is
// html_report_check.cpp's).

#include "support/labelled_meshes.h"
#include "support/png_oracle.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Topological_simplification/shapes/io/write_html_report.h>
#include <CGAL/Topological_simplification/shapes/io/write_png.h>
#include <CGAL/Topological_simplification/shapes/mesh_roughness.h>
#include <CGAL/Topological_simplification/shapes/render_mesh_views.h>

#include <boost/archive/iterators/binary_from_base64.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Point = CGAL::Epick::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

// An octahedron subdivided `levels` times, its points pushed onto the sphere.
Mesh sphere(const std::array<double, 3>& c, double radius, int levels)
{
  std::vector<std::array<double, 3>> p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<std::size_t, 3>> t = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                               {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for(int l = 0; l < levels; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> middle;
    const auto mid = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      auto it = middle.find(key);
      if(it != middle.end())
        return it->second;
      std::array<double, 3> m{};
      double n = 0;
      for(int k = 0; k < 3; ++k) {
        m[k] = p[a][k] + p[b][k];
        n += m[k] * m[k];
      }
      for(double& x : m)
        x /= std::sqrt(n);
      p.push_back(m);
      return middle[key] = p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> next;
    for(const auto& f : t) {
      const std::size_t a = mid(f[0], f[1]), b = mid(f[1], f[2]), d = mid(f[2], f[0]);
      next.insert(next.end(), {{f[0], a, d}, {a, f[1], b}, {d, b, f[2]}, {a, b, d}});
    }
    t = next;
  }
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(const auto& q : p)
    v.push_back(m.add_vertex(Point(c[0] + radius * q[0], c[1] + radius * q[1], c[2] + radius * q[2])));
  for(const auto& f : t)
    m.add_face(v[f[0]], v[f[1]], v[f[2]]);
  return m;
}

// An axis-aligned box [lo, hi], outward quads, each face's label given in the
// order -x, +x, -y, +y, -z, +z.
void add_box(Mesh& m, const std::array<double, 3>& lo, const std::array<double, 3>& hi,
             const std::array<std::uint8_t, 6>& labels)
{
  auto label = m.add_property_map<Mesh::Face_index, std::uint8_t>("f:label", 0).first;
  std::array<Mesh::Vertex_index, 8> v;
  for(int i = 0; i < 8; ++i)
    v[i] = m.add_vertex(Point(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]));
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for(int q = 0; q < 6; ++q) {
    const auto f = m.add_face(v[quads[q][0]], v[quads[q][1]], v[quads[q][2]], v[quads[q][3]]);
    REQUIRE(f != Mesh::null_face());
    label[f] = labels[q];
  }
}

struct Counts
{
  std::size_t background = 0, grey = 0, red = 0, blue = 0, other = 0;
  double sum_x[5] = {}, sum_y[5] = {};
};

// The pixel classes of the view at (ox, oy) of size `size`, with the mean
// position of each class.
Counts count_view(const std::vector<std::uint8_t>& rgb, int width, int ox, int oy, int size)
{
  Counts c;
  for(int y = oy; y < oy + size; ++y)
    for(int x = ox; x < ox + size; ++x) {
      const auto k = toposimp_test::classify_pixel(&rgb[3 * (std::size_t(y) * width + x)]);
      std::size_t* n[] = {&c.background, &c.grey, &c.red, &c.blue, &c.other};
      ++*n[int(k)];
      c.sum_x[int(k)] += x - ox + 0.5;
      c.sum_y[int(k)] += y - oy + 0.5;
    }
  return c;
}

} // namespace

TEST_CASE("render_mesh_views: each view of a sphere is a disc of the projected area, centred", "[figures]")
{
  const Mesh m = sphere({3, -2, 7}, 2.5, 5); // 8192 faces
  TS::Mesh_views_options opt;
  opt.view_size = 240;
  opt.supersampling = 1; // whole pixels, so that the count is the area
  const TS::Rgb_image img = TS::render_mesh_views(m, opt);
  REQUIRE(img.width == 480);
  REQUIRE(img.height == 480);
  // The bounding sphere fills 92 % of the view: a disc of radius 0.46 * 240.
  const double r = 0.46 * 240, disc = 3.14159265358979 * r * r;
  for(int v = 0; v < 4; ++v) {
    INFO("view " << v);
    const Counts c = count_view(img.rgb, img.width, (v % 2) * 240, (v / 2) * 240, 240);
    const double covered = double(c.grey + c.other);
    CHECK(c.red + c.blue == 0);
    CHECK(covered == Approx(disc).epsilon(0.01)); // the 5-level sphere is within 0.1 % of the round one
    CHECK(c.sum_x[1] / c.grey == Approx(120).margin(1));
    CHECK(c.sum_y[1] / c.grey == Approx(120).margin(1));
  }
}

TEST_CASE("render_mesh_views: a face's colour shows from its side only, and the axes are matplotlib's",
          "[figures]")
{
  // A unit cube, its top (+z) filled and its bottom (-z) cut, and a small
  // box beside it on +y, cut on every side.
  Mesh m;
  add_box(m, {0, 0, 0}, {1, 1, 1}, {0, 0, 0, 0, 1, 2});
  add_box(m, {0.4, 1.6, 0.4}, {0.6, 1.8, 0.6}, {1, 1, 1, 1, 1, 1});
  TS::Mesh_views_options opt;
  opt.view_size = 200;
  opt.views = {{85, 0}, {-60, 30}, {0, 0}, {0, 180}};
  const TS::Rgb_image img = TS::render_mesh_views(m, opt);
  const Counts above = count_view(img.rgb, img.width, 0, 0, 200);
  const Counts below = count_view(img.rgb, img.width, 200, 0, 200);
  const Counts front = count_view(img.rgb, img.width, 0, 200, 200);
  const Counts back = count_view(img.rgb, img.width, 200, 200, 200);
  // From above the filled top shows and the cut bottom does not; the small
  // box is seen from above too (red), on the right (+y) as in matplotlib.
  CHECK(above.blue > 5000);
  CHECK(above.red > 50);
  CHECK(above.sum_x[2] / above.red > 100 + 50);
  // From below: the cut bottom, never the filled top.
  CHECK(below.blue == 0);
  CHECK(below.red > 5000);
  // From +x (elevation 0) the top and bottom are edge-on: no blue; the small
  // box is on the right (+y is screen right), halfway up.
  CHECK(front.blue == 0);
  CHECK(front.red > 50);
  CHECK(front.sum_x[2] / front.red > 100 + 50);
  CHECK(front.sum_y[2] / front.red == Approx(100).margin(8));
  // From -x the small box is on the left.
  CHECK(back.red > 50);
  CHECK(back.sum_x[2] / back.red < 100 - 50);
  // The cube hides what is behind it: the grey sides of the cube are seen
  // from the front, never the small box's far faces through it.
  CHECK(front.grey > 5000);
}

TEST_CASE("render_mesh_views: options out of range are refused, an empty mesh draws the background",
          "[figures][errors]")
{
  const Mesh m = sphere({0, 0, 0}, 1, 1);
  TS::Mesh_views_options opt;
  opt.view_size = 8;
  CHECK_THROWS_AS(TS::render_mesh_views(m, opt), TS::Invalid_input);
  opt = {};
  opt.supersampling = 0;
  CHECK_THROWS_AS(TS::render_mesh_views(m, opt), TS::Invalid_input);
  opt = {};
  opt.views.clear();
  CHECK_THROWS_AS(TS::render_mesh_views(m, opt), TS::Invalid_input);
  opt = {};
  opt.view_size = 32;
  opt.views = {{10, 20}, {30, 40}, {50, 60}};
  const TS::Rgb_image empty = TS::render_mesh_views(Mesh(), opt);
  CHECK(empty.width == 64);
  CHECK(empty.height == 64);
  for(std::uint8_t b : empty.rgb)
    CHECK(b == 255);
}

TEST_CASE("write_png: libpng's reader gives back every pixel; bad pictures and paths are refused", "[figures][io]")
{
  const std::string dir = (std::filesystem::temp_directory_path() / "toposimp_figures").string();
  std::filesystem::create_directories(dir);
  TS::Rgb_image img;
  img.width = 37;
  img.height = 23;
  for(int y = 0; y < img.height; ++y)
    for(int x = 0; x < img.width; ++x)
      img.rgb.insert(img.rgb.end(), {std::uint8_t(7 * x), std::uint8_t(11 * y), std::uint8_t(x * y)});
  const std::string path = dir + "/pixels.png";
  TS::write_png(path, img);
  const auto back = toposimp_test::decode_png(path);
  INFO(back.message);
  REQUIRE(back.ok);
  CHECK(back.width == 37);
  CHECK(back.height == 23);
  CHECK(back.rgb == img.rgb);

  // A figure of a sphere, decoded: what render_mesh_views() drew.
  const TS::Rgb_image fig = TS::render_mesh_views(sphere({0, 0, 0}, 1, 3));
  TS::write_png(dir + "/sphere.png", fig);
  const auto sphere_back = toposimp_test::decode_png(dir + "/sphere.png");
  REQUIRE(sphere_back.ok);
  CHECK(sphere_back.rgb == fig.rgb);

  TS::Rgb_image wrong = img;
  wrong.rgb.pop_back();
  CHECK_THROWS_WITH(TS::write_png(dir + "/wrong.png", wrong), Catch::Contains("wrong.png"));
  CHECK_FALSE(std::filesystem::exists(dir + "/wrong.png"));
  CHECK_THROWS_WITH(TS::write_png(dir + "/no/such/folder/x.png", img), Catch::Contains("no/such/folder/x.png"));
  // A failed write leaves the old file.
  CHECK_THROWS_AS(TS::write_png(path, wrong), TS::Invalid_input);
  CHECK(toposimp_test::decode_png(path).rgb == img.rgb);
  std::filesystem::remove_all(dir);
}

namespace {

// A torus of rings x sides quads: ring angles below 30 degrees cut, and one
// triangle of every seventh ring filled.
Mesh labelled_torus(int rings, int sides)
{
  return toposimp_test::labelled_torus<Mesh>(rings, sides, [&](int i, int, int k) {
    return 360.0 * i / rings < 30 ? 1 : (k == 1 && i % 7 == 3) ? 2 : 0;
  });
}

// The little-endian words of one base64 block of the page.
template <class Word>
std::vector<Word> decode_block(const std::string& html, const std::string& id)
{
  const std::string open = "id=\"" + id + "\">";
  const std::size_t from = html.find(open), to = html.find("</script>", from);
  REQUIRE(from != std::string::npos);
  std::string text;
  for(char c : html.substr(from + open.size(), to - from - open.size()))
    if(c != '\n')
      text += c;
  const std::size_t padding = text.size() - text.find_last_not_of('=') - 1;
  std::replace(text.begin(), text.end(), '=', 'A');
  using namespace boost::archive::iterators;
  using Decoder = transform_width<binary_from_base64<std::string::const_iterator>, 8, 6>;
  std::string raw(Decoder(text.cbegin()), Decoder(text.cend()));
  raw.resize(raw.size() - padding);
  REQUIRE(raw.size() % sizeof(Word) == 0);
  std::vector<Word> words(raw.size() / sizeof(Word));
  for(std::size_t i = 0; i < words.size(); ++i)
    for(std::size_t b = 0; b < sizeof(Word); ++b)
      words[i] |= Word(std::uint8_t(raw[i * sizeof(Word) + b])) << (8 * b);
  return words;
}

} // namespace

TEST_CASE("write_html_report: the mesh blocks decode to the mesh's points and its triangles grouped by label",
          "[figures][html]")
{
  const std::string dir = (std::filesystem::temp_directory_path() / "toposimp_html_blocks").string();
  std::filesystem::create_directories(dir);
  const Mesh m = labelled_torus(36, 12);
  const nlohmann::json report = {{"success", false}, {"reason", "a <reason>"}, {"input", {{"betti", {1, 1, 0}}}}};
  TS::write_html_report(dir + "/r.html", report, m, "");
  std::ifstream in(dir + "/r.html");
  std::stringstream text;
  text << in.rdbuf();
  const std::string html = text.str();
  CHECK_THAT(html, Catch::Contains("Failed.</span> a &lt;reason&gt;"));

  const auto points = decode_block<std::uint16_t>(html, "mesh-points");
  const auto triangles = decode_block<std::uint32_t>(html, "mesh-triangles");
  REQUIRE(points.size() == 3 * m.number_of_vertices());
  REQUIRE(triangles.size() == 3 * m.number_of_faces());
  // The points, back in the mesh's frame: within a 16-bit step of the cube
  // [-4, 4] x [-4, 4] x [-4, 4] (centre 0, half size 4).
  std::size_t i = 0;
  for(auto v : m.vertices()) {
    for(int k = 0; k < 3; ++k)
      CHECK(std::abs((points[3 * i + k] / 32767.5 - 1) * 4 - m.point(v)[k]) < 4.0 / 32767);
    ++i;
  }
  // The groups' sizes, and each group holds exactly the triangles of its label.
  std::smatch groups;
  REQUIRE(std::regex_search(html, groups, std::regex("data-groups=\"\\[(\\d+),(\\d+),(\\d+)\\]\"")));
  const auto label = m.property_map<Mesh::Face_index, std::uint8_t>("f:label").first;
  std::multiset<std::array<std::uint32_t, 3>> expected[3], found[3];
  for(auto f : m.faces()) {
    std::array<std::uint32_t, 3> t{};
    int j = 0;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      t[j++] = std::uint32_t(v);
    expected[label[f]].insert(t);
  }
  std::size_t at = 0;
  for(int g = 0; g < 3; ++g) {
    const std::size_t n = std::stoul(groups[g + 1]);
    CHECK(n == expected[g].size());
    for(std::size_t t = 0; t < n; ++t, ++at)
      found[g].insert({triangles[3 * at], triangles[3 * at + 1], triangles[3 * at + 2]});
    CHECK(found[g] == expected[g]);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("write_html_report: a mesh above the display budget is decimated for display only, and says so",
          "[figures][html]")
{
  const Mesh m = labelled_torus(400, 100); // 80 000 triangles
  const auto shown = TS::internal::display_mesh(m, 20000);
  CHECK(shown.decimated);
  CHECK(shown.mesh_triangles == 80000);
  CHECK(shown.labels.size() <= 20000);
  CHECK(shown.labels.size() > 5000);
  for(std::uint32_t t : shown.triangles)
    CHECK(t < shown.points.size() / 3);
  // The cut band (a twelfth of the ring) keeps about its share of the triangles.
  const double cut = double(std::count(shown.labels.begin(), shown.labels.end(), 1)) / shown.labels.size();
  CHECK(cut == Approx(1.0 / 12).epsilon(0.3));
  CHECK_FALSE(TS::internal::display_mesh(m, 80000).decimated);

  const std::string dir = (std::filesystem::temp_directory_path() / "toposimp_html_budget").string();
  std::filesystem::create_directories(dir);
  TS::Html_report_options opt;
  opt.display_triangles = 20000;
  TS::write_html_report(dir + "/r.html", nlohmann::json::object(), m, "", opt);
  std::ifstream in(dir + "/r.html");
  std::stringstream text;
  text << in.rdbuf();
  CHECK_THAT(text.str(), Catch::Contains(" of 80000 triangles shown: decimated for display only"));
  CHECK_THROWS_WITH(TS::write_html_report(dir + "/no/such/r.html", nlohmann::json::object(), m, ""),
                    Catch::Contains("no/such/r.html"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("mesh_roughness: the angles between adjacent normals of solids whose angles are known", "[figures]")
{
  // A regular tetrahedron: every dihedral angle is acos(1/3), so adjacent
  // normals are 180 - 70.5288 degrees apart.
  Mesh t;
  const auto a = t.add_vertex(Point(1, 1, 1)), b = t.add_vertex(Point(1, -1, -1)), c = t.add_vertex(Point(-1, 1, -1)),
             d = t.add_vertex(Point(-1, -1, 1));
  t.add_face(a, b, c);
  t.add_face(a, c, d);
  t.add_face(a, d, b);
  t.add_face(b, d, c);
  const TS::Mesh_roughness rt = TS::mesh_roughness(t);
  CHECK(rt.unchanged_faces == 4);
  CHECK(rt.changed_faces == 0);
  CHECK(rt.unchanged_degrees == Approx(180 - std::acos(1.0 / 3) * 180 / 3.14159265358979).epsilon(1e-9));

  // A cube of quads (every neighbour at 90 degrees), its top filled and its
  // bottom cut; far from the origin, to see that the normals do not suffer.
  Mesh q;
  add_box(q, {1e6, 1e6, 1e6}, {1e6 + 1, 1e6 + 1, 1e6 + 1}, {0, 0, 0, 0, 1, 2});
  const TS::Mesh_roughness rq = TS::mesh_roughness(q);
  CHECK(rq.changed_faces == 2);
  CHECK(rq.unchanged_faces == 4);
  CHECK(rq.changed_degrees == Approx(90).epsilon(1e-6));
  CHECK(rq.unchanged_degrees == Approx(90).epsilon(1e-6));

  // A finer sphere is smoother: the angle shrinks with the edge length
  // (about halving with each subdivision).
  const double coarse = TS::mesh_roughness(sphere({0, 0, 0}, 1, 3)).unchanged_degrees;
  const double fine = TS::mesh_roughness(sphere({0, 0, 0}, 1, 4)).unchanged_degrees;
  CHECK(fine < coarse);
  CHECK(fine / coarse == Approx(0.5).epsilon(0.1));
}
