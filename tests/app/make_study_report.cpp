// Runs the study report (app/StudyReport.h) on two existing run directories, as
// `rotorsim study` does after its two runs:  make_study_report HS_DIR TWO_PHASE_DIR OUT_DIR
#include <cstdio>
#include <exception>

#include "app/StudyReport.h"
#include "core/InputError.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: make_study_report HS_DIR TWO_PHASE_DIR OUT_DIR\n");
    return 2;
  }
  try {
    rotorsim::app::writeStudyReport(argv[1], argv[2], argv[3]);
    return 0;
  } catch (const rotorsim::InputError& e) {
    std::fprintf(stderr, "make_study_report: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_study_report: failed: %s\n", e.what());
    return 3;
  }
}
