#include "core/post/RunUpChannels.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "core/InputError.h"

namespace rotorsim {
namespace {

bool hasDof(const RunLayout& l, const std::string& name) {
  return std::find(l.dofNames.begin(), l.dofNames.end(), name) != l.dofNames.end();
}

bool isSensorName(const std::string& s) {
  return s.size() >= 2 && s[0] == 'S' &&
         std::all_of(s.begin() + 1, s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::vector<std::string> bearingStations(const RunLayout& l) {
  std::vector<std::string> out;
  for (const auto& g : l.filmGeometry)
    if (std::find(out.begin(), out.end(), g.bearing) == out.end()) out.push_back(g.bearing);
  return out;
}

}  // namespace

int ringIndexOf(const RunLayout& l, const std::string& bearing) {
  for (std::size_t r = 0; r < l.ringNames.size(); ++r)
    if (l.ringNames[r] == bearing || l.ringNames[r] == bearing + ".ring") return static_cast<int>(r);
  return -1;
}

std::vector<AnalysisSensor> sensorsFromLayout(const RunLayout& l) {
  std::vector<AnalysisSensor> out;
  for (const auto& n : l.dofNames) {
    if (n.size() < 3 || n.compare(n.size() - 2, 2, ".x") != 0) continue;
    const std::string s = n.substr(0, n.size() - 2);
    if (isSensorName(s) && hasDof(l, s + ".y")) out.push_back({s, s + ".x", s + ".y", -1});
  }
  for (const auto& b : bearingStations(l))
    if (hasDof(l, b + ".shaft.x") && hasDof(l, b + ".shaft.y"))
      out.push_back({b, b + ".shaft.x", b + ".shaft.y", ringIndexOf(l, b)});
  return out;
}

std::vector<AnalysisBearing> bearingsFromLayout(const RunLayout& l, const std::string& path) {
  std::vector<AnalysisBearing> out;
  for (const auto& station : bearingStations(l)) {
    int inner = -1, outer = -1;
    for (std::size_t f = 0; f < l.filmGeometry.size(); ++f) {
      const auto& g = l.filmGeometry[f];
      if (g.bearing != station) continue;
      (g.outerX.empty() ? outer : inner) = static_cast<int>(f);
    }
    if (inner < 0 || outer < 0)
      throw InputError(fmt::format("{}: bearing '{}' needs an inner film (journal in ring) and an outer film "
                                   "(ring in housing); the file's film geometry has {}",
                                   path, station, inner < 0 ? "no inner film" : "no outer film"));
    const auto& gi = l.filmGeometry[inner];
    AnalysisBearing b;
    b.name = station;
    b.shaftX = gi.innerX;
    b.shaftY = gi.innerY;
    b.ringX = gi.outerX;
    b.ringY = gi.outerY;
    b.ring = std::max(ringIndexOf(l, station), 0);
    b.innerClearance = gi.clearance;
    b.outerClearance = l.filmGeometry[outer].clearance;
    b.innerFilm = inner;
    b.outerFilm = outer;
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace rotorsim
