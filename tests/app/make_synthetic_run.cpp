// Writes the synthetic run-up of tests/support/SyntheticRunFile.h to DIR/run.h5, for the
// command-line tests of `rotorsim analyze` / `render --input` / the study report:
//   make_synthetic_run DIR [MODEL WHIP1_FROM WHIP1_TO WHIP2_FROM WHIP2_TO]   (speeds in Hz)
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "tests/support/SyntheticRunFile.h"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 7) {
    std::fprintf(stderr, "usage: make_synthetic_run DIR [MODEL WHIP1_FROM WHIP1_TO WHIP2_FROM WHIP2_TO]\n");
    return 2;
  }
  try {
    rotorsim::testing::SyntheticRunSpec spec;
    if (argc == 7) {
      spec.model = argv[2];
      spec.whip1From = std::atof(argv[3]);
      spec.whip1To = std::atof(argv[4]);
      spec.whip2From = std::atof(argv[5]);
      spec.whip2To = std::atof(argv[6]);
    }
    std::filesystem::create_directories(argv[1]);
    const std::string path = (std::filesystem::path(argv[1]) / "run.h5").string();
    rotorsim::testing::writeSyntheticRun(path, spec);
    std::printf("wrote %s (%s, branches %g-%g Hz and %g-%g Hz)\n", path.c_str(), spec.model.c_str(), spec.whip1From,
                spec.whip1To, spec.whip2From, spec.whip2To);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_synthetic_run: %s\n", e.what());
    return 1;
  }
}
