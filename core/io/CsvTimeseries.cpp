#include "core/io/CsvTimeseries.h"

#include <fmt/format.h>

#include "core/InputError.h"

namespace rotorsim {
namespace {

std::vector<std::size_t> dofIndices(const RunLayout& l, const std::vector<std::string>& dofs) {
  std::vector<std::size_t> idx;
  for (const auto& name : dofs) {
    std::size_t c = 0;
    while (c < l.dofNames.size() && l.dofNames[c] != name) ++c;
    if (c == l.dofNames.size()) {
      std::string all;
      for (const auto& n : l.dofNames) all += (all.empty() ? "" : ", ") + n;
      throw InputError(fmt::format("timeseries.csv: unknown dof '{}' (dofs: {})", name, all));
    }
    idx.push_back(c);
  }
  return idx;
}

}  // namespace

std::vector<std::string> TimeseriesCsvWriter::header(const RunLayout& l,
                                                     const std::vector<std::string>& dofs) {
  dofIndices(l, dofs);  // validates
  std::vector<std::string> h = {"time_s", "rotor_speed_Hz"};
  h.insert(h.end(), dofs.begin(), dofs.end());
  for (const auto& r : l.ringNames) h.push_back(r + ".speed_Hz");
  for (const auto& f : l.filmNames)
    for (const char* c : {".force_x_N", ".force_y_N", ".h_min_m", ".p_max_Pa", ".F_min", ".contact"})
      h.push_back(f + c);
  return h;
}

TimeseriesCsvWriter::TimeseriesCsvWriter(const std::string& path, const RunLayout& layout,
                                         const std::vector<std::string>& mainDofs, int flushEvery)
    : writer_(path, header(layout, mainDofs), flushEvery),
      dofIndex_(dofIndices(layout, mainDofs)),
      row_(header(layout, mainDofs).size(), 0.0) {}

void TimeseriesCsvWriter::append(const RunSample& s) {
  std::size_t i = 0;
  row_[i++] = s.time;
  row_[i++] = s.rotorSpeed;
  for (std::size_t c : dofIndex_) row_[i++] = s.dof.at(c);
  for (double v : s.ringSpeed) row_[i++] = v;
  for (std::size_t f = 0; f < s.filmForceX.size(); ++f) {
    row_[i++] = s.filmForceX[f];
    row_[i++] = s.filmForceY[f];
    row_[i++] = s.minGap[f];
    row_[i++] = s.maxPressure[f];
    row_[i++] = s.minFraction[f];
    row_[i++] = s.contact[f];
  }
  if (i != row_.size()) throw std::invalid_argument("timeseries.csv: sample does not match the layout");
  writer_.writeRow(row_);
}

}  // namespace rotorsim
