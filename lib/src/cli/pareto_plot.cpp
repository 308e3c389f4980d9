#include "pareto_plot.hpp"

#include <limits>

#include "agtrack/plot/figure.hpp"

namespace agtrack::cli {

namespace {

double metricOr(const Metrics& m, const char* name, double scale) {
  return m.has(name) ? m.get(name) * scale : std::numeric_limits<double>::quiet_NaN();
}

void panel(Axes& ax, const std::vector<double>& x, const std::vector<double>& y,
           const std::vector<bool>& front, const std::string& x_label, const std::string& unit) {
  std::vector<double> fx, fy, ox, oy;
  for (size_t i = 0; i < x.size(); ++i) {
    (front[i] ? fx : ox).push_back(x[i]);
    (front[i] ? fy : oy).push_back(y[i]);
  }
  MarkerStyle other;
  other.color = Color{150, 150, 150};
  MarkerStyle best;
  best.color = Color{214, 39, 40};
  best.size = 10.0;
  ax.addScatter(ox, oy, other, "dominated");
  ax.addScatter(fx, fy, best, "Pareto front");
  ax.setXLabel(x_label, unit);
  ax.setYLabel("steady-state RMS position error", "mm");
  ax.setTitle("Tracking error vs " + x_label);
}

}  // namespace

void writeParetoPlot(const std::string& path, const std::vector<Metrics>& runs,
                     const std::vector<bool>& front) {
  std::vector<double> err, effort, time;
  for (const auto& o : runs) {
    err.push_back(metricOr(o, "rms_position_error_m_ss", 1e3));
    effort.push_back(metricOr(o, "control_effort", 1.0));
    time.push_back(metricOr(o, "solve_time_median_s", 1e3));
  }
  Figure fig(1, 2, 1800, 800);
  fig.setSuptitle("Sweep: Pareto front (error, control effort, solve time; all minimised)");
  panel(fig.axes(0, 0), effort, err, front, "control effort", "integral of v^2 + w^2");
  panel(fig.axes(0, 1), time, err, front, "median solve time", "ms");
  fig.savePng(path);
}

}  // namespace agtrack::cli
