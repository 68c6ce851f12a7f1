#pragma once
// Given code of the pipeline lab: error against run time (--sweep, gfx/sweep.h).
//   (a) the Balls, per-vertex (smooth) against per-fragment (phong) shading at
//       8 to 2048 segments: error against per-fragment shading of the finest
//       mesh, and run time. Written to DIR/sweep.{csv,md,svg}.
//   (b) the receding plane with nearest, bilinear and trilinear filtering at
//       texture frequencies uv_scale = 5 .. 80: error against a 16x
//       supersampled (4 x 4 per pixel, bilinear) reference, and run time.
//       Written to DIR/filtering/sweep.{csv,md,svg}.
// Errors are RMS over all channels of the 8-bit values / 255; times are the
// median CPU time of one frame on the rendering thread (the pipeline is
// single-threaded), steadier than wall time on a busy machine.
#include <gfx/app.h>
#include <gfx/sweep.h>

namespace pipeline {

gfx::SweepTable run_sweep(const gfx::LabApp::SweepRequest& request);

// An 8-bit frame as float RGB (each channel q / 255), for the metrics.
gfx::ImageRgbF to_float_image(const gfx::ImageRgba8& image);

}  // namespace pipeline
