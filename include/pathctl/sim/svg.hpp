// SPDX-License-Identifier: MIT
// pathctl::sim - a small SVG plot writer for trajectories and error curves.
//
// Simulation and reporting code (sim/ may allocate and do I/O): a Figure
// holds series in data coordinates, scales them into the picture with a
// margin, draws a grid with tick labels, a legend, a title and a caption,
// and writes a standalone SVG file. A non-finite point breaks a line (a
// jump is drawn as a gap, not as a diagonal). `panels()` lays several
// figures out as one picture (small multiples).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pathctl/sim/world.hpp"

namespace pathctl {
namespace sim {

/// `s` with the XML special characters <, > and & escaped.
inline std::string svg_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

/// `text` broken into lines of at most about `chars` characters, at "; "
/// and then at spaces (captions).
inline std::vector<std::string> wrap_text(const std::string& text, std::size_t chars) {
  std::vector<std::string> lines;
  std::string cur;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    const std::string word = text.substr(i, j - i);
    if (!cur.empty() && cur.size() + 1 + word.size() > chars) {
      lines.push_back(cur);
      cur.clear();
    }
    cur += (cur.empty() ? "" : " ") + word;
    if (!word.empty() && word.back() == ';' && cur.size() > chars / 2) {
      lines.push_back(cur);
      cur.clear();
    }
    i = j + 1;
  }
  if (!cur.empty()) lines.push_back(cur);
  return lines;
}

/// Write `svg` to `path`; false when the file cannot be written.
inline bool save_svg(const std::string& svg, const std::string& path) {
  std::ofstream f(path);
  if (!f) return false;
  f << svg;
  return static_cast<bool>(f);
}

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

