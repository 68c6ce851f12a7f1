#pragma once
// The grader's one thread pool: batch grades submissions with it, a
// submission runs its cases with it.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace gfx::grade {

// Calls body(i) for every i in [0, count), on up to `workers` threads that
// each take the next index as they finish one (so long items do not hold up
// a fixed share). Returns when every call has returned; the first exception
// a call threw is rethrown then (the other items still run).
template <typename Body>
void parallel_for(std::size_t count, int workers, Body&& body) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr first_error;
    std::mutex error_mutex;
    auto worker = [&] {
        for (std::size_t i = next++; i < count; i = next++) {
            try {
                body(i);
            } catch (...) {
                std::lock_guard lock(error_mutex);
                if (!first_error) first_error = std::current_exception();
            }
        }
    };
    const std::size_t threads_wanted = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, workers)), count);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < threads_wanted; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (first_error) std::rethrow_exception(first_error);
}

}  // namespace gfx::grade
