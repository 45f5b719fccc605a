#pragma once
// Where the two bodies of one film are and how they move: the input of a film solve.
namespace rotorsim {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

struct FilmKinematics {
  Vec2 innerPosition, innerVelocity;  // centre of the inner body (journal / ring) [m, m/s]
  Vec2 outerPosition, outerVelocity;  // centre of the outer body (ring bore / housing)
  double innerSpin = 0.0;  // angular speed of the inner body [rad/s], + in the direction of phi
  double outerSpin = 0.0;  // angular speed of the outer body [rad/s]
  double innerAngle = 0.0;  // rotation angle of the inner body [rad] (places holes on it)
  double outerAngle = 0.0;  // rotation angle of the outer body [rad]
};

}  // namespace rotorsim
