// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An SVG persistence diagram: birth against death, one colour per dimension,
// the diagonal, the active quadrant (birth < 0 < death), essential classes on
// a line at the top; density binning beyond a point budget.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_DIAGRAM_SVG_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_DIAGRAM_SVG_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationPersistence
/// One point of a persistence diagram: a class of `dimension` born at time `birth`, dying at
/// `death` (`+infinity` for an essential class).
struct Diagram_point
{
  int dimension = 0;                                       ///< dimension of the class
  double birth = 0;                                        ///< birth time
  double death = std::numeric_limits<double>::infinity();  ///< death time, `+infinity` if essential
};

/// \ingroup PkgTopologicalSimplificationPersistence
/// Options of `write_persistence_diagram_svg()`.
struct Diagram_svg_options
{
  std::string title;                 ///< shown above the diagram when not empty
  std::string x_label = "birth";     ///< horizontal axis
  std::string y_label = "death";     ///< vertical axis
  int width = 720;                   ///< of the picture, in pixels (at least 240)
  int height = 640;                  ///< of the picture, in pixels (at least 240)
  /// Up to this many points are drawn as circles; beyond it, each dimension is drawn as a
  /// grid of squares whose opacity grows with the log of the count, so that a diagram of
  /// millions of points stays a file of at most a few MB.
  std::size_t point_budget = 20000;
  int bins = 56;                     ///< squares per axis in binned mode (at most)
  double point_radius = 2.5;         ///< circle radius, pixels
};

