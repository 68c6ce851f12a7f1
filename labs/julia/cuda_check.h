#pragma once
// Error checks and timers for the CUDA host code (only nvcc sees this file).
#include <cuda_runtime.h>

#include <stdexcept>
#include <string>

namespace julia {

// Every CUDA call's result goes through this: a failure throws, naming the
// call, the file and line, and CUDA's own message. After a kernel launch,
// check cudaGetLastError() (a bad launch configuration) too.
inline void cuda_check(cudaError_t result, const char* call, const char* file, int line) {
    if (result != cudaSuccess)
        throw std::runtime_error(std::string("CUDA: ") + call + " failed at " + file + ":" + std::to_string(line) +
                                 ": " + cudaGetErrorString(result));
}
#define JULIA_CUDA_CHECK(call) ::julia::cuda_check((call), #call, __FILE__, __LINE__)

// Times work on the GPU's own clock: start() before the launches, stop() after;
// milliseconds() waits for the stop event.
class CudaTimer {
  public:
    CudaTimer() {
        JULIA_CUDA_CHECK(cudaEventCreate(&start_));
        JULIA_CUDA_CHECK(cudaEventCreate(&stop_));
    }
    ~CudaTimer() {
        cudaEventDestroy(start_);
        cudaEventDestroy(stop_);
    }
    CudaTimer(const CudaTimer&) = delete;
    CudaTimer& operator=(const CudaTimer&) = delete;
    void start() { JULIA_CUDA_CHECK(cudaEventRecord(start_)); }
    void stop() { JULIA_CUDA_CHECK(cudaEventRecord(stop_)); }
    float milliseconds() {
        JULIA_CUDA_CHECK(cudaEventSynchronize(stop_));
        float ms = 0;
        JULIA_CUDA_CHECK(cudaEventElapsedTime(&ms, start_, stop_));
        return ms;
    }

  private:
    cudaEvent_t start_{}, stop_{};
};

}  // namespace julia
