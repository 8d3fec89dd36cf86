#pragma once

namespace ilosa::gp {

/// Asks glibc's allocator to keep freed N × N buffers (up to 32 MiB each, N ≈ 2000) in the heap
/// instead of returning them to the kernel. Training evaluates the objective hundreds of times
/// with the same matrix sizes; without this every evaluation maps its buffers afresh and the
/// page faults cost ~4× the arithmetic on this kind of (virtual) machine (measured: 185 ms →
/// 39 ms per N = 1000 evaluation). Process-wide and idempotent; the training entry point calls
/// it once. Has no effect with other C libraries.
void retain_large_buffers();

}  // namespace ilosa::gp
