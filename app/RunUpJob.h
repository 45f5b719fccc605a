#pragma once
// One run-up written to a folder: DIR/run.h5 (every DOF, rings, films, fields,
// checkpoints; core/io/RunFile.h), DIR/timeseries.csv (the main channels) and
// DIR/summary.json (status, counters, timing). Used by `rotorsim run` and `rotorsim study`.
//
// Ctrl-C (SIGINT) or a failure of the integration ends the run with a valid, flushed
// run.h5 whose status says where and why; `resume` continues it from its last checkpoint and
// gives the same file as an uninterrupted run.
#include <functional>
#include <optional>
#include <string>

#include "app/video/VideoOptions.h"
#include "core/config/RotorConfig.h"
#include "core/film/FilmSpec.h"
#include "core/record/RunData.h"
#include "core/runup/RunUpSimulation.h"

namespace rotorsim::app {

struct RunJobOptions {
  std::string config;                      // TOML path; empty = the built-in paper rotor
  std::optional<CavitationModel> model;    // overrides [runup] model
  std::optional<double> duration;          // simulated time to run [s] (default: the whole profile)
  std::string out = "run";                 // output folder
  bool resume = false;                     // continue out/run.h5 from its last checkpoint
  int threads = 0;                         // threads for the films (1 = no worker; 0 = runup.film_threads)
  bool progress = true;                    // progress lines on stderr
  std::optional<double> fieldInterval;     // overrides [runup] field_interval_ms [s]
  const VideoOptions* video = nullptr;     // the run-up video as a by-product (app/RunUpVideo.h)
  int videoRenderDelayMs = 0;              // tests: an artificially slow renderer
  // Called after each sample with the simulation at that instant (video frames, tests);
  // the sample index counts from the start of the run.
  std::function<void(const RunUpSimulation&, const RunSample&, long sample)> onSample;
  // A branch (`rotorsim live`'s "restart from here"): start from this checkpoint of another
  // run of the same rotor, not from the static equilibrium (none: from the start); a
  // non-empty `branchOf` names the run it branched from.
  const RunCheckpoint* startFrom = nullptr;
  std::string branchOf;
  // Asked before each sample: a non-empty answer stops the run, "interrupted: <answer>".
  std::function<std::string()> stopRequest;
};

struct RunJobResult {
  std::string status;   // "complete", "interrupted: ...", "failed: ..."
  int exitCode = 0;     // 0 complete, 1 failed, 130 interrupted
  std::string runFile;  // path of run.h5
};

// Bad input (config, options, unwritable folder, nothing to resume) throws InputError before
// anything is computed.
RunJobResult runRunUpJob(const RunJobOptions& options);

// The config a run file was made with: its own copy in /meta (the source it came from in its
// trailer) and its model. InputError naming the file if the model is not one of this program.
RotorConfig configOfRecordedRun(const std::string& runFile, const RunData& run);

// Asks a running job to stop after the current sample (what SIGINT does).
void requestStop();
// Whether SIGINT (or requestStop) asked the running job to stop.
bool stopRequestedByUser();

}  // namespace rotorsim::app