namespace internal {
namespace diagram_svg {

inline std::string escape(const std::string& s)
{
  std::string r;
  for(char c : s) {
    switch(c) {
    case '&': r += "&amp;"; break;
    case '<': r += "&lt;"; break;
    case '>': r += "&gt;"; break;
    case '"': r += "&quot;"; break;
    default:
      if(static_cast<unsigned char>(c) >= 32 || c == '\t')
        r += c;
    }
  }
  return r;
}

inline const char* colour(std::size_t d)
{
  static const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                  "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  return palette[d % 8];
}

inline std::string num(double x, const char* fmt = "%.1f")
{
  char b[64];
  std::snprintf(b, sizeof b, fmt, x);
  return b;
}

// Round tick positions covering [lo, hi]: steps of 1, 2 or 5 times a power of 10.
inline std::vector<double> ticks(double lo, double hi, double& step)
{
  const double raw = (hi - lo) / 8;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  step = p;
  for(double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if(m * p >= raw) {
      step = m * p;
      break;
    }
  std::vector<double> t;
  for(double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9 && t.size() < 50; v += step)
    t.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

inline std::string tick_label(double v, double step)
{
  int digits = 0; // as many decimals as the step needs
  while(digits < 12 && std::fabs(step * std::pow(10.0, digits) - std::round(step * std::pow(10.0, digits))) > 1e-6)
    ++digits;
  char b[64];
  if(std::fabs(v) >= 1e6 || (v != 0 && std::fabs(v) < 1e-4))
    std::snprintf(b, sizeof b, "%.3g", v);
  else
    std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

} // namespace diagram_svg
} // namespace internal

/// \ingroup PkgTopologicalSimplificationPersistence
/// Writes the persistence diagram of `points` as a standalone SVG picture: birth (x) against
/// death (y) on the same scale, the diagonal, the lines birth = 0 and death = 0 bounding the
/// lightly shaded active quadrant (birth < 0 < death: the classes of the shape {f < 0}),
/// essential classes (death = +infinity) on a line at the top marked "∞", tick values, axis
/// labels, and a legend with one colour and the point counts per dimension (H0, H1, ...).
/// Points whose birth is not finite or whose death is NaN, and negative dimensions, are left
/// out (the legend counts them as omitted). Beyond `options.point_budget` points the diagram is
/// binned (see `Diagram_svg_options`).
inline void write_persistence_diagram_svg(std::ostream& out, const std::vector<Diagram_point>& points,
                                          const Diagram_svg_options& options = {})
{
  using namespace internal::diagram_svg;
  // Dimensions present, counts, value range.
  std::vector<int> dims;
  double lo = 0, hi = 0;
  std::size_t drawable = 0, omitted = 0;
  auto usable = [](const Diagram_point& p) {
    return p.dimension >= 0 && std::isfinite(p.birth) && !std::isnan(p.death) && p.death != -HUGE_VAL;
  };
  for(const Diagram_point& p : points) {
    if(!usable(p)) {
      ++omitted;
      continue;
    }
    ++drawable;
    lo = std::min(lo, p.birth);
    hi = std::max(hi, p.birth);
    if(std::isfinite(p.death)) {
      lo = std::min(lo, p.death);
      hi = std::max(hi, p.death);
    }
    if(std::find(dims.begin(), dims.end(), p.dimension) == dims.end())
      dims.push_back(p.dimension);
  }
  std::sort(dims.begin(), dims.end());
  std::vector<std::size_t> finite_count(dims.size(), 0), essential_count(dims.size(), 0);
  auto slot = [&](int d) { return std::size_t(std::lower_bound(dims.begin(), dims.end(), d) - dims.begin()); };
  for(const Diagram_point& p : points)
    if(usable(p))
      ++(std::isfinite(p.death) ? finite_count : essential_count)[slot(p.dimension)];
  lo = std::max(lo, -1e300); // keeps hi - lo finite
  hi = std::min(hi, 1e300);
  if(!(hi > lo)) {
    lo -= 1;
    hi += 1;
  }
  {
    const double pad = 0.04 * (hi - lo);
    lo -= pad;
    hi += pad;
  }
  const bool binned = drawable > options.point_budget;

  // Layout: title, ∞ strip, square plot, legend on the right.
  const double W = std::max(240, options.width), H = std::max(240, options.height);
  const double top_title = options.title.empty() ? 12 : 40;
  const double left = 72, legend_w = 170, bottom = 52;
  const double strip = 26; // between the ∞ line and the top of the plot
  const double S = std::max(80.0, std::min(W - left - legend_w - 16, H - top_title - strip - 14 - bottom));
  const double top = top_title + 14 + strip, inf_y = top - strip + 6;
  auto X = [&](double b) { return left + (std::min(std::max(b, lo), hi) - lo) / (hi - lo) * S; };
  auto Y = [&](double d) {
    return std::isfinite(d) ? top + S - (std::min(std::max(d, lo), hi) - lo) / (hi - lo) * S : inf_y;
  };

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
      << ' ' << H << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n"
      << "<desc>Persistence diagram: " << drawable << " points" << (binned ? ", density-binned" : "") << "</desc>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H << "\" fill=\"white\"/>\n";
  if(!options.title.empty())
    out << "<text x=\"" << num(left + S / 2) << "\" y=\"26\" text-anchor=\"middle\" font-size=\"16\" "
        << "font-weight=\"bold\">" << escape(options.title) << "</text>\n";

  // Regions: below the diagonal (never populated) in grey; the active quadrant shaded.
  const double x0 = X(0), y0 = Y(0);
  out << "<polygon points=\"" << num(left) << ',' << num(top + S) << ' ' << num(left + S) << ',' << num(top + S) << ' '
      << num(left + S) << ',' << num(top) << "\" fill=\"#f3f3f3\"/>\n";
  out << "<rect x=\"" << num(left) << "\" y=\"" << num(inf_y - 10) << "\" width=\"" << num(x0 - left) << "\" height=\""
      << num(y0 - inf_y + 10) << "\" fill=\"#fff5d6\"/>\n";
  out << "<text x=\"" << num(left + 6) << "\" y=\"" << num(top + 14)
      << "\" font-size=\"10\" fill=\"#a07800\">active: birth &lt; 0 &lt; death</text>\n";

  // Grid, ticks, labels.
  double step = 1;
  const std::vector<double> tv = ticks(lo, hi, step);
  out << "<g stroke=\"#e0e0e0\" stroke-width=\"1\">\n";
  for(double t : tv)
    out << "<line x1=\"" << num(X(t)) << "\" y1=\"" << num(top) << "\" x2=\"" << num(X(t)) << "\" y2=\"" << num(top + S)
        << "\"/><line x1=\"" << num(left) << "\" y1=\"" << num(Y(t)) << "\" x2=\"" << num(left + S) << "\" y2=\""
        << num(Y(t)) << "\"/>\n";
  out << "</g>\n<g fill=\"#333\" font-size=\"11\">\n";
  for(double t : tv)
    out << "<text x=\"" << num(X(t)) << "\" y=\"" << num(top + S + 16) << "\" text-anchor=\"middle\">"
        << tick_label(t, step) << "</text><text x=\"" << num(left - 6) << "\" y=\"" << num(Y(t) + 4)
        << "\" text-anchor=\"end\">" << tick_label(t, step) << "</text>\n";
  out << "</g>\n";
  out << "<text x=\"" << num(left + S / 2) << "\" y=\"" << num(top + S + 40) << "\" text-anchor=\"middle\" "
      << "font-size=\"13\">" << escape(options.x_label) << "</text>\n"
      << "<text x=\"" << num(18) << "\" y=\"" << num(top + S / 2) << "\" text-anchor=\"middle\" font-size=\"13\" "
      << "transform=\"rotate(-90 18 " << num(top + S / 2) << ")\">" << escape(options.y_label) << "</text>\n";

  // Frame, diagonal, zero lines, ∞ line.
  out << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(S) << "\" height=\"" << num(S)
      << "\" fill=\"none\" stroke=\"#555\"/>\n"
      << "<line x1=\"" << num(left) << "\" y1=\"" << num(top + S) << "\" x2=\"" << num(left + S) << "\" y2=\""
      << num(top) << "\" stroke=\"#777\" stroke-width=\"1.2\"/>\n"
      << "<g stroke=\"#a07800\" stroke-width=\"1\" stroke-dasharray=\"5 3\">"
      << "<line x1=\"" << num(x0) << "\" y1=\"" << num(inf_y - 10) << "\" x2=\"" << num(x0) << "\" y2=\"" << num(top + S)
      << "\"/><line x1=\"" << num(left) << "\" y1=\"" << num(y0) << "\" x2=\"" << num(left + S) << "\" y2=\"" << num(y0)
      << "\"/></g>\n"
      << "<line x1=\"" << num(left) << "\" y1=\"" << num(inf_y) << "\" x2=\"" << num(left + S) << "\" y2=\""
      << num(inf_y) << "\" stroke=\"#555\" stroke-dasharray=\"2 2\"/>\n"
      << "<text x=\"" << num(left - 6) << "\" y=\"" << num(inf_y + 5) << "\" text-anchor=\"end\" font-size=\"15\">"
      << "&#8734;</text>\n";

  // The points.
  if(!binned) {
    for(std::size_t s = 0; s < dims.size(); ++s) {
      out << "<g fill=\"" << colour(std::size_t(dims[s])) << "\" fill-opacity=\"0.75\" stroke=\"white\" "
          << "stroke-width=\"0.4\">\n";
      for(const Diagram_point& p : points)
        if(usable(p) && p.dimension == dims[s])
          out << "<circle cx=\"" << num(X(p.birth)) << "\" cy=\"" << num(Y(p.death)) << "\" r=\""
              << num(options.point_radius, "%.2g") << "\"/>\n";
      out << "</g>\n";
    }
  } else {
    // Squares per dimension; the number of squares stays within the budget. With k
    // dimensions each square is split into k vertical stripes, one per dimension, so
    // that colours never mix.
    const double per_dim = double(std::max<std::size_t>(options.point_budget, 100)) / double(dims.size());
    const int n = std::max(10, std::min(options.bins, int(std::sqrt(per_dim))));
    const double cell = S / n;
    std::vector<std::uint64_t> count(std::size_t(n) * std::size_t(n + 1));
    for(std::size_t s = 0; s < dims.size(); ++s) {
      std::fill(count.begin(), count.end(), 0);
      for(const Diagram_point& p : points)
        if(usable(p) && p.dimension == dims[s]) {
          const int i = std::min(n - 1, int((X(p.birth) - left) / cell));
          const int j = std::isfinite(p.death) ? std::min(n - 1, int((top + S - Y(p.death)) / cell)) : n;
          ++count[std::size_t(j) * std::size_t(n) + std::size_t(std::max(0, i))];
        }
      const double lmax = std::log1p(double(*std::max_element(count.begin(), count.end())));
      out << "<g fill=\"" << colour(std::size_t(dims[s])) << "\">\n";
      for(int j = 0; j <= n; ++j)
        for(int i = 0; i < n; ++i) {
          const std::uint64_t c = count[std::size_t(j) * std::size_t(n) + std::size_t(i)];
          if(c == 0)
            continue;
          const double y = j < n ? top + S - (j + 1) * cell : inf_y - std::min(cell, 10.0) / 2;
          const double k = double(dims.size());
          out << "<rect x=\"" << num(left + (i + s / k) * cell, "%.2f") << "\" y=\"" << num(y) << "\" width=\""
              << num(cell / k + 0.05, "%.2f")
              << "\" height=\"" << num(j < n ? cell + 0.05 : std::min(cell, 10.0), "%.2f") << "\" fill-opacity=\""
              << num(0.2 + 0.8 * std::log1p(double(c)) / lmax, "%.2f") << "\"/>\n";
        }
      out << "</g>\n";
    }
  }

  if(drawable == 0)
    out << "<text x=\"" << num(left + S / 2) << "\" y=\"" << num(top + S / 2) << "\" text-anchor=\"middle\" "
        << "fill=\"#888\">no points</text>\n";

  // Legend.
  const double lx = left + S + 22;
  double ly = top + 4;
  out << "<g font-size=\"12\">\n";
  for(std::size_t s = 0; s < dims.size(); ++s, ly += 36) {
    if(binned)
      out << "<rect x=\"" << num(lx - 5) << "\" y=\"" << num(ly - 5) << "\" width=\"10\" height=\"10\" fill=\""
          << colour(std::size_t(dims[s])) << "\"/>";
    else
      out << "<circle cx=\"" << num(lx) << "\" cy=\"" << num(ly) << "\" r=\"5\" fill=\"" << colour(std::size_t(dims[s]))
          << "\"/>";
    out << "<text x=\"" << num(lx + 12) << "\" y=\"" << num(ly + 4) << "\" font-weight=\"bold\">H" << dims[s]
        << "</text><text x=\"" << num(lx + 12) << "\" y=\"" << num(ly + 19) << "\" font-size=\"10\" fill=\"#444\">"
        << finite_count[s] << " finite, " << essential_count[s] << " essential</text>\n";
  }
  if(binned) {
    out << "<text x=\"" << num(lx - 5) << "\" y=\"" << num(ly + 4) << "\" font-size=\"10\" fill=\"#444\">"
        << "density: opacity ~ log(count)</text>\n";
    ly += 16;
  }
  if(omitted > 0)
    out << "<text x=\"" << num(lx - 5) << "\" y=\"" << num(ly + 4) << "\" font-size=\"10\" fill=\"#a00\">" << omitted
        << " invalid points omitted</text>\n";
  out << "</g>\n</svg>\n";
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_DIAGRAM_SVG_H