  /// A polyline series. `dash` is an SVG dash pattern ("" for solid). A
  /// non-finite x or y ends the current stroke: the line resumes at the
  /// next finite point (gaps for jumps and missing data).
  void line(const std::vector<double>& x, const std::vector<double>& y, const std::string& colour,
            double width, const std::string& label, const std::string& dash = "") {
    series_.push_back({x, y, colour, width, label, dash, false});
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) extend(x[i], y[i]);
  }
  /// Marker points: filled circles, or hollow circles crossed out
  /// (`hollow`, e.g. runs that did not complete).
  void points(const std::vector<double>& x, const std::vector<double>& y, const std::string& colour,
              double radius_px, const std::string& label, bool hollow = false) {
    series_.push_back({x, y, colour, radius_px, label, hollow ? "hollow" : "", true});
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
  /// A text label centred just above (x, y) in data units (e.g. naming an
  /// obstacle).
  void text(double x, double y, const std::string& label, const std::string& colour = "#333333") {
    texts_.push_back({x, y, label, colour});
    extend(x, y);
  }
  /// A caption under the title (smaller type), e.g. what the variants in
  /// the legend are.
  void caption(const std::string& c) { caption_ = c; }
  /// Force the data range to include a point (e.g. y = 0 on error plots).
  void include(double x, double y) { extend(x, y); }
  /// Width of the picture [px].
  int width() const noexcept { return w_; }
  /// Height of the picture [px].
  int height() const noexcept { return h_; }

  /// The SVG document.
  std::string str() const {
    double x0 = xmin_, x1 = xmax_, y0 = ymin_, y1 = ymax_;
    if (!(x1 > x0)) { x0 -= 1; x1 += 1; }
    if (!(y1 > y0)) { y0 -= 1; y1 += 1; }
    const double padx = 0.04 * (x1 - x0), pady = 0.04 * (y1 - y0);
    x0 -= padx; x1 += padx; y0 -= pady; y1 += pady;
    const auto cap = wrap_text(caption_, static_cast<std::size_t>(w_ / 6.5));
    const double L = 70, R = 20, T = 40 + 15.0 * static_cast<double>(cap.size()), B = 55;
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
          if (!(std::isfinite(s.x[i]) && std::isfinite(s.y[i]))) continue;
          marker(o, X(s.x[i]), Y(s.y[i]), s);
        }
        continue;
      }
      // Decimate very long series to about 2500 vertices; pixel
      // coordinates with one decimal keep the files small.
      // One <polyline> per finite run of points (a non-finite point is a gap).
      const std::size_t step = std::max<std::size_t>(1, n / 2500);
      char buf[48];
      bool open = false;
      auto finite = [&](std::size_t i) { return std::isfinite(s.x[i]) && std::isfinite(s.y[i]); };
      auto close = [&] {
        if (open) o << "\"/>\n";
        open = false;
      };
      auto pt = [&](std::size_t i) {
        if (!open) {
          o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"" << s.width << "\"";
          if (!s.dash.empty()) o << " stroke-dasharray=\"" << s.dash << "\"";
          o << " stroke-linejoin=\"round\" points=\"";
          open = true;
        }
        std::snprintf(buf, sizeof buf, "%.1f,%.1f ", X(s.x[i]), Y(s.y[i]));
        o << buf;
      };
      std::size_t last = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (!finite(i)) {
          close();
          continue;
        }
        // Decimated, but the first and last point of every stroke are kept.
        if (!open || (i - last) >= step || i + 1 == n || !finite(i + 1)) {
          pt(i);
          last = i;
        }
      }
      close();
    }
    o << "</g>\n";
    // Text labels are not clipped (a label beside an obstacle near the edge).
    for (const auto& t : texts_) {
      o << "<text x=\"" << X(t.x) << "\" y=\"" << Y(t.y) - 5 << "\" text-anchor=\"middle\" fill=\"" << t.colour
        << "\">" << escape(t.label) << "</text>\n";
    }
    // labels, title, legend
    o << "<text x=\"" << L + pw / 2 << "\" y=\"" << h_ - 14 << "\" text-anchor=\"middle\">"
      << escape(xlabel_) << "</text>\n";
    o << "<text x=\"16\" y=\"" << T + ph / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 "
      << T + ph / 2 << ")\">" << escape(ylabel_) << "</text>\n";
    o << "<text x=\"" << w_ / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
      << escape(title_) << "</text>\n";
    for (std::size_t k = 0; k < cap.size(); ++k) {
      o << "<text x=\"" << w_ / 2 << "\" y=\"" << 42 + 15 * k
        << "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#444\">" << escape(cap[k]) << "</text>\n";
    }
    double ly = T + 14;
    {
      // A white box behind the legend so that it stays readable over data.
      std::size_t entries = 0, longest = 0;
      for (const auto& s : series_) {
        if (s.label.empty()) continue;
        ++entries;
        longest = std::max(longest, s.label.size());
      }
      if (entries > 0) {
        o << "<rect x=\"" << L + 4 << "\" y=\"" << T + 3 << "\" width=\"" << 46 + 6.8 * double(longest)
          << "\" height=\"" << 16 * entries + 4 << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#ccc\"/>\n";
      }
    }
    for (const auto& s : series_) {
      if (s.label.empty()) continue;
      if (s.markers) {
        marker(o, L + 22, ly - 4, s);
      } else {
        o << "<line x1=\"" << L + 10 << "\" y1=\"" << ly - 4 << "\" x2=\"" << L + 34 << "\" y2=\""
          << ly - 4 << "\" stroke=\"" << s.colour << "\" stroke-width=\"" << std::max(2.0, s.width) << "\"";
        if (!s.dash.empty()) o << " stroke-dasharray=\"" << s.dash << "\"";
        o << "/>\n";
      }
      o << "<text x=\"" << L + 40 << "\" y=\"" << ly << "\">" << escape(s.label) << "</text>\n";
      ly += 16;
    }
    o << "</svg>\n";
    return o.str();
  }

  /// Write the SVG to `path`; false when the file cannot be written.
  bool save(const std::string& path) const { return save_svg(str(), path); }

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
  struct Text {
    double x, y;
    std::string label, colour;
  };

  // A marker of a point series at pixel (px, py): filled, or hollow and
  // crossed out (dash == "hollow").
  static void marker(std::ostringstream& o, double px, double py, const Series& s) {
    if (s.dash == "hollow") {
      const double r = s.width + 1.5;
      o << "<circle cx=\"" << px << "\" cy=\"" << py << "\" r=\"" << r << "\" fill=\"white\" stroke=\""
        << s.colour << "\" stroke-width=\"1.5\"/>\n";
      o << "<path d=\"M" << px - r << ' ' << py - r << 'L' << px + r << ' ' << py + r << 'M' << px - r << ' '
        << py + r << 'L' << px + r << ' ' << py - r << "\" stroke=\"" << s.colour << "\" stroke-width=\"1.5\"/>\n";
    } else {
      o << "<circle cx=\"" << px << "\" cy=\"" << py << "\" r=\"" << s.width << "\" fill=\"" << s.colour
        << "\"/>\n";
    }
  }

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
  static std::string escape(const std::string& s) { return svg_escape(s); }

  std::string title_, xlabel_, ylabel_, caption_;
  bool equal_;
  int w_, h_;
  std::vector<Series> series_;
  std::vector<Circle> circles_;
  std::vector<Rect> rects_;
  std::vector<Text> texts_;
  double xmin_{1e300}, xmax_{-1e300}, ymin_{1e300}, ymax_{-1e300};
};

