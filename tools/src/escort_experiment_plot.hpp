#pragma once
/// @file escort_experiment_plot.hpp
/// @brief The paper's figures (section V, Fig. 13-22) from a study's summary.csv, drawn by gnuplot.
///
/// Each figure: a metric against the swept parameter, one line per team size, error bars of one
/// standard error. The study recorded in DIR/spec.yaml says which figures apply:
/// intruder_avoidance Fig. 13-15, sensor_range Fig. 16-18, street_preference Fig. 19-22; any other
/// study gets the same four kinds of plot, unnumbered, against its first swept key.
#include <string>
#include <vector>

namespace escort::experiment {

/// @brief Draws one PNG per figure of the study in @p dir into @p plot_dir (with its gnuplot
/// script beside it) and returns the PNG paths. @throws UsageError for a directory without a
/// summary, std::runtime_error when gnuplot is missing or fails.
std::vector<std::string> plotStudy(const std::string& dir, const std::string& plot_dir);

}  // namespace escort::experiment
