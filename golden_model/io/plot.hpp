// SPDX-License-Identifier: Apache-2.0
#pragma once
// PNG plots of CSV columns through gnuplot (Debian: gnuplot-nox). Plots are a
// convenience next to the CSV, which stays the primary output: every failure
// (gnuplot missing, bad column name, gnuplot error) is reported through the
// return value so the caller can print a warning and carry on.
#include <filesystem>
#include <string>
#include <vector>

namespace atmd {

struct PlotSeries {
  std::string csv_column_x;  // empty: use the row index
  std::string csv_column_y;
  std::string title;  // legend entry; empty: the y column name
  int axis = 1;       // 1: left y axis, 2: right (y2) axis
};

// One of several vertically stacked panels sharing the x axis.
struct PlotPanel {
  std::string title;  // optional, above the panel
  std::string ylabel, y2label;
  bool logy = false, logy2 = false;
  std::vector<PlotSeries> series;
};

struct PlotSpec {
  std::string title;   // top of the image
  std::string xlabel;  // under the bottom panel
  // Single-panel plot: ylabel/y2label/logy/series. Ignored if `panels` is
  // non-empty (giving both is an error, so nothing is silently dropped).
  std::string ylabel, y2label;
  bool logy = false, logx = false;  // logx applies to every panel
  std::vector<PlotSeries> series;
  std::vector<PlotPanel> panels;
  // Plot every stride-th row: keeps a multi-million-row CSV fast to render.
  int stride = 1;
  int width = 1200;  // pixels
  int height = 0;    // pixels; 0: 480 for one panel, 280 per panel otherwise
};

// Renders `csv` to `png` (written atomically: temporary file, then rename).
// Column names are resolved against the CSV header ('#' comment lines before
// it are skipped). Uses terminal pngcairo, or png if pngcairo is not built in.
// Returns false and sets *error (if given) on any failure; never throws for
// bad input or a missing gnuplot.
bool plot_png(const std::filesystem::path& csv, const std::filesystem::path& png,
              const PlotSpec& spec, std::string* error = nullptr);

// True if a `gnuplot` executable is on PATH (used to skip plot tests).
bool gnuplot_available();

}  // namespace atmd
