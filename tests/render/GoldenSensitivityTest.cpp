// The golden comparison must catch what matters: one changed character of a label, or a
// changed colour map, makes the field figure "different" from its golden image, while
// rendering the same figure twice is alike (determinism).
#include <gtest/gtest.h>

#include "render/FieldFigure.h"
#include "render/SyntheticData.h"
#include "tests/render/GoldenImage.h"

namespace rotorsim {
namespace {

FieldFigureOptions goldenFieldOptions() {
  FieldFigureOptions o;
  o.size.widthPx = 600;
  o.size.heightPx = 400;
  o.size.dpi = 100;
  return o;
}

Image goldenField() {
  const PngFile f = readPng(testing::goldenPath("field"));
  return f.image;
}

TEST(GoldenSensitivity, SameSceneRendersIdentically) {
  Renderer r;
  const FilmExample film = ocvirkFilm();
  const Image a = renderFieldFigure(r, film.spec, film.result, goldenFieldOptions()).image;
  const Image b = renderFieldFigure(r, film.spec, film.result, goldenFieldOptions()).image;
  EXPECT_EQ(rootMeanSquareDifference(a, b), 0.0);
}

TEST(GoldenSensitivity, OneCharacterOfTheTitleChangedIsDifferent) {
  Renderer r;
  const FilmExample film = ocvirkFilm();
  FieldFigureOptions o = goldenFieldOptions();
  o.title = "inner film (short bearing)";  // golden: "inner film (short-bearing)"
  const Image changed = renderFieldFigure(r, film.spec, film.result, o).image;
  double rmse = 0, strong = 0;
  EXPECT_FALSE(testing::alikeUnderGoldenTolerance(changed, goldenField(), &rmse, &strong));
  RecordProperty("rmse", std::to_string(rmse));
  RecordProperty("strongFraction", std::to_string(strong));
  std::printf("title change: rmse %.3f, %.4f %% strongly different pixels\n", rmse, strong * 100);
}

TEST(GoldenSensitivity, ChangedColourMapIsDifferent) {
  Renderer r;
  const FilmExample film = ocvirkFilm();
  FieldFigureOptions o = goldenFieldOptions();
  o.pressureMap = ColormapName::CoolWarm;
  const Image changed = renderFieldFigure(r, film.spec, film.result, o).image;
  double rmse = 0, strong = 0;
  EXPECT_FALSE(testing::alikeUnderGoldenTolerance(changed, goldenField(), &rmse, &strong));
  std::printf("colour map change: rmse %.3f, %.4f %% strongly different pixels\n", rmse, strong * 100);
}

}  // namespace
}  // namespace rotorsim
