#include "daemon/runtime/realtime_setup.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wsdf::runtime {

std::string MakeCurrentThreadRealtime(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  const int result = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (result != 0)
    return std::string("SCHED_FIFO priority ") + std::to_string(priority) + ": " + std::strerror(result);
  return "";
}

std::string LowerCurrentThreadPriority(int nice) {
  if (setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), nice) != 0)
    return std::string("nice ") + std::to_string(nice) + ": " + std::strerror(errno);
  return "";
}

std::string LockAllMemory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) return std::string("mlockall: ") + std::strerror(errno);
  return "";
}

}  // namespace wsdf::runtime
