#pragma once
// A figure: a rows x cols grid of Axes with an optional overall title, saved as PNG.
// An overview sheet (e.g. the 4 x 2 most important plots of a run) is just a Figure(4, 2).

#include <string>
#include <vector>

#include "agtrack/plot/axes.hpp"

namespace agtrack {

/// Where a panel ended up: its plot rectangle in pixels (top-left origin) and the final axis
/// limits after equal-aspect widening. Lets tests and callers map data to pixels.
struct PanelLayout {
  int left = 0, top = 0, width = 0, height = 0;
  Limits limits;
};

class Figure {
 public:
  static constexpr int kDefaultWidth = 1400;
  static constexpr int kDefaultHeight = 900;

  /// Throws std::invalid_argument unless rows, cols >= 1 and the size leaves each panel at
  /// least 120 x 100 px.
  explicit Figure(int rows = 1, int cols = 1, int width_px = kDefaultWidth,
                  int height_px = kDefaultHeight);

  /// Panel at (row, col); throws std::out_of_range outside the grid.
  Axes& axes(int row = 0, int col = 0);
  const Axes& axes(int row = 0, int col = 0) const;

  void setSuptitle(std::string title) { suptitle_ = std::move(title); }

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int width() const { return width_; }
  int height() const { return height_; }

  /// Layout the panel (row, col) gets when the figure is rendered.
  PanelLayout layout(int row, int col) const;

  /// Renders and writes a PNG atomically: the image goes to path + ".tmp" first and is renamed
  /// over `path`, so readers never see a partial file. Throws std::runtime_error naming the path
  /// when it cannot be written; no temporary file is left behind.
  void savePng(const std::string& path) const;

  /// Rendered image as 8-bit RGB, row-major, width() * height() * 3 bytes.
  std::vector<unsigned char> renderRgb() const;

 private:
  int index(int row, int col) const;

  int rows_, cols_, width_, height_;
  std::string suptitle_;
  std::vector<Axes> axes_;
};

}  // namespace agtrack
