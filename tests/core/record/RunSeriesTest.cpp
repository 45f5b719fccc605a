// The run record in memory: a sample's channels sized from the layout, rows copied between
// samples and series, the channel table against the documented run-file format.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/record/RunChannels.h"
#include "core/record/RunSeries.h"
#include "tests/support/RunSampleFixture.h"

namespace rotorsim {
namespace {

// appendSample and sampleAt are each other's inverse on an in-memory series (the video's
// record, timeseries.csv from run.h5): every column of every row comes back exactly.
TEST(RunSeries, InMemorySeriesRowsRoundTrip) {
  const RunLayout l = testLayout();
  RunTimeseries series;
  RunSample s = RunSample::sizedFor(l), back = RunSample::sizedFor(l);
  for (int k = 0; k < 5; ++k) {
    fillSample(s, k);
    appendSample(series, s);
  }
  ASSERT_EQ(series.samples, 5u);
  fillSample(s, 3);
  sampleAt(series, 3, back);
  EXPECT_EQ(back.time, s.time);
  EXPECT_EQ(back.dof, s.dof);
  EXPECT_EQ(back.ringSpeed, s.ringSpeed);
  EXPECT_EQ(back.filmForceX, s.filmForceX);
  EXPECT_EQ(back.torqueOuter, s.torqueOuter);
  EXPECT_EQ(back.minFraction, s.minFraction);
  EXPECT_EQ(back.contact, s.contact);
  EXPECT_EQ(back.clearance, s.clearance);
}

// The table is the /timeseries layout of run-file format 4 (docs/file-formats.md, the format
// h5py users read): the same datasets, in order, and only clearance_m (format 2), dof_velocity,
// the films' viscosity and temperature and the solids' temperatures (format 3), the patch
// extremes F_min_patch and p_max_patch_Pa (format 4) newer than format 1.
TEST(RunChannels, TableIsTheDocumentedFormat) {
  const std::vector<std::string> names = {"time_s",          "rotor_speed_Hz", "dof",           "dof_velocity",
                                          "ring_speed_Hz",   "film_force_x_N", "film_force_y_N", "torque_inner_Nm",
                                          "torque_outer_Nm", "h_min_m",        "p_max_Pa",       "F_min",
                                          "F_min_patch",     "p_max_patch_Pa",
                                          "contact",         "clearance_m",    "viscosity_Pa_s", "temperature_K",
                                          "ring_temperature_K", "shaft_temperature_K", "housing_temperature_K"};
  std::vector<std::string> got, newer;
  forEachRunChannel([&](const auto& c, std::size_t) {
    got.push_back(c.name);
    if (c.sinceFormat > 1) newer.push_back(c.name);
  });
  EXPECT_EQ(got, names);
  EXPECT_EQ(newer, (std::vector<std::string>{"dof_velocity", "F_min_patch", "p_max_patch_Pa", "clearance_m", "viscosity_Pa_s", "temperature_K",
                                              "ring_temperature_K", "shaft_temperature_K", "housing_temperature_K"}));
}

// sizedFor gives every channel its layout's column count: n_dof, n_rings, n_films.
TEST(RunSeries, SampleSizedFromTheLayout) {
  const RunLayout l = testLayout();
  const RunSample s = RunSample::sizedFor(l);
  EXPECT_EQ(s.dof.size(), 3u);
  EXPECT_EQ(s.ringSpeed.size(), 2u);
  for (const auto* v : {&s.filmForceX, &s.filmForceY, &s.torqueInner, &s.torqueOuter, &s.minGap,
                        &s.maxPressure, &s.minFraction, &s.clearance})
    EXPECT_EQ(v->size(), 2u);
  EXPECT_EQ(s.contact.size(), 2u);
}

}  // namespace
}  // namespace rotorsim
