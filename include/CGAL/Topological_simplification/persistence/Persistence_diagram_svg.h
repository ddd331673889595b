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

inline bool is_usable(const Diagram_point& p)
{
  return p.dimension >= 0 && std::isfinite(p.birth) && !std::isnan(p.death) && p.death != -HUGE_VAL;
}

// What the picture shows: the dimensions present, their point counts, the
// value range (padded), and the points left out.
struct Diagram_summary
{
  std::vector<int> dims;
  std::vector<std::size_t> finite_count, essential_count;
  double lo = 0, hi = 0;
  std::size_t drawable = 0, omitted = 0;

  explicit Diagram_summary(const std::vector<Diagram_point>& points)
  {
    for(const Diagram_point& p : points) {
      if(!is_usable(p)) {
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
    finite_count.assign(dims.size(), 0);
    essential_count.assign(dims.size(), 0);
    for(const Diagram_point& p : points)
      if(is_usable(p))
        ++(std::isfinite(p.death) ? finite_count : essential_count)[slot(p.dimension)];
    lo = std::max(lo, -1e300); // keeps hi - lo finite
    hi = std::min(hi, 1e300);
    if(!(hi > lo)) {
      lo -= 1;
      hi += 1;
    }
    const double pad = 0.04 * (hi - lo);
    lo -= pad;
    hi += pad;
  }
  std::size_t slot(int d) const { return std::size_t(std::lower_bound(dims.begin(), dims.end(), d) - dims.begin()); }
};

// Writes the picture, part by part. Layout: title, ∞ strip, square plot,
// legend on the right.
class Diagram_writer
{
public:
  Diagram_writer(std::ostream& out, const std::vector<Diagram_point>& points, const Diagram_svg_options& options)
    : out_(out), points_(points), options_(options), summary_(points),
      binned_(summary_.drawable > options.point_budget), W_(std::max(240, options.width)),
      H_(std::max(240, options.height)), top_title_(options.title.empty() ? 12 : 40),
      S_(std::max(80.0, std::min(W_ - left_ - legend_w_ - 16, H_ - top_title_ - strip_ - 14 - bottom_))),
      top_(top_title_ + 14 + strip_), inf_y_(top_ - strip_ + 6)
  {}

  void write()
  {
    header();
    regions();
    grid();
    frame();
    if(!binned_)
      circles();
    else
      density_squares();
    if(summary_.drawable == 0)
      out_ << "<text x=\"" << num(left_ + S_ / 2) << "\" y=\"" << num(top_ + S_ / 2) << "\" text-anchor=\"middle\" "
           << "fill=\"#888\">no points</text>\n";
    legend();
  }

private:
  // Pixel coordinates of a birth and of a death (the ∞ line for +infinity).
  double X(double b) const { return left_ + scaled(b); }
  double Y(double d) const { return std::isfinite(d) ? top_ + S_ - scaled(d) : inf_y_; }
  double scaled(double v) const
  {
    return (std::min(std::max(v, summary_.lo), summary_.hi) - summary_.lo) / (summary_.hi - summary_.lo) * S_;
  }

  void header()
  {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W_ << "\" height=\"" << H_ << "\" viewBox=\"0 0 "
         << W_ << ' ' << H_ << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n"
         << "<desc>Persistence diagram: " << summary_.drawable << " points" << (binned_ ? ", density-binned" : "")
         << "</desc>\n"
         << "<rect x=\"0\" y=\"0\" width=\"" << W_ << "\" height=\"" << H_ << "\" fill=\"white\"/>\n";
    if(!options_.title.empty())
      out_ << "<text x=\"" << num(left_ + S_ / 2) << "\" y=\"26\" text-anchor=\"middle\" font-size=\"16\" "
           << "font-weight=\"bold\">" << escape(options_.title) << "</text>\n";
  }

  // Below the diagonal (never populated) in grey; the active quadrant shaded.
  void regions()
  {
    const double x0 = X(0), y0 = Y(0);
    out_ << "<polygon points=\"" << num(left_) << ',' << num(top_ + S_) << ' ' << num(left_ + S_) << ','
         << num(top_ + S_) << ' ' << num(left_ + S_) << ',' << num(top_) << "\" fill=\"#f3f3f3\"/>\n";
    out_ << "<rect x=\"" << num(left_) << "\" y=\"" << num(inf_y_ - 10) << "\" width=\"" << num(x0 - left_)
         << "\" height=\"" << num(y0 - inf_y_ + 10) << "\" fill=\"#fff5d6\"/>\n";
    out_ << "<text x=\"" << num(left_ + 6) << "\" y=\"" << num(top_ + 14)
         << "\" font-size=\"10\" fill=\"#a07800\">active: birth &lt; 0 &lt; death</text>\n";
  }

  // Grid, ticks, axis labels.
  void grid()
  {
    double step = 1;
    const std::vector<double> tv = ticks(summary_.lo, summary_.hi, step);
    out_ << "<g stroke=\"#e0e0e0\" stroke-width=\"1\">\n";
    for(double t : tv)
      out_ << "<line x1=\"" << num(X(t)) << "\" y1=\"" << num(top_) << "\" x2=\"" << num(X(t)) << "\" y2=\""
           << num(top_ + S_) << "\"/><line x1=\"" << num(left_) << "\" y1=\"" << num(Y(t)) << "\" x2=\""
           << num(left_ + S_) << "\" y2=\"" << num(Y(t)) << "\"/>\n";
    out_ << "</g>\n<g fill=\"#333\" font-size=\"11\">\n";
    for(double t : tv)
      out_ << "<text x=\"" << num(X(t)) << "\" y=\"" << num(top_ + S_ + 16) << "\" text-anchor=\"middle\">"
           << tick_label(t, step) << "</text><text x=\"" << num(left_ - 6) << "\" y=\"" << num(Y(t) + 4)
           << "\" text-anchor=\"end\">" << tick_label(t, step) << "</text>\n";
    out_ << "</g>\n";
    out_ << "<text x=\"" << num(left_ + S_ / 2) << "\" y=\"" << num(top_ + S_ + 40) << "\" text-anchor=\"middle\" "
         << "font-size=\"13\">" << escape(options_.x_label) << "</text>\n"
         << "<text x=\"" << num(18) << "\" y=\"" << num(top_ + S_ / 2) << "\" text-anchor=\"middle\" font-size=\"13\" "
         << "transform=\"rotate(-90 18 " << num(top_ + S_ / 2) << ")\">" << escape(options_.y_label) << "</text>\n";
  }

  // Frame, diagonal, zero lines, ∞ line.
  void frame()
  {
    const double x0 = X(0), y0 = Y(0);
    out_ << "<rect x=\"" << num(left_) << "\" y=\"" << num(top_) << "\" width=\"" << num(S_) << "\" height=\""
         << num(S_) << "\" fill=\"none\" stroke=\"#555\"/>\n"
         << "<line x1=\"" << num(left_) << "\" y1=\"" << num(top_ + S_) << "\" x2=\"" << num(left_ + S_) << "\" y2=\""
         << num(top_) << "\" stroke=\"#777\" stroke-width=\"1.2\"/>\n"
         << "<g stroke=\"#a07800\" stroke-width=\"1\" stroke-dasharray=\"5 3\">"
         << "<line x1=\"" << num(x0) << "\" y1=\"" << num(inf_y_ - 10) << "\" x2=\"" << num(x0) << "\" y2=\""
         << num(top_ + S_) << "\"/><line x1=\"" << num(left_) << "\" y1=\"" << num(y0) << "\" x2=\""
         << num(left_ + S_) << "\" y2=\"" << num(y0) << "\"/></g>\n"
         << "<line x1=\"" << num(left_) << "\" y1=\"" << num(inf_y_) << "\" x2=\"" << num(left_ + S_) << "\" y2=\""
         << num(inf_y_) << "\" stroke=\"#555\" stroke-dasharray=\"2 2\"/>\n"
         << "<text x=\"" << num(left_ - 6) << "\" y=\"" << num(inf_y_ + 5) << "\" text-anchor=\"end\" font-size=\"15\">"
         << "&#8734;</text>\n";
  }

  void circles()
  {
    for(const int dim : summary_.dims) {
      out_ << "<g fill=\"" << colour(std::size_t(dim)) << "\" fill-opacity=\"0.75\" stroke=\"white\" "
           << "stroke-width=\"0.4\">\n";
      for(const Diagram_point& p : points_)
        if(is_usable(p) && p.dimension == dim)
          out_ << "<circle cx=\"" << num(X(p.birth)) << "\" cy=\"" << num(Y(p.death)) << "\" r=\""
               << num(options_.point_radius, "%.2g") << "\"/>\n";
      out_ << "</g>\n";
    }
  }

  // Squares per dimension; the number of squares stays within the budget.
  // With k dimensions each square is split into k vertical stripes, one per
  // dimension, so that colours never mix.
  void density_squares()
  {
    const std::vector<int>& dims = summary_.dims;
    const double per_dim = double(std::max<std::size_t>(options_.point_budget, 100)) / double(dims.size());
    const int n = std::max(10, std::min(options_.bins, int(std::sqrt(per_dim))));
    const double cell = S_ / n;
    std::vector<std::uint64_t> count(std::size_t(n) * std::size_t(n + 1));
    for(std::size_t s = 0; s < dims.size(); ++s) {
      std::fill(count.begin(), count.end(), 0);
      for(const Diagram_point& p : points_)
        if(is_usable(p) && p.dimension == dims[s]) {
          const int i = std::min(n - 1, int((X(p.birth) - left_) / cell));
          const int j = std::isfinite(p.death) ? std::min(n - 1, int((top_ + S_ - Y(p.death)) / cell)) : n;
          ++count[std::size_t(j) * std::size_t(n) + std::size_t(std::max(0, i))];
        }
      const double lmax = std::log1p(double(*std::max_element(count.begin(), count.end())));
      out_ << "<g fill=\"" << colour(std::size_t(dims[s])) << "\">\n";
      for(int j = 0; j <= n; ++j)
        for(int i = 0; i < n; ++i) {
          const std::uint64_t c = count[std::size_t(j) * std::size_t(n) + std::size_t(i)];
          if(c == 0)
            continue;
          const double y = j < n ? top_ + S_ - (j + 1) * cell : inf_y_ - std::min(cell, 10.0) / 2;
          const double k = double(dims.size());
          out_ << "<rect x=\"" << num(left_ + (i + s / k) * cell, "%.2f") << "\" y=\"" << num(y) << "\" width=\""
               << num(cell / k + 0.05, "%.2f") << "\" height=\""
               << num(j < n ? cell + 0.05 : std::min(cell, 10.0), "%.2f") << "\" fill-opacity=\"" << num(0.2 + 0.8 * std::log1p(double(c)) / lmax, "%.2f") << "\"/>\n";
        }
      out_ << "</g>\n";
    }
  }

  void legend()
  {
    const double lx = left_ + S_ + 22;
    double ly = top_ + 4;
    out_ << "<g font-size=\"12\">\n";
    for(std::size_t s = 0; s < summary_.dims.size(); ++s, ly += 36) {
      const char* c = colour(std::size_t(summary_.dims[s]));
      if(binned_)
        out_ << "<rect x=\"" << num(lx - 5) << "\" y=\"" << num(ly - 5) << "\" width=\"10\" height=\"10\" fill=\"" << c
             << "\"/>";
      else
        out_ << "<circle cx=\"" << num(lx) << "\" cy=\"" << num(ly) << "\" r=\"5\" fill=\"" << c << "\"/>";
      out_ << "<text x=\"" << num(lx + 12) << "\" y=\"" << num(ly + 4) << "\" font-weight=\"bold\">H"
           << summary_.dims[s] << "</text><text x=\"" << num(lx + 12) << "\" y=\"" << num(ly + 19)
           << "\" font-size=\"10\" fill=\"#444\">" << summary_.finite_count[s] << " finite, "
           << summary_.essential_count[s] << " essential</text>\n";
    }
    if(binned_) {
      out_ << "<text x=\"" << num(lx - 5) << "\" y=\"" << num(ly + 4) << "\" font-size=\"10\" fill=\"#444\">"
           << "density: opacity ~ log(count)</text>\n";
      ly += 16;
    }
    if(summary_.omitted > 0)
      out_ << "<text x=\"" << num(lx - 5) << "\" y=\"" << num(ly + 4) << "\" font-size=\"10\" fill=\"#a00\">"
           << summary_.omitted << " invalid points omitted</text>\n";
    out_ << "</g>\n</svg>\n";
  }

  static constexpr double left_ = 72, legend_w_ = 170, bottom_ = 52;
  static constexpr double strip_ = 26; // between the ∞ line and the top of the plot

  std::ostream& out_;
  const std::vector<Diagram_point>& points_;
  const Diagram_svg_options& options_;
  const Diagram_summary summary_;
  const bool binned_;
  const double W_, H_, top_title_, S_, top_, inf_y_;
};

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
  internal::diagram_svg::Diagram_writer(out, points, options).write();
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_DIAGRAM_SVG_H
