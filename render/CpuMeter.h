#pragma once
// CPU time for cost accounting: the calling thread's, and that of the process's helper
// threads with a given name (Mesa's llvmpipe rasterisers, "llvmpipe-0", ...), which do most
// of a frame's drawing off the render thread: its wall time while it waits for them in
// glFinish says little about what the frame takes from the other threads (the simulation).
#include <string>
#include <vector>

#include <time.h>

namespace rotorsim {

struct CpuSample {
  double wall = 0;     // [s], steady clock
  double thread = 0;   // [s] CPU of the thread that took the sample
  double helpers = 0;  // [s] CPU of the named helper threads together
};

class CpuMeter {
 public:
  // The helpers are the threads of this process whose name begins with `helperPrefix`,
  // found now (llvmpipe starts its rasterisers with the context); none when empty.
  explicit CpuMeter(const std::string& helperPrefix = "");
  CpuSample now() const;
  int helperCount() const { return int(helpers_.size()); }

 private:
  std::vector<clockid_t> helpers_;  // per-thread CPU clocks of other threads (Linux)
};

}  // namespace rotorsim
