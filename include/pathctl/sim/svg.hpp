// SPDX-License-Identifier: MIT
// pathctl::sim - a small SVG plot writer for trajectories and error curves.
//
// Simulation and reporting code (sim/ may allocate and do I/O): a Figure
// holds series in data coordinates, scales them into the picture with a
// margin, draws a grid with tick labels, a legend and a title, and writes a
// standalone SVG file.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pathctl {
namespace sim {

/// A colour palette that stays readable on white (category colours).
inline const char* palette(std::size_t i) {
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                  "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
  return colours[i % 10];
}

/// A plot: line series, markers, circles and rectangles in data units.
class Figure {
 public:
  /// `equal_aspect` keeps metres square (for maps); otherwise the axes
  /// stretch independently (for curves such as error against s).
  Figure(std::string title, std::string xlabel, std::string ylabel, bool equal_aspect,
         int width = 900, int height = 640)
      : title_(std::move(title)),
        xlabel_(std::move(xlabel)),
        ylabel_(std::move(ylabel)),
        equal_(equal_aspect),
        w_(width),
        h_(height) {}

  /// A polyline series. `dash` is an SVG dash pattern ("" for solid).
  void line(const std::vector<double>& x, const std::vector<double>& y, const std::string& colour,
            double width, const std::string& label, const std::string& dash = "") {
    series_.push_back({x, y, colour, width, label, dash, false});
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) extend(x[i], y[i]);
  }
  /// Marker points (small filled circles).
  void points(const std::vector<double>& x, const std::vector<double>& y, const std::string& colour,
              double radius_px, const std::string& label) {
    series_.push_back({x, y, colour, radius_px, label, "", true});
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) extend(x[i], y[i]);
  }
  /// A circle of radius r in data units (obstacles, goal regions).
  void circle(double cx, double cy, double r, const std::string& fill, const std::string& stroke) {
    circles_.push_back({cx, cy, r, fill, stroke});
    extend(cx - r, cy - r);
    extend(cx + r, cy + r);
  }
  /// An axis-aligned rectangle in data units.
  void rect(double x0, double y0, double x1, double y1, const std::string& fill) {
    rects_.push_back({std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1), fill});
    extend(x0, y0);
    extend(x1, y1);
  }
  /// Force the data range to include a point (e.g. y = 0 on error plots).
  void include(double x, double y) { extend(x, y); }

  /// The SVG document.
  std::string str() const {
    double x0 = xmin_, x1 = xmax_, y0 = ymin_, y1 = ymax_;
    if (!(x1 > x0)) { x0 -= 1; x1 += 1; }
    if (!(y1 > y0)) { y0 -= 1; y1 += 1; }
    const double padx = 0.04 * (x1 - x0), pady = 0.04 * (y1 - y0);
    x0 -= padx; x1 += padx; y0 -= pady; y1 += pady;
    const double L = 70, R = 20, T = 40, B = 55;
    const double pw = w_ - L - R, ph = h_ - T - B;
    double sx = pw / (x1 - x0), sy = ph / (y1 - y0);
    if (equal_) {
      const double s = std::min(sx, sy);
      // centre the data in the plot area
      const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
      x0 = cx - 0.5 * pw / s; x1 = cx + 0.5 * pw / s;
      y0 = cy - 0.5 * ph / s; y1 = cy + 0.5 * ph / s;
      sx = sy = s;
    }
    auto X = [&](double x) { return L + (x - x0) * sx; };
    auto Y = [&](double y) { return T + ph - (y - y0) * sy; };
    std::ostringstream o;
    o.precision(6);
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w_ << "\" height=\"" << h_
      << "\" viewBox=\"0 0 " << w_ << ' ' << h_ << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    // grid and ticks
    const auto xt = ticks(x0, x1), yt = ticks(y0, y1);
    for (double t : xt) {
      o << "<line x1=\"" << X(t) << "\" y1=\"" << T << "\" x2=\"" << X(t) << "\" y2=\"" << T + ph
        << "\" stroke=\"#e5e5e5\"/>\n";
      o << "<text x=\"" << X(t) << "\" y=\"" << T + ph + 16 << "\" text-anchor=\"middle\">" << fmt(t)
        << "</text>\n";
    }
    for (double t : yt) {
      o << "<line x1=\"" << L << "\" y1=\"" << Y(t) << "\" x2=\"" << L + pw << "\" y2=\"" << Y(t)
        << "\" stroke=\"#e5e5e5\"/>\n";
      o << "<text x=\"" << L - 6 << "\" y=\"" << Y(t) + 4 << "\" text-anchor=\"end\">" << fmt(t)
        << "</text>\n";
    }
    o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
    o << "<clipPath id=\"plot\"><rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << pw
      << "\" height=\"" << ph << "\"/></clipPath>\n<g clip-path=\"url(#plot)\">\n";
    for (const auto& r : rects_) {
      o << "<rect x=\"" << X(r.x0) << "\" y=\"" << Y(r.y1) << "\" width=\"" << (r.x1 - r.x0) * sx
        << "\" height=\"" << (r.y1 - r.y0) * sy << "\" fill=\"" << r.fill << "\"/>\n";
    }
    for (const auto& c : circles_) {
      o << "<ellipse cx=\"" << X(c.x) << "\" cy=\"" << Y(c.y) << "\" rx=\"" << c.r * sx << "\" ry=\""
        << c.r * sy << "\" fill=\"" << c.fill << "\" stroke=\"" << c.stroke << "\"/>\n";
    }
    for (const auto& s : series_) {
      const std::size_t n = std::min(s.x.size(), s.y.size());
      if (s.markers) {
        for (std::size_t i = 0; i < n; ++i) {
          o << "<circle cx=\"" << X(s.x[i]) << "\" cy=\"" << Y(s.y[i]) << "\" r=\"" << s.width
            << "\" fill=\"" << s.colour << "\"/>\n";
        }
        continue;
      }
      // Decimate very long series to about 2500 vertices; pixel
      // coordinates with one decimal keep the files small.
      const std::size_t step = std::max<std::size_t>(1, n / 2500);
      o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"" << s.width << "\"";
      if (!s.dash.empty()) o << " stroke-dasharray=\"" << s.dash << "\"";
      o << " stroke-linejoin=\"round\" points=\"";
      char buf[48];
      auto pt = [&](std::size_t i) {
        std::snprintf(buf, sizeof buf, "%.1f,%.1f ", X(s.x[i]), Y(s.y[i]));
        o << buf;
      };
      for (std::size_t i = 0; i < n; i += step) pt(i);
      if (n > 0 && (n - 1) % step != 0) pt(n - 1);
      o << "\"/>\n";
    }
    o << "</g>\n";
    // labels, title, legend
    o << "<text x=\"" << L + pw / 2 << "\" y=\"" << h_ - 14 << "\" text-anchor=\"middle\">"
      << escape(xlabel_) << "</text>\n";
    o << "<text x=\"16\" y=\"" << T + ph / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 "
      << T + ph / 2 << ")\">" << escape(ylabel_) << "</text>\n";
    o << "<text x=\"" << w_ / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
      << escape(title_) << "</text>\n";
    double ly = T + 14;
    for (const auto& s : series_) {
      if (s.label.empty()) continue;
      o << "<line x1=\"" << L + 10 << "\" y1=\"" << ly - 4 << "\" x2=\"" << L + 34 << "\" y2=\""
        << ly - 4 << "\" stroke=\"" << s.colour << "\" stroke-width=\"" << std::max(2.0, s.width)
        << "\"";
      if (!s.dash.empty()) o << " stroke-dasharray=\"" << s.dash << "\"";
      o << "/>\n<text x=\"" << L + 40 << "\" y=\"" << ly << "\">" << escape(s.label) << "</text>\n";
      ly += 16;
    }
    o << "</svg>\n";
    return o.str();
  }

  /// Write the SVG to `path`; false when the file cannot be written.
  bool save(const std::string& path) const {
    std::ofstream f(path);
    if (!f) return false;
    f << str();
    return static_cast<bool>(f);
  }

 private:
  struct Series {
    std::vector<double> x, y;
    std::string colour;
    double width;
    std::string label, dash;
    bool markers;
  };
  struct Circle {
    double x, y, r;
    std::string fill, stroke;
  };
  struct Rect {
    double x0, y0, x1, y1;
    std::string fill;
  };

  void extend(double x, double y) {
    if (!(std::isfinite(x) && std::isfinite(y))) return;
    xmin_ = std::min(xmin_, x);
    xmax_ = std::max(xmax_, x);
    ymin_ = std::min(ymin_, y);
    ymax_ = std::max(ymax_, y);
  }
  static std::vector<double> ticks(double a, double b) {
    const double span = b - a;
    const double raw = span / 8;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
      if (m * mag >= raw) {
        step = m * mag;
        break;
      }
    }
    std::vector<double> t;
    for (double v = std::ceil(a / step) * step; v <= b + 1e-9 * span; v += step) t.push_back(v);
    return t;
  }
  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
    return buf;
  }
  static std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
      if (c == '<') o += "&lt;";
      else if (c == '>') o += "&gt;";
      else if (c == '&') o += "&amp;";
      else o += c;
    }
    return o;
  }

  std::string title_, xlabel_, ylabel_;
  bool equal_;
  int w_, h_;
  std::vector<Series> series_;
  std::vector<Circle> circles_;
  std::vector<Rect> rects_;
  double xmin_{1e300}, xmax_{-1e300}, ymin_{1e300}, ymax_{-1e300};
};

}  // namespace sim
}  // namespace pathctl
