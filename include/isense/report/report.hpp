#pragma once
/// All isense figures (see docs/report.md).
#include "isense/report/bar_chart.hpp"
#include "isense/report/confusion_matrix.hpp"
#include "isense/report/figure.hpp"
#include "isense/report/line_plot.hpp"
#include "isense/report/overlay.hpp"
#include "isense/report/raster_image.hpp"
#include "isense/report/scatter_plot.hpp"
