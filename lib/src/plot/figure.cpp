#include "agtrack/plot/figure.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <system_error>

#include "canvas.hpp"
#include "panel.hpp"

namespace agtrack {
namespace {

constexpr int kMinPanelWidth = 120;
constexpr int kMinPanelHeight = 100;

int suptitleBand(const std::string& suptitle) {
  if (suptitle.empty()) return 0;
  return plot_detail::kPad + plot_detail::textSize(suptitle, plot_detail::kSuptitleFont).height;
}

cv::Rect cellRect(int row, int col, int rows, int cols, int width, int height, int top) {
  // Integer splits that sum to the whole figure, so adjacent cells neither gap nor overlap.
  const int x0 = col * width / cols, x1 = (col + 1) * width / cols;
  const int y0 = top + row * (height - top) / rows, y1 = top + (row + 1) * (height - top) / rows;
  return {x0, y0, x1 - x0, y1 - y0};
}

cv::Mat render(const Figure& figure, const std::string& suptitle) {
  cv::Mat img(figure.height(), figure.width(), CV_8UC3, cv::Scalar::all(255));
  const int top = suptitleBand(suptitle);
  if (!suptitle.empty()) {
    plot_detail::drawText(img, suptitle, {figure.width() / 2.0, double(plot_detail::kPad)},
                          plot_detail::kSuptitleFont, Color{20, 20, 20},
                          plot_detail::HAlign::kCenter, plot_detail::VAlign::kTop);
  }
  for (int r = 0; r < figure.rows(); ++r) {
    for (int c = 0; c < figure.cols(); ++c) {
      const cv::Rect cell =
          cellRect(r, c, figure.rows(), figure.cols(), figure.width(), figure.height(), top);
      const Axes& axes = figure.axes(r, c);
      plot_detail::renderPanel(axes, plot_detail::computeGeometry(axes, cell), img);
    }
  }
  return img;
}

}  // namespace

Figure::Figure(int rows, int cols, int width_px, int height_px)
    : rows_(rows), cols_(cols), width_(width_px), height_(height_px) {
  if (rows < 1 || cols < 1) {
    throw std::invalid_argument("Figure: need rows, cols >= 1, got " + std::to_string(rows) +
                                " x " + std::to_string(cols));
  }
  if (width_px / cols < kMinPanelWidth || height_px / rows < kMinPanelHeight) {
    throw std::invalid_argument("Figure: " + std::to_string(width_px) + " x " +
                                std::to_string(height_px) + " px is too small for " +
                                std::to_string(rows) + " x " + std::to_string(cols) +
                                " panels (each needs at least 120 x 100 px)");
  }
  axes_.resize(static_cast<std::size_t>(rows) * cols);
}

int Figure::index(int row, int col) const {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_) {
    throw std::out_of_range("Figure::axes: panel (" + std::to_string(row) + ", " +
                            std::to_string(col) + ") is outside the " + std::to_string(rows_) +
                            " x " + std::to_string(cols_) + " grid");
  }
  return row * cols_ + col;
}

Axes& Figure::axes(int row, int col) { return axes_[index(row, col)]; }

const Axes& Figure::axes(int row, int col) const { return axes_[index(row, col)]; }

PanelLayout Figure::layout(int row, int col) const {
  const cv::Rect cell = cellRect(row, col, rows_, cols_, width_, height_, suptitleBand(suptitle_));
  const auto g = plot_detail::computeGeometry(axes(row, col), cell);
  return {g.plot.x, g.plot.y, g.plot.width, g.plot.height, g.limits};
}

std::vector<unsigned char> Figure::renderRgb() const {
  cv::Mat rgb;
  cv::cvtColor(render(*this, suptitle_), rgb, cv::COLOR_BGR2RGB);
  return std::vector<unsigned char>(rgb.data, rgb.data + rgb.total() * rgb.elemSize());
}

void Figure::savePng(const std::string& path) const {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", render(*this, suptitle_), png)) {
    throw std::runtime_error("savePng: PNG encoding failed for '" + path + "'");
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("savePng: cannot open '" + tmp + "' to write '" + path + "'");
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("savePng: writing '" + tmp + "' for '" + path + "' failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("savePng: cannot rename '" + tmp + "' to '" + path +
                             "': " + ec.message());
  }
}

}  // namespace agtrack
