// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A run's report as one self-contained HTML page, to look at in a browser:
// the Betti numbers, targets, checks, iterations and timings of the JSON
// report, the persistence diagram (inline SVG) and an interactive 3D view
// of the output mesh, cuts and fills in their colours. Nothing is fetched
// from the network; the page works from a file.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_HTML_REPORT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_HTML_REPORT_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Staged_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/display_mesh.h>
#include <CGAL/Topological_simplification/shapes/io/internal/html_report_sections.h>
#include <CGAL/Topological_simplification/shapes/io/internal/html_report_viewer.h>

#include <CGAL/Surface_mesh.h>

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `write_html_report()`. Colours are RGB in [0, 1], those of
/// `Mesh_views_options` by default.
struct Html_report_options
{
  std::string title = "Topological simplification"; ///< the page's heading and title
  /// Meshes of more triangles are decimated for the view (points clustered
  /// on a grid until at most this many remain); the page says so. Display
  /// only: the mesh files are not touched.
  std::size_t display_triangles = 2000000;
  std::array<double, 3> surface = {0.75, 0.75, 0.75}; ///< unchanged faces
  std::array<double, 3> cut = {0.9, 0.2, 0.2};        ///< faces of cuts
  std::array<double, 3> fill = {0.2, 0.4, 0.95};      ///< faces of fills
};

namespace internal {

// Little-endian bytes of `words`, base64, in lines of 76 characters.
template <class Word>
std::string base64_of(const std::vector<Word>& words)
{
  std::vector<char> raw;
  raw.reserve(words.size() * sizeof(Word));
  for(Word w : words)
    for(std::size_t b = 0; b < sizeof(Word); ++b)
      raw.push_back(char((std::uint64_t(w) >> (8 * b)) & 0xff));
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::vector<char>::const_iterator, 6, 8>>;
  std::string text(Encoder(raw.cbegin()), Encoder(raw.cend()));
  text.append((3 - raw.size() % 3) % 3, '=');
  std::string lines;
  lines.reserve(text.size() + text.size() / 76 + 1);
  for(std::size_t i = 0; i < text.size(); i += 76)
    lines.append(text, i, 76).push_back('\n');
  return lines;
}

// An SVG document as an element of the page (without its XML declaration).
inline std::string inline_svg(const std::string& svg)
{
  const auto start = svg.find("<svg");
  return start == std::string::npos ? std::string() : svg.substr(start);
}

inline std::string colour_json(const std::array<double, 3>& c)
{
  return std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Writes the HTML report of a run to `path`: `report` is its JSON report
/// (`simplification_report()`, or the `topo_simplify` tool's, which adds
/// files, checks and timings), `mesh` its output mesh (faces labelled by an
/// `"f:label"` property: 0 unchanged, 1 cut, 2 filled) and `diagram_svg` the
/// persistence diagram of its input (`write_persistence_diagram_svg()`'s
/// text; empty for none). The 3D view needs WebGL 2 and says so when the
/// browser has none. Staged like every output (`Staged_file`).
///
/// \throws Invalid_input naming `path` if it cannot be written.
template <class Point>
void write_html_report(const std::string& path, const nlohmann::json& report, const CGAL::Surface_mesh<Point>& mesh,
                       const std::string& diagram_svg, const Html_report_options& options = {})
{
  using internal::html_escape;
  const internal::Display_mesh shown = internal::display_mesh(mesh, options.display_triangles);
  // The triangles grouped by label, so that the viewer draws each group in
  // one call with one colour and shares the points.
  std::size_t counts[3] = {0, 0, 0};
  for(std::uint8_t l : shown.labels)
    ++counts[l < 3 ? l : 0];
  std::vector<std::uint32_t> grouped(shown.triangles.size());
  {
    std::size_t next[3] = {0, counts[0], counts[0] + counts[1]};
    for(std::size_t t = 0; t < shown.labels.size(); ++t) {
      const std::size_t at = 3 * next[shown.labels[t] < 3 ? shown.labels[t] : 0]++;
      std::copy(shown.triangles.begin() + 3 * t, shown.triangles.begin() + 3 * t + 3, grouped.begin() + at);
    }
  }
  std::string note = std::to_string(shown.labels.size()) + " triangles shown";
  if(shown.decimated)
    note = std::to_string(shown.labels.size()) + " of " + std::to_string(shown.mesh_triangles) +
           " triangles shown: decimated for display only (points merged on a grid); the mesh files are complete";
  note += ". " + std::to_string(counts[1]) + " cut, " + std::to_string(counts[2]) +
          " filled. Drag to turn, wheel to zoom, double click to reset.";

  write_staged_stream(path, [&](std::ostream& out) {
    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" << html_escape(options.title)
        << "</title>\n<style>" << internal::html_report_style() << "</style></head>\n<body>\n"
        << internal::html_report_header(report, options.title) << "<main>\n<div id=\"viewer\">\n"
        << "<canvas id=\"view\" data-groups=\"[" << counts[0] << "," << counts[1] << "," << counts[2]
        << "]\" data-colours=\"[" << internal::colour_json(options.surface) << ","
        << internal::colour_json(options.cut) << "," << internal::colour_json(options.fill) << "]\"></canvas>\n"
        << "<div class=\"controls\">"
        << "<label><input type=\"checkbox\" id=\"show-unchanged\" checked> unchanged surface</label>"
        << "<label><input type=\"checkbox\" id=\"show-cuts\" checked> <span class=\"swatch\" style=\"background:"
        << "rgb(" << int(255 * options.cut[0]) << "," << int(255 * options.cut[1]) << "," << int(255 * options.cut[2])
        << ")\"></span> cuts</label>"
        << "<label><input type=\"checkbox\" id=\"show-fills\" checked> <span class=\"swatch\" style=\"background:"
        << "rgb(" << int(255 * options.fill[0]) << "," << int(255 * options.fill[1]) << ","
        << int(255 * options.fill[2]) << ")\"></span> fills</label></div>\n"
        << "<p class=\"note\" id=\"viewer-status\">" << html_escape(note) << "</p>\n</div>\n<div>\n"
        << internal::html_betti_table(report) << internal::html_changes_and_checks(report)
        << internal::html_messages(report) << "</div>\n</main>\n<section class=\"wide\">\n";
    if(!diagram_svg.empty())
      out << "<h2>Persistence diagram of the input</h2>\n" << internal::inline_svg(diagram_svg) << "\n";
    out << internal::html_iterations_table(report);
    if(const auto* timings = internal::html_find(report, "timings"))
      out << internal::html_key_table("Timings (seconds)", *timings);
    out << "<details><summary>The whole report (JSON)</summary><pre>" << html_escape(report.dump(2))
        << "</pre></details>\n</section>\n"
        << "<script type=\"application/octet-stream\" id=\"mesh-points\">\n" << internal::base64_of(shown.points)
        << "</script>\n<script type=\"application/octet-stream\" id=\"mesh-triangles\">\n"
        << internal::base64_of(grouped) << "</script>\n<script>" << internal::html_report_viewer_script()
        << "</script>\n</body></html>\n";
  });
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_HTML_REPORT_H
