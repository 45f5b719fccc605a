// rotorsim: run-up of a rotor on full-floating ring bearings with two-phase cavitation.
// The program is a set of sub-commands; each is one file app/cmd_<name>.cpp.
#include <cstdio>
#include <exception>
#include <new>

#include "app/Commands.h"
#include "app/OptionChecks.h"
#include "core/InputError.h"
#include "core/io/Hdf5AtExit.h"

int main(int argc, char** argv) {
  rotorsim::leaveUnclosableHdf5FilesToTheSystem();  // a full disk: no HDF5 diagnostics at exit
  CLI::App app{"rotorsim " ROTORSIM_VERSION
               ": rotor run-up on full-floating ring bearings with mass-conserving two-phase "
               "cavitation, drawn off-screen"};
  app.set_version_flag("--version", std::string("rotorsim ") + ROTORSIM_VERSION);
  app.require_subcommand(1);
  app.footer("Exit codes: 0 done; 1 a failure (a solver that does not converge, a full disk, no memory; "
             "compare: images differ); 2 bad input (one line naming the option or file:line: key); "
             "130 run stopped by Ctrl-C, 143 by SIGTERM (both keep what was computed).");

  rotorsim::app::CommandAction run;
  rotorsim::app::registerFilmCommand(app, run);
  rotorsim::app::registerModelCommand(app, run);
  rotorsim::app::registerModesCommand(app, run);
  rotorsim::app::registerValidateCommand(app, run);
  rotorsim::app::registerRenderCommand(app, run);
  rotorsim::app::registerCompareCommand(app, run);
  rotorsim::app::registerRunCommand(app, run);
  rotorsim::app::registerAnalyzeCommand(app, run);
  rotorsim::app::registerStudyCommand(app, run);
  rotorsim::app::registerThermalCommand(app, run);
  rotorsim::app::registerSweepCommand(app, run);
  rotorsim::app::registerConvergeCommand(app, run);
  rotorsim::app::registerLiveCommand(app, run);
  rotorsim::app::addCommonOptionChecks(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input: one line, exit code 2 (see --help for the options).
    std::fprintf(stderr, "rotorsim: error: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    return run ? run() : 2;
  } catch (const rotorsim::InputError& e) {
    std::fprintf(stderr, "rotorsim: error: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "rotorsim: failed: out of memory (a grid, image or model too large for this machine)\n");
    return 1;
  } catch (const std::exception& e) {
    // A failure of the program (not of the input): one line, exit code 1 (README: exit codes).
    std::fprintf(stderr, "rotorsim: failed: %s\n", e.what());
    return 1;
  }
}
