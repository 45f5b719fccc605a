#include "render/CpuMeter.h"

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <fstream>

namespace rotorsim {

namespace {

double seconds(clockid_t clock) {
  timespec t{};
  if (clock_gettime(clock, &t) != 0) return 0;  // the thread has ended
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Linux's CPU clock of any thread of this process, by its id: the encoding glibc's
// pthread_getcpuclockid uses (CPUCLOCK_PERTHREAD_MASK | CPUCLOCK_SCHED in the low bits),
// needed here because the helpers are Mesa's threads and we have no pthread_t of theirs.
clockid_t threadClock(pid_t tid) { return clockid_t((~unsigned(tid) << 3) | 6u); }

}  // namespace

CpuMeter::CpuMeter(const std::string& prefix) {
  if (prefix.empty()) return;
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream comm(task.path() / "comm");
    std::string name;
    if (!std::getline(comm, name) || name.compare(0, prefix.size(), prefix) != 0) continue;
    helpers_.push_back(threadClock(pid_t(std::stol(task.path().filename().string()))));
  }
}

CpuSample CpuMeter::now() const {
  CpuSample s;
  s.wall = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  s.thread = seconds(CLOCK_THREAD_CPUTIME_ID);
  for (clockid_t c : helpers_) s.helpers += seconds(c);
  return s;
}

}  // namespace rotorsim
