#include "report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace ogmp::report {
namespace {

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};

std::string fmt(double v) {
  char buf[32];
  if (std::abs(v) >= 1e4 || (std::abs(v) < 1e-2 && v != 0.0))
    std::snprintf(buf, sizeof(buf), "%.2g", v);
  else
    std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

struct Box {
  double x0, y0, w, h;            // pixel rectangle
  double lo_x, hi_x, lo_y, hi_y;  // data ranges
  double px(double x) const { return x0 + (x - lo_x) / (hi_x - lo_x) * w; }
  double py(double y) const { return y0 + h - (y - lo_y) / (hi_y - lo_y) * h; }
};

void range(const std::vector<double>& v, double& lo, double& hi) {
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
}

void pad(double& lo, double& hi) {
  if (!(lo < hi)) {
    lo -= 1.0;
    hi += 1.0;
  }
  const double m = 0.05 * (hi - lo);
  lo -= m;
  hi += m;
}

void axes(std::ostringstream& os, const Box& b, const std::string& xlabel,
          const std::string& ylabel) {
  os << "<rect x='" << b.x0 << "' y='" << b.y0 << "' width='" << b.w << "' height='" << b.h
     << "' fill='none' stroke='#444'/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double fx = b.lo_x + (b.hi_x - b.lo_x) * i / 4.0,
                 fy = b.lo_y + (b.hi_y - b.lo_y) * i / 4.0;
    os << "<text x='" << b.px(fx) << "' y='" << b.y0 + b.h + 14
       << "' font-size='10' text-anchor='middle'>" << fmt(fx) << "</text>\n";
    os << "<text x='" << b.x0 - 4 << "' y='" << b.py(fy) + 3
       << "' font-size='10' text-anchor='end'>" << fmt(fy) << "</text>\n";
    os << "<line x1='" << b.x0 << "' x2='" << b.x0 + b.w << "' y1='" << b.py(fy) << "' y2='"
       << b.py(fy) << "' stroke='#ddd' stroke-width='0.5'/>\n";
  }
  if (!xlabel.empty()) {
    os << "<text x='" << b.x0 + b.w / 2 << "' y='" << b.y0 + b.h + 30
       << "' font-size='11' text-anchor='middle'>" << escape(xlabel) << "</text>\n";
  }
  os << "<text x='" << b.x0 - 42 << "' y='" << b.y0 + b.h / 2
     << "' font-size='11' text-anchor='middle' transform='rotate(-90 " << b.x0 - 42 << " "
     << b.y0 + b.h / 2 << ")'>" << escape(ylabel) << "</text>\n";
}

// 14 px, or smaller so that a long title fits the figure's width (~0.56 em per character).
double title_font_size(double w, const std::string& title) {
  const double fit = (w - 20) / (0.56 * std::max<size_t>(1, title.size()));
  return std::max(8.0, std::min(14.0, std::floor(fit)));
}

std::string header(double w, double h, const std::string& title) {
  std::ostringstream os;
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
     << "' viewBox='0 0 " << w << " " << h
     << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n"
     << "<text x='" << w / 2 << "' y='20' font-size='" << title_font_size(w, title)
     << "' text-anchor='middle'>" << escape(title) << "</text>\n";
  return os.str();
}

}  // namespace

