#pragma once
// Error against run time (docs/design.md, "The lab contract": --sweep):
// where a lab trades accuracy for time (ray-march steps and iterations,
// irradiance resolution, water mesh resolution), `--sweep [DIR]` renders a
// scene at a ladder of settings, measures each image against a converged
// reference, and writes the rows three ways:
//
//   DIR/sweep.csv   series,label,setting,error,time_ms   (one row each, for scripts)
//   DIR/sweep.md    the same as a Markdown table, grouped by series
//   DIR/sweep.svg   a self-contained plot of error against time, one line per
//                   series, each point labelled with its setting; an axis is
//                   logarithmic where its positive values span 10x or more
//
// A lab supplies only the rows (gfx::LabApp::set_sweep); everything here is
// shared by every lab that sweeps.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gfx/image.h>

namespace gfx {

struct SweepRow {
    std::string series;  // one line of the plot: "cpu direct", "gpu volume"
    std::string label;   // the setting as the user would write it: "steps=64"
    double setting = 0;  // the same as a number (the x of nothing; kept for scripts)
    double error = 0;    // against the converged reference, in SweepTable::error_name's unit
    double time_ms = 0;  // wall time of one render at this setting
};

struct SweepTable {
    std::string title;                 // the plot's title and the table's heading
    std::string error_name = "error";  // e.g. "RMS error (linear RGB)"
    std::vector<SweepRow> rows;        // in the order they were measured
};

// The three renderings of a table. Non-finite errors or times are written
// as "nan"/"inf" in the CSV and Markdown and left out of the plot.
std::string sweep_csv(const SweepTable& table);
std::string sweep_markdown(const SweepTable& table);
std::string sweep_svg(const SweepTable& table);

// Writes DIR/sweep.csv, DIR/sweep.md and DIR/sweep.svg (creating DIR), each
// atomically. Throws gfx::InputError naming DIR when it cannot be written.
void write_sweep(const std::filesystem::path& dir, const SweepTable& table);

// Root-mean-square difference over all channels of two images of one size
// (InputError otherwise): the usual error of a sweep row.
double rms_error(const ImageRgbF& a, const ImageRgbF& b);

// Median wall time of `runs` calls of `work`, in milliseconds.
double median_time_ms(const std::function<void()>& work, int runs = 3);

}  // namespace gfx
