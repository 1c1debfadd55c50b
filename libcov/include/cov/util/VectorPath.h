#pragma once

namespace cov {

/// The vector code that libcov's per-step loops (the footprint integrals, the deposit) run.
/// `baseline` is the target's own (SSE2 on x86-64, two doubles at a time); `avx2` runs four
/// at a time on x86-64 CPUs with AVX2 and FMA. Both compute the same sums in a different
/// order, so results agree to rounding (about 1e-15 relative), not bit for bit: to compare
/// runs across machines bit for bit, pin the baseline with COV_VECTOR_PATH=baseline.
enum class VectorPath { baseline, avx2 };

/// The path in use: avx2 when the CPU has it, unless the environment variable
/// COV_VECTOR_PATH=baseline (read once) or setVectorPath() said otherwise.
VectorPath vectorPath();
const char* vectorPathName(VectorPath path);
/// Chooses the path for the whole process (tests, benchmarks). Not synchronised with
/// running missions: call it before starting them.
/// @throw std::invalid_argument for avx2 on a CPU without AVX2 and FMA.
void setVectorPath(VectorPath path);

}  // namespace cov