std::string line_plot_svg(const std::string& title, const std::string& xlabel,
                          const std::vector<LinePanel>& panels) {
  // When every panel shows the same series (runs), their names go once under the title, outside
  // the plots, so that no name covers a line; otherwise each panel carries its own legend.
  std::vector<std::string> names;
  bool shared = !panels.empty();
  for (const auto& s : panels.empty() ? std::vector<Series>{} : panels.front().series)
    names.push_back(s.name);
  for (const auto& panel : panels) {
    if (panel.series.size() != names.size()) shared = false;
    for (size_t k = 0; shared && k < names.size(); ++k) shared = panel.series[k].name == names[k];
  }
  const bool named = names.size() > 1 || (names.size() == 1 && !names.front().empty());
  const bool legend_on_top = shared && named;
  const double width = 640, panel_h = 180, gap = 46;
  const double top = 34 + (legend_on_top ? 13.0 * names.size() + 6 : 0.0);
  const double height = top + panels.size() * (panel_h + gap) + 10;
  std::ostringstream os;
  os << header(width, height, title);
  for (size_t k = 0; legend_on_top && k < names.size(); ++k) {
    os << "<text x='70' y='" << 40 + 13 * k << "' font-size='11' fill='" << kPalette[k % 6]
       << "'>&#9644; " << escape(names[k]) << "</text>\n";
  }
  for (size_t p = 0; p < panels.size(); ++p) {
    const LinePanel& panel = panels[p];
    double lx = std::numeric_limits<double>::infinity(), hx = -lx, ly = lx, hy = -lx;
    for (const auto& s : panel.series) {
      range(s.x, lx, hx);
      range(s.y, ly, hy);
    }
    pad(ly, hy);
    if (!(lx < hx)) hx = lx + 1;
    const Box b{70, top + p * (panel_h + gap), width - 100, panel_h, lx, hx, ly, hy};
    axes(os, b, p + 1 == panels.size() ? xlabel : "", panel.ylabel);
    for (size_t k = 0; k < panel.series.size(); ++k) {
      const Series& s = panel.series[k];
      const char* colour = kPalette[k % 6];
      os << "<polyline fill='none' stroke='" << colour << "' stroke-width='1.5' points='";
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (std::isfinite(s.y[i])) os << b.px(s.x[i]) << "," << b.py(s.y[i]) << " ";
      }
      os << "'/>\n";
    }
    // Legend after every line, each name on a white halo, so that no line crosses out a name.
    for (size_t k = 0; !legend_on_top && k < panel.series.size(); ++k) {
      const Series& s = panel.series[k];
      if (panel.series.size() > 1 || !s.name.empty()) {
        os << "<text x='" << b.x0 + b.w - 4 << "' y='" << b.y0 + 14 + 13 * k
           << "' font-size='10' text-anchor='end' paint-order='stroke' stroke='white' "
              "stroke-width='3' fill='"
           << kPalette[k % 6] << "'>" << escape(s.name) << "</text>\n";
      }
    }
  }
  os << "</svg>\n";
  return os.str();
}

std::string heatmap_svg(const std::string& title, const std::vector<std::string>& labels,
                        const Eigen::MatrixXd& m) {
  return heatmaps_svg(title, {HeatmapPanel{"", labels, m}});
}

std::string heatmaps_svg(const std::string& title, const std::vector<HeatmapPanel>& panels) {
  const double cell = 90, left = 110, top = 66, gap = 40;
  double n = 0, max = 1e-12;
  for (const HeatmapPanel& p : panels) {
    n = std::max(n, static_cast<double>(p.m.rows()));
    if (p.m.size() > 0) max = std::max(max, p.m.maxCoeff());
  }
  const double panel_width = left + n * cell;
  std::ostringstream os;
  os << header(panels.size() * (panel_width + gap) - gap + 80, top + n * cell + 40,
               title);  // room for long run names
  for (size_t p = 0; p < panels.size(); ++p) {
    const HeatmapPanel& panel = panels[p];
    const double x0 = static_cast<double>(p) * (panel_width + gap) + left;
    const double width = static_cast<double>(panel.m.cols()) * cell;
    if (!panel.title.empty()) {
      os << "<text x='" << x0 + width / 2 << "' y='" << top - 26
         << "' font-size='13' text-anchor='middle'>" << escape(panel.title) << "</text>\n";
    }
    for (Eigen::Index i = 0; i < panel.m.rows(); ++i) {
      const std::string label = i < static_cast<Eigen::Index>(panel.labels.size())
                                    ? panel.labels[static_cast<size_t>(i)]
                                    : "";
      os << "<text x='" << x0 - 8 << "' y='" << top + (i + 0.5) * cell + 4
         << "' font-size='12' text-anchor='end'>" << escape(label) << "</text>\n";
      os << "<text x='" << x0 + (i + 0.5) * cell << "' y='" << top - 8
         << "' font-size='12' text-anchor='middle'>" << escape(label) << "</text>\n";
      for (Eigen::Index k = 0; k < panel.m.cols(); ++k) {
        // Square-root colour scale: self-transitions dominate, the rare jumps must still show.
        const double t = std::sqrt(std::max(0.0, panel.m(i, k)) / max);
        const int shade = static_cast<int>(255 - 200 * t);
        os << "<rect x='" << x0 + k * cell << "' y='" << top + i * cell << "' width='" << cell
           << "' height='" << cell << "' fill='rgb(" << shade << "," << shade
           << ",255)' stroke='white'/>\n";
        char buf[32];
        std::snprintf(buf, sizeof(buf), "%.4f", panel.m(i, k));
        os << "<text x='" << x0 + (k + 0.5) * cell << "' y='" << top + (i + 0.5) * cell + 4
           << "' font-size='12' text-anchor='middle' fill='" << (t > 0.6 ? "white" : "black")
           << "'>" << buf << "</text>\n";
      }
    }
    os << "<text x='" << x0 + width / 2 << "' y='" << top + n * cell + 24
       << "' font-size='11' text-anchor='middle'>row: mode before the step, column: mode "
          "after</text>\n";
  }
  os << "</svg>\n";
  return os.str();
}

