#pragma once
// The unrolled film (the paper's Fig. 13): pressure p [MPa] above, lubricant fraction
// F [-] below, phi 0..360° in the direction of rotation along x, z across the width along
// y; colour bars with the data's min/max, iso-lines, supply grooves/holes outlined (the
// cells the solver holds at supply pressure), the line of minimum gap, p_max and F_min marked.
#include <string>

#include "core/film/FilmResult.h"
#include "core/film/FilmSpec.h"
#include "render/Figure.h"
#include "render/FontSet.h"
#include "render/Renderer.h"
#include "render/Scene.h"

namespace rotorsim {

struct FieldFigureOptions {
  FigureSize size{175, 110, 300};
  std::string title;            // default: "<spec.name> (<model>)"
  bool gaugePressure = false;   // p - p_amb on a diverging map centred on ambient
  int contourCount = 5;         // iso-lines at nice values inside the data range; 0 = none
  bool smooth = true;           // bilinear between cell centres, else flat cells
  ColormapName pressureMap = ColormapName::Viridis;  // for absolute pressure
};

// Builds the picture (CPU only). Throws std::invalid_argument if the result's arrays do not
// match its grid size.
Scene buildFieldScene(const FontSet& fonts, const FilmSpec& spec, const FilmResult& result,
                      const FieldFigureOptions& options);
// The same two panels into a part of a larger scene (the dashboard).
void drawFieldPanels(Scene& scene, const FontSet& fonts, PixelRect outer, const FilmSpec& spec,
                     const FilmResult& result, const FieldFigureOptions& options);
Figure renderFieldFigure(Renderer& renderer, const FilmSpec& spec, const FilmResult& result,
                         const FieldFigureOptions& options = {});

}  // namespace rotorsim