/// Draw obstacle `o` on `f`: its outline in `colour` (a box's rectangle, a
/// circle's disc), with `label` in the legend (give it for the first
/// obstacle of a kind only) and, when `tag` is not empty, that text beside it.
template <class S>
void draw_obstacle(Figure& f, const Obstacle<S>& o, const std::string& colour, const std::string& label,
                   const std::string& tag = "") {
  std::vector<double> ox, oy;
  double tx = 0, ty = 0;
  if (o.kind == Obstacle<S>::Kind::circle) {
    const double cx = double(o.center.x), cy = double(o.center.y), r = double(o.radius);
    f.circle(cx, cy, r, "#f4a6a6", colour);
    for (int k = 0; k <= 48; ++k) {
      const double a = 2 * 3.14159265358979323846 * k / 48;
      ox.push_back(cx + r * std::cos(a));
      oy.push_back(cy + r * std::sin(a));
    }
    tx = cx;
    ty = cy + r;
  } else {
    const auto c = o.corners();
    for (int k = 0; k <= 4; ++k) {
      ox.push_back(double(c[static_cast<std::size_t>(k % 4)].x));
      oy.push_back(double(c[static_cast<std::size_t>(k % 4)].y));
    }
    tx = double(o.center.x);
    ty = *std::max_element(oy.begin(), oy.end());
  }
  f.line(ox, oy, colour, 1.5, label);
  if (!tag.empty()) f.text(tx, ty, tag, colour);
}

/// Several figures as one picture: `figures` in a grid of `columns`, under
/// a common `title` and `caption` (small multiples, e.g. one panel per
/// controller so that paths do not overlay into a tangle).
inline std::string panels(const std::vector<Figure>& figures, int columns, const std::string& title,
                          const std::string& caption = "") {
  const int n = static_cast<int>(figures.size());
  const int cols = std::max(1, std::min(columns, std::max(1, n)));
  const int rows = (n + cols - 1) / cols;
  int pw = 0, ph = 0;
  for (const auto& f : figures) {
    pw = std::max(pw, f.width());
    ph = std::max(ph, f.height());
  }
  const auto cap = wrap_text(caption, static_cast<std::size_t>(cols * pw / 7));
  const int top = 36 + 17 * static_cast<int>(cap.size());
  const int W = cols * pw, H = top + rows * ph;
  const auto esc = svg_escape;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << W / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"17\">" << esc(title) << "</text>\n";
  for (std::size_t k = 0; k < cap.size(); ++k) {
    o << "<text x=\"" << W / 2 << "\" y=\"" << 44 + 17 * k << "\" text-anchor=\"middle\" font-size=\"12\" fill=\"#444\">"
      << esc(cap[k]) << "</text>\n";
  }
  for (int i = 0; i < n; ++i) {
    std::string svg = figures[static_cast<std::size_t>(i)].str();
    // Each panel is a nested <svg> placed in its cell; clip ids are made unique.
    const std::string id = "plot" + std::to_string(i);
    for (std::size_t at = svg.find("\"plot\""); at != std::string::npos; at = svg.find("\"plot\"", at)) {
      svg.replace(at, 6, "\"" + id + "\"");
    }
    for (std::size_t at = svg.find("url(#plot)"); at != std::string::npos; at = svg.find("url(#plot)", at)) {
      svg.replace(at, 10, "url(#" + id + ")");
    }
    const std::size_t head = svg.find("<svg ");
    svg.replace(head, 5, "<svg x=\"" + std::to_string((i % cols) * pw) + "\" y=\"" +
                             std::to_string(top + (i / cols) * ph) + "\" ");
    o << svg;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace sim
}  // namespace pathctl
