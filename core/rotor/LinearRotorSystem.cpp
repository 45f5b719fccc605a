#include "core/rotor/LinearRotorSystem.h"

#include "core/InputError.h"

namespace rotorsim {

LinearRotorSystem linearRotorSystem(const RotorModel& model, double speed,
                                    const std::vector<FilmBearingCoefficients>& films) {
  LinearRotorSystem sys;
  sys.speed = speed;
  sys.shaftDofCount = model.dofCount;
  int n = model.dofCount;
  sys.ringDofs.assign(model.bearings.size(), {-1, -1});
  for (size_t b = 0; b < model.bearings.size(); ++b) {
    const SupportType t = model.bearings[b].type;
    if (t != SupportType::Plain && t != SupportType::FloatingRing) continue;
    bool found = false;
    for (const auto& f : films) found = found || f.station == static_cast<int>(b);
    if (!found)
      throw InputError("bearing " + model.bearings[b].name + ": " + supportTypeName(t) +
                       " station needs linearised film coefficients at this speed");
    if (t == SupportType::FloatingRing) {
      sys.ringDofs[b] = {n, n + 1};
      n += 2;
    }
  }
  sys.dofCount = n;
  const int m = model.dofCount;
  sys.mass = Eigen::MatrixXd::Zero(n, n);
  sys.damping = Eigen::MatrixXd::Zero(n, n);
  sys.stiffness = Eigen::MatrixXd::Zero(n, n);
  sys.mass.topLeftCorner(m, m) = model.mass;
  sys.stiffness.topLeftCorner(m, m) = model.stiffness;
  sys.damping.topLeftCorner(m, m) = model.damping + speed * model.gyroscopic;

  for (const auto& f : films) {
    const RotorBearingStation& st = model.bearings.at(f.station);
    const int j[2] = {st.dofX, st.dofY};
    const auto& ring = sys.ringDofs[f.station];
    if (st.type == SupportType::Plain) {
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          sys.stiffness(j[a], j[b]) += f.innerStiffness(a, b);
          sys.damping(j[a], j[b]) += f.innerDamping(a, b);
        }
    } else if (st.type == SupportType::FloatingRing) {
      const int r[2] = {ring[0], ring[1]};
      sys.mass(r[0], r[0]) += f.ringMass;
      sys.mass(r[1], r[1]) += f.ringMass;
      // Inner film on e = journal - ring: +force on the journal, -force on the ring.
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          const double k = f.innerStiffness(a, b), c = f.innerDamping(a, b);
          sys.stiffness(j[a], j[b]) += k; sys.stiffness(j[a], r[b]) -= k;
          sys.stiffness(r[a], j[b]) -= k; sys.stiffness(r[a], r[b]) += k;
          sys.damping(j[a], j[b]) += c; sys.damping(j[a], r[b]) -= c;
          sys.damping(r[a], j[b]) -= c; sys.damping(r[a], r[b]) += c;
          sys.stiffness(r[a], r[b]) += f.outerStiffness(a, b);
          sys.damping(r[a], r[b]) += f.outerDamping(a, b);
        }
    }
  }
  for (size_t i = 0; i < model.nodeDofs.size(); ++i) {
    const auto& d = model.nodeDofs[i];
    if (d[DofX] >= 0 && d[DofY] >= 0) sys.translations.push_back({d[DofX], d[DofY]});
  }
  return sys;
}

}  // namespace rotorsim
