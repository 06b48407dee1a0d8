#pragma once

#include <string>

namespace wsdf::runtime {

/// Puts the calling thread under SCHED_FIFO at `priority` (1..99). Returns an empty string on success,
/// otherwise why not (e.g. EPERM without CAP_SYS_NICE or LimitRTPRIO); the thread then keeps its policy.
std::string MakeCurrentThreadRealtime(int priority);

/// Raises the calling thread's nice value to `nice` (0..19; Linux schedules threads by their own nice value),
/// so that under CPU contention the other threads (the front-end, the io thread) run first. Always permitted
/// (lowering one's own priority needs no privilege). Empty on success, otherwise why not.
std::string LowerCurrentThreadPriority(int nice);

/// mlockall(MCL_CURRENT | MCL_FUTURE) so the real-time path never page-faults. Empty on success, otherwise
/// why not (e.g. ENOMEM/EPERM without LimitMEMLOCK=infinity or CAP_IPC_LOCK).
std::string LockAllMemory();

}  // namespace wsdf::runtime