std::string trajectory_panels_svg(const std::string& title,
                                  const std::vector<TrajectoryPanel>& panels) {
  const int cols = 4;
  const double size = 200, gap = 20, top = 34;
  const int rows = (static_cast<int>(panels.size()) + cols - 1) / cols;
  std::ostringstream os;
  os << header(cols * (size + gap) + gap, top + rows * (size + gap + 14) + 10, title);
  for (size_t p = 0; p < panels.size(); ++p) {
    const TrajectoryPanel& t = panels[p];
    double lx = std::numeric_limits<double>::infinity(), hx = -lx, ly = lx, hy = -lx;
    for (const auto& path : t.paths) {
      range(path.x, lx, hx);
      range(path.y, ly, hy);
    }
    for (const auto& c : t.circles) {
      lx = std::min(lx, c.x - c.r);
      hx = std::max(hx, c.x + c.r);
      ly = std::min(ly, c.y - c.r);
      hy = std::max(hy, c.y + c.r);
    }
    // Equal axes: the same metres per pixel in x and y.
    const double span = std::max(hx - lx, hy - ly) * 1.1 + 1e-6, cx = (lx + hx) / 2,
                 cy = (ly + hy) / 2;
    const double x0 = gap + (p % cols) * (size + gap),
                 y0 = top + 14 + (p / cols) * (size + gap + 14);
    const Box b{x0, y0, size, size, cx - span / 2, cx + span / 2, cy - span / 2, cy + span / 2};
    os << "<rect x='" << x0 << "' y='" << y0 << "' width='" << size << "' height='" << size
       << "' fill='none' stroke='#888'/>\n";
    os << "<text x='" << x0 + size / 2 << "' y='" << y0 - 4
       << "' font-size='11' text-anchor='middle'>" << escape(t.title) << "</text>\n";
    for (const auto& c : t.circles) {
      os << "<circle cx='" << b.px(c.x) << "' cy='" << b.py(c.y) << "' r='" << c.r / span * size
         << "' "
         << (c.filled ? "fill='" + c.colour + "' fill-opacity='0.5'"
                      : "fill='none' stroke='" + c.colour + "' stroke-dasharray='3,2'")
         << "/>\n";
    }
    for (const auto& path : t.paths) {
      os << "<polyline fill='none' stroke='" << path.colour << "' stroke-width='1.5' points='";
      for (size_t i = 0; i < path.x.size(); ++i)
        os << b.px(path.x[i]) << "," << b.py(path.y[i]) << " ";
      os << "'/>\n";
    }
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace ogmp::report
