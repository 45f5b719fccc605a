#include "core/rotor/BearingSpec.h"

namespace rotorsim {

const char* supportTypeName(SupportType t) {
  switch (t) {
    case SupportType::Rigid: return "rigid";
    case SupportType::Linear: return "linear";
    case SupportType::Plain: return "plain";
    case SupportType::FloatingRing: return "floating-ring";
  }
  return "?";
}

bool parseSupportType(const std::string& name, SupportType& out) {
  for (SupportType t : {SupportType::Rigid, SupportType::Linear, SupportType::Plain,
                        SupportType::FloatingRing})
    if (name == supportTypeName(t)) {
      out = t;
      return true;
    }
  return false;
}

}  // namespace rotorsim
