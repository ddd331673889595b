// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The HTML report in a real browser: headless Chromium opens pages written
// by write_html_report() (and, given the tool, the demo's) from files, and
// this program checks what the browser did, not what the writer meant:
// - the viewer says it drew its first frame, within 2 s of navigation start
//   for a 200 k-triangle mesh, with no script error and no error or WebGL
//   message on the browser's console;
// - a screenshot (decoded by libpng) shows, inside the canvas, the surface
//   colour, and the cut and fill colours exactly when the mesh has them;
// - '#hide=unchanged,fills' leaves only the cuts drawn;
// - the page fetches nothing (no link, src or url()).
// Exit 77 (skipped) without Chromium.
//
//   toposimp_html_report_check [TOPO_SIMPLIFY]

#include "support/labelled_meshes.h"
#include "support/png_oracle.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Topological_simplification/persistence/Persistence_diagram_svg.h>
#include <CGAL/Topological_simplification/shapes/io/write_html_report.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Point = CGAL::Epick::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

int failures = 0;

void check(bool ok, const std::string& what)
{
  std::cout << (ok ? "  ok     " : "  FAILED ") << what << "\n";
  failures += !ok;
}

std::string read_text(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string find_chromium()
{
  for(const char* name : {"chromium", "chromium-browser", "google-chrome"})
    if(std::system(("command -v " + std::string(name) + " > /dev/null 2>&1").c_str()) == 0)
      return name;
  return "";
}

// A torus of `rings` x `sides` quads whose ring angles in [0, 20) degrees
// are labelled `first`, in [180, 200) `second`.
Mesh torus(int rings, int sides, std::uint8_t first, std::uint8_t second)
{
  return toposimp_test::labelled_torus<Mesh>(rings, sides, [&](int i, int, int) {
    const double degrees = 360.0 * i / rings;
    return degrees < 20 ? first : (degrees >= 180 && degrees < 200) ? second : 0;
  });
}

struct Page
{
  std::map<std::string, std::string> data; // the body's data-* attributes
  std::string console;                      // the browser's log lines of the page's console
  std::string dom;
};

std::string browser_command(const std::string& chromium, const std::string& dir, const std::string& what)
{
  static int profile = 0;
  return "timeout 120 " + chromium + " --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader" +
         " --force-device-scale-factor=1 --window-size=1280,900 --hide-scrollbars --no-first-run" +
         " --user-data-dir=" + dir + "/profile" + std::to_string(profile++) + " --enable-logging=stderr --v=0 " + what;
}

Page open_page(const std::string& chromium, const std::string& dir, const std::string& url)
{
  const std::string dom = dir + "/dom.html", log = dir + "/browser.log";
  const int rc = std::system((browser_command(chromium, dir, "--dump-dom '" + url + "'") + " > " + dom + " 2> " + log).c_str());
  Page p;
  p.dom = read_text(dom);
  check(rc == 0, "Chromium opened " + url);
  std::smatch body;
  const std::string dom_text = p.dom;
  if(std::regex_search(dom_text, body, std::regex("<body([^>]*)>"))) {
    const std::string attrs = body[1];
    const std::regex attr("data-([a-z-]+)=\"([^\"]*)\"");
    for(auto it = std::sregex_iterator(attrs.begin(), attrs.end(), attr); it != std::sregex_iterator(); ++it)
      p.data[(*it)[1]] = (*it)[2];
  }
  std::istringstream lines(read_text(log));
  for(std::string line; std::getline(lines, line);)
    if(line.find("CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos)
      p.console += line + "\n";
  return p;
}

struct Canvas_counts
{
  std::size_t grey = 0, red = 0, blue = 0, other = 0, background = 0;
};

// The pixel classes inside the canvas of a screenshot of `url`.
Canvas_counts screenshot_canvas(const std::string& chromium, const std::string& dir, const std::string& url,
                                const std::string& rect)
{
  const std::string png = dir + "/shot.png";
  std::filesystem::remove(png);
  const int rc = std::system(
    (browser_command(chromium, dir, "--screenshot=" + png + " '" + url + "'") + " > /dev/null 2>&1").c_str());
  check(rc == 0, "Chromium took a screenshot of " + url);
  Canvas_counts c;
  const auto shot = toposimp_test::decode_png(png);
  check(shot.ok, "the screenshot decodes (libpng)" + (shot.ok ? std::string() : ": " + shot.message));
  int x = 0, y = 0, w = 0, h = 0;
  if(!shot.ok || std::sscanf(rect.c_str(), "%d,%d,%d,%d", &x, &y, &w, &h) != 4)
    return c;
  // One pixel inside the border, and inside the picture.
  for(int j = std::max(0, y + 2); j < std::min(shot.height, y + h - 2); ++j)
    for(int i = std::max(0, x + 2); i < std::min(shot.width, x + w - 2); ++i)
      switch(toposimp_test::classify_pixel(&shot.rgb[3 * (std::size_t(j) * shot.width + i)])) {
      case toposimp_test::Pixel_class::grey: ++c.grey; break;
      case toposimp_test::Pixel_class::red: ++c.red; break;
      case toposimp_test::Pixel_class::blue: ++c.blue; break;
      case toposimp_test::Pixel_class::background: ++c.background; break;
      default: ++c.other;
      }
  std::cout << "         canvas pixels: " << c.grey << " grey, " << c.red << " red, " << c.blue << " blue, "
            << c.other << " blended, " << c.background << " background\n";
  return c;
}

// The checks every page passes: drawn, no errors.
void check_opened(const Page& p, const std::string& name)
{
  const auto at = [&](const char* k) { auto it = p.data.find(k); return it == p.data.end() ? std::string() : it->second; };
  check(at("viewer") == "drawn", name + ": the viewer drew its frame (data-viewer=" + at("viewer") + ")");
  check(at("errors") == "0", name + ": no script error (data-errors=" + at("errors") + ")");
  check(p.console.empty(), name + ": nothing on the browser's console" + (p.console.empty() ? "" : ":\n" + p.console));
}

nlohmann::json sample_report()
{
  return {{"success", true},
          {"input", {{"betti", {1, 1, 0}}}},
          {"target", {{"betti", {1, 1, 0}}, {"rule", "(1, 1, 0)"}}},
          {"achieved", {{"betti", {1, 1, 0}}}},
          {"cuts", 12},
          {"fills", 34},
          {"warnings", {"a <warning> & its escaping"}},
          {"timings", {{"total", 1.5}}}};
}

std::string sample_diagram()
{
  std::ostringstream svg;
  TS::write_persistence_diagram_svg(svg, std::vector<TS::Diagram_point>{{0, -1, 0.5}, {1, -0.5, 2}, {0, -2}}, {});
  return svg.str();
}

} // namespace

int main(int argc, char** argv)
{
  const std::string chromium = find_chromium();
  if(chromium.empty()) {
    std::cout << "skipped: no Chromium (chromium, chromium-browser or google-chrome) on PATH\n";
    return 77;
  }
  const std::string dir = (std::filesystem::temp_directory_path() / ("toposimp_html_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);

  // A 200 k-triangle torus with a band of cuts and a band of fills.
  std::cout << "a 200 k-triangle mesh with cuts and fills\n";
  const Mesh big = torus(500, 200, 1, 2);
  const std::string page = dir + "/torus.html";
  const auto t0 = std::chrono::steady_clock::now();
  TS::write_html_report(page, sample_report(), big, sample_diagram());
  const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string html = read_text(page);
  std::cout << "         " << big.number_of_faces() << " triangles, page " << html.size() / 1e6 << " MB, written in "
            << write_s << " s\n";
  check(std::regex_search(html, std::regex("<link|\\ssrc=|url\\(")) == false, "the page loads nothing else");
  std::string rest = std::regex_replace(html, std::regex("xmlns=\"http://www\\.w3\\.org/2000/svg\""), "");
  check(rest.find("http") == std::string::npos, "the page names no address (but the SVG namespace)");
  check(html.find("a &lt;warning&gt; &amp; its escaping") != std::string::npos, "report text is escaped");
  check(html.find("<svg") != std::string::npos, "the persistence diagram is inline");

  // The load time is the best of three loads (a timing, not a count: the
  // first load also warms the disk cache and the browser's own files).
  Page p;
  double ms = 1e9;
  for(int attempt = 0; attempt < 3 && ms >= 2000; ++attempt) {
    p = open_page(chromium, dir, "file://" + page);
    check_opened(p, "torus");
    const auto number = [&](const char* k) { return p.data.count(k) ? std::atof(p.data.at(k).c_str()) : 1e9; };
    ms = std::min(ms, number("first-frame-ms"));
    std::cout << "         first frame " << number("first-frame-ms") << " ms after navigation start, of which "
              << number("context-ms") << " ms making the WebGL context\n";
  }
  check(ms < 2000, "the 200 k-triangle page opens in under 2 s (best of up to three loads: " +
                     std::to_string(int(ms)) + " ms)");
  const std::string rect = p.data.count("canvas-rect") ? p.data.at("canvas-rect") : "";
  const Canvas_counts all = screenshot_canvas(chromium, dir, "file://" + page, rect);
  check(all.grey > 5000 && all.red > 300 && all.blue > 300, "the canvas shows the surface, the cuts and the fills");
  const Canvas_counts cuts = screenshot_canvas(chromium, dir, "file://" + page + "#hide=unchanged,fills", rect);
  check(cuts.red > 300 && cuts.grey == 0 && cuts.blue == 0, "#hide=unchanged,fills leaves only the cuts");

  std::cout << "a mesh without cuts or fills\n";
  const std::string plain = dir + "/plain.html";
  TS::write_html_report(plain, sample_report(), torus(60, 24, 0, 0), "");
  const Page q = open_page(chromium, dir, "file://" + plain);
  check_opened(q, "plain torus");
  const Canvas_counts none = screenshot_canvas(chromium, dir, "file://" + plain, q.data.count("canvas-rect") ? q.data.at("canvas-rect") : "");
  check(none.grey > 5000 && none.red == 0 && none.blue == 0, "the canvas shows the surface and no cut or fill colour");

  if(argc > 1) {
    std::cout << "the tool's demo report\n";
    const std::string demo = dir + "/demo.html";
    const int rc = std::system(("cd " + dir + " && " + std::string(argv[1]) + " --quiet --html " + demo).c_str());
    check(rc == 0, "topo_simplify's demo ran with --html");
    const Page d = open_page(chromium, dir, "file://" + demo);
    check_opened(d, "demo");
    const Canvas_counts c = screenshot_canvas(chromium, dir, "file://" + demo, d.data.count("canvas-rect") ? d.data.at("canvas-rect") : "");
    check(c.grey > 5000, "the demo's canvas shows its surface");
    check(d.dom.find("Target reached") != std::string::npos, "the demo's page says the target was reached");
  }
  std::filesystem::remove_all(dir);
  std::cout << (failures ? "FAILED: " + std::to_string(failures) + " checks" : std::string("all checks passed")) << "\n";
  return failures ? 1 : 0;
}
