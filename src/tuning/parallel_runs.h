#pragma once
// Runs independent jobs 0..count-1 on up to `workers` threads (the caller is
// one of them). Each job writes only its own result slot, so the results do
// not depend on the number of workers or on the order the jobs finish in.
// The first exception a job throws (lowest index) is rethrown after all
// threads have joined.

#include <functional>

namespace stepfis::tuning {

// workers <= 0: one per hardware thread. Never more threads than jobs.
[[nodiscard]] int workerCount(int workers, int jobs) noexcept;

void runParallel(int count, int workers, const std::function<void(int index)>& job);

}  // namespace stepfis::tuning
