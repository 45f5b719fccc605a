#include "core/rotor/TimoshenkoElement.h"

#include <array>
#include <cmath>

namespace rotorsim {

namespace {

using Row4 = Eigen::Matrix<double, 1, 4>;

// Shape functions of one bending plane, DOF order (w1, beta1, w2, beta2), where beta is the
// cross-section rotation with beta = dw/dz in the Euler-Bernoulli limit (Friswell et al.
// 2010, Eq. 5.61). xi = z/L.
struct PlaneShape {
  Row4 w, dw, beta, dbeta;  // deflection, its z-derivative, rotation, its z-derivative
};

PlaneShape planeShape(double xi, double L, double phi) {
  const double s = 1.0 / (1.0 + phi);
  const double x2 = xi * xi, x3 = x2 * xi;
  PlaneShape n;
  n.w << s * (1.0 - 3.0 * x2 + 2.0 * x3 + phi * (1.0 - xi)),
      s * L * (xi - 2.0 * x2 + x3 + 0.5 * phi * (xi - x2)),
      s * (3.0 * x2 - 2.0 * x3 + phi * xi),
      s * L * (-x2 + x3 + 0.5 * phi * (-xi + x2));
  n.dw << s * (-6.0 * xi + 6.0 * x2 - phi) / L,
      s * (1.0 - 4.0 * xi + 3.0 * x2 + 0.5 * phi * (1.0 - 2.0 * xi)),
      s * (6.0 * xi - 6.0 * x2 + phi) / L,
      s * (-2.0 * xi + 3.0 * x2 + 0.5 * phi * (-1.0 + 2.0 * xi));
  n.beta << s * 6.0 * (-xi + x2) / L,
      s * (1.0 - 4.0 * xi + 3.0 * x2 + phi * (1.0 - xi)),
      s * 6.0 * (xi - x2) / L,
      s * (-2.0 * xi + 3.0 * x2 + phi * xi);
  n.dbeta << s * 6.0 * (-1.0 + 2.0 * xi) / (L * L),
      s * (-4.0 + 6.0 * xi - phi) / L,
      s * 6.0 * (1.0 - 2.0 * xi) / (L * L),
      s * (-2.0 + 6.0 * xi + phi) / L;
  return n;
}

}  // namespace

double TimoshenkoElement::shearParameter() const {
  const ShaftMaterial& m = section.material;
  const double kGA = section.shearCoefficient() * m.shearModulus() * section.area();
  return 12.0 * m.youngsModulus * section.areaMoment() / (kGA * length * length);
}

TimoshenkoElementMatrices TimoshenkoElement::matrices() const {
  const double L = length;
  const double phi = shearParameter();
  const ShaftMaterial& mat = section.material;
  const double A = section.area(), I = section.areaMoment();
  const double EI = mat.youngsModulus * I;
  const double kGA = section.shearCoefficient() * mat.shearModulus() * A;

  // 4-point Gauss-Legendre on [0, 1].
  const std::array<double, 4> gx = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                                    0.9305681557970263};
  const std::array<double, 4> gw = {0.1739274225634934, 0.3260725774365066, 0.3260725774365066,
                                    0.1739274225634934};

  Eigen::Matrix4d mw = Eigen::Matrix4d::Zero();  // integral of Nw^T Nw dz
  Eigen::Matrix4d mb = Eigen::Matrix4d::Zero();  // integral of Nbeta^T Nbeta dz
  Eigen::Matrix4d kb = Eigen::Matrix4d::Zero();  // bending: integral of Nbeta'^T Nbeta'
  Eigen::Matrix4d ks = Eigen::Matrix4d::Zero();  // shear: integral of (Nw' - Nbeta)^T (..)
  for (int g = 0; g < 4; ++g) {
    const PlaneShape n = planeShape(gx[g], L, phi);
    const double wL = gw[g] * L;
    mw += wL * n.w.transpose() * n.w;
    mb += wL * n.beta.transpose() * n.beta;
    kb += wL * n.dbeta.transpose() * n.dbeta;
    const Row4 gamma = n.dw - n.beta;
    ks += wL * gamma.transpose() * gamma;
  }
  const Eigen::Matrix4d m2 = mat.density * A * mw + mat.density * I * mb;
  const Eigen::Matrix4d k2 = EI * kb + kGA * ks;

  // Plane DOF (w1, beta1, w2, beta2) from element DOF (x, y, theta_x, theta_y) x 2 nodes.
  // x-z plane: w = x, beta = theta_y. y-z plane: w = y, beta = dy/dz = -theta_x.
  Eigen::Matrix<double, 4, 8> tx = Eigen::Matrix<double, 4, 8>::Zero();
  Eigen::Matrix<double, 4, 8> ty = Eigen::Matrix<double, 4, 8>::Zero();
  tx(0, 0) = 1.0; tx(1, 3) = 1.0; tx(2, 4) = 1.0; tx(3, 7) = 1.0;
  ty(0, 1) = 1.0; ty(1, 2) = -1.0; ty(2, 5) = 1.0; ty(3, 6) = -1.0;

  TimoshenkoElementMatrices out;
  out.mass = tx.transpose() * m2 * tx + ty.transpose() * m2 * ty;
  out.stiffness = tx.transpose() * k2 * tx + ty.transpose() * k2 * ty;
  // Gyroscopic moments of the spinning sections: per unit length rho*Ip*Omega couples
  // theta_x and theta_y as on a disk, (theta_x row: +Ip Omega theta_y', theta_y row:
  // -Ip Omega theta_x'), with theta_x = -beta_y and theta_y = beta_x.
  const double rhoIp = mat.density * 2.0 * I;
  out.gyroscopic = rhoIp * (tx.transpose() * mb * ty - ty.transpose() * mb * tx);
  return out;
}

}  // namespace rotorsim
