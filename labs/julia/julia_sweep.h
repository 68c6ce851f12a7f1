#pragma once
// The julia lab's --sweep: error against run time over the settings that
// trade one for the other (iterations, step factor a, epsilon, volume
// resolution), on the CPU and, where one answers, the GPU.
#include <gfx/app.h>

namespace julia {

// Measures each setting's image against a converged reference: direct
// marching with 32 iterations, a = 0.5, epsilon 1e-5 and up to 4000 steps,
// rendered on the CPU. The error is the RMS difference of the 8-bit images
// (channels in [0, 1]); the time is the CPU's wall time of one frame, or the
// GPU's CUDA-event time of its kernels (volume build included). Default size
// 160 x 120; --size and every --param of the julia scene apply to all rows.
gfx::SweepTable sweep(const gfx::LabApp::SweepRequest& request);

}  // namespace julia
