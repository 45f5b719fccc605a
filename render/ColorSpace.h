#pragma once
// Colour-space conversions used to build and test the colour maps: sRGB (IEC 61966-2-1),
// CIE XYZ / L*a*b* with the D65 white, and Oklab (B. Ottosson, 2020).
namespace rotorsim {

struct Vec3d {
  double x = 0, y = 0, z = 0;
};

double srgbToLinear(double c);  // c in [0, 1]
double linearToSrgb(double c);
Vec3d srgbToLab(Vec3d rgb);    // rgb in [0, 1]; L* in [0, 100]
Vec3d labToSrgb(Vec3d lab);    // unclamped
Vec3d srgbToOklab(Vec3d rgb);
Vec3d oklabToSrgb(Vec3d lab);  // unclamped

}  // namespace rotorsim
