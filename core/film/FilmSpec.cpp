#include "core/film/FilmSpec.h"

namespace rotorsim {

const char* cavitationModelName(CavitationModel m) {
  switch (m) {
    case CavitationModel::TwoPhase: return "two-phase";
    case CavitationModel::HalfSommerfeld: return "half-sommerfeld";
    case CavitationModel::Elrod: return "elrod";
    case CavitationModel::ShortBearing: return "short-bearing";
  }
  return "?";
}

bool parseCavitationModel(const std::string& name, CavitationModel& out) {
  for (CavitationModel m : {CavitationModel::TwoPhase, CavitationModel::HalfSommerfeld,
                            CavitationModel::Elrod, CavitationModel::ShortBearing}) {
    if (name == cavitationModelName(m)) {
      out = m;
      return true;
    }
  }
  return false;
}

}  // namespace rotorsim
