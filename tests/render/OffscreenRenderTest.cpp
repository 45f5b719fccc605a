// The off-screen rendering base: both context backends make a core-profile context, a
// filled rectangle lands on exactly the pixels it covers (no antialiasing on pixel-aligned
// edges), rows come back top-down, and a shader error names the .glsl file and line.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "render/Colormap.h"
#include "render/OffscreenContext.h"
#include "render/Renderer.h"
#include "render/ShaderProgram.h"

namespace rotorsim {
namespace {

TEST(OffscreenContext, OsmesaGivesCoreProfile33OrNewer) {
  auto ctx = createOsmesaContext();
  const std::string v = ctx->version();
  EXPECT_NE(v.find("Core Profile"), std::string::npos) << v;
  EXPECT_GE(std::stod(v), 3.3) << v;
}

TEST(OffscreenContext, EglSurfacelessGivesCoreProfile) {
  auto ctx = createEglContext();
  const std::string v = ctx->version();
  EXPECT_NE(v.find("Core Profile"), std::string::npos) << v;
  EXPECT_GE(std::stod(v), 3.3) << v;
}

// A rectangle with pixel-aligned edges covers whole pixels: every sample of a pixel is
// inside or outside, so the multisample resolve gives the exact colour or the background.
void expectExactRectangle(ContextBackend backend, int samples = 4) {
  Renderer renderer(backend);
  Scene s;
  s.samples = samples;
  s.width = 40;
  s.height = 30;
  s.canvas.fillRect(10, 5, 25, 20, {200, 30, 60, 255});
  const Image im = renderer.render(s);
  ASSERT_EQ(im.width, 40);
  ASSERT_EQ(im.height, 30);
  int inside = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const bool in = x >= 10 && x < 25 && y >= 5 && y < 20;  // top-down rows, y = 5 is near the top
      const Rgba8 expected = in ? Rgba8{200, 30, 60, 255} : Rgba8{255, 255, 255, 255};
      ASSERT_EQ(im.at(x, y), expected) << "pixel " << x << "," << y;
      inside += in;
    }
  EXPECT_EQ(inside, 15 * 15);
}

TEST(Renderer, FilledRectangleIsPixelExactOsmesa) { expectExactRectangle(ContextBackend::OSMesa); }
TEST(Renderer, FilledRectangleIsPixelExactEgl) { expectExactRectangle(ContextBackend::EGL); }
TEST(Renderer, FilledRectangleIsPixelExactSingleSample) { expectExactRectangle(ContextBackend::OSMesa, 1); }

// The colour-bar ramp: a 1 x 256 field of values (k + 0.5)/256 through the map, one pixel
// per entry, nearest sampling: row y from the top must be exactly table[255 - y].
TEST(Renderer, ColormapRampIsPixelExact) {
  Renderer renderer;
  for (ColormapName name : {ColormapName::Viridis, ColormapName::CoolWarm}) {
    Scene s;
    s.width = 8;
    s.height = 256;
    FieldLayer f;
    f.rect = {2, 0, 6, 256};
    f.columns = 1;
    f.rows = 256;
    for (int k = 0; k < 256; ++k) f.values.push_back((k + 0.5f) / 256.0f);
    f.smooth = false;
    f.map = name;
    s.fields.push_back(f);
    const Image im = renderer.render(s);
    const Colormap& map = colormap(name);
    for (int y = 0; y < 256; ++y)
      for (int x = 2; x < 6; ++x) ASSERT_EQ(im.at(x, y), map.table[255 - y]) << map.name << " row " << y;
    EXPECT_EQ(im.at(0, 100), (Rgba8{255, 255, 255, 255}));
  }
}

TEST(ShaderProgram, CompileErrorNamesFileAndLine) {
  auto ctx = createOsmesaContext();
  const char* vs = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
  // Line 4 uses an undeclared identifier.
  const char* fs = "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(undeclaredThing);\n}\n";
  try {
    ShaderProgram p(ctx->gl(), "ok.vert.glsl", vs, "broken.frag.glsl", fs);
    FAIL() << "a broken shader compiled";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.frag.glsl:4:"), std::string::npos) << e.what();
  }
}

TEST(ShaderProgram, LogAttributionRewritesMesaAndNvidiaLocations) {
  EXPECT_EQ(attributeShaderLog("a.glsl", "0:12(5): error: x undeclared\n"), "a.glsl:12: error: x undeclared");
  EXPECT_EQ(attributeShaderLog("b.glsl", "0(7) : error C1008: bad"), "b.glsl:7: error C1008: bad");
}

TEST(ShaderProgram, EveryEmbeddedShaderCompiles) {
  // The Renderer builds all its programs at construction; this throws on any error.
  EXPECT_NO_THROW(Renderer r);
}

}  // namespace
}  // namespace rotorsim

namespace rotorsim {
namespace {

// A clipped field keeps each value at its place: a 4-column field over x = 0..40 px,
// clipped to x = 10..40, shows columns 1..3 exactly where they were (nearest sampling).
TEST(Renderer, ClippedFieldKeepsValuesInPlace) {
  Renderer renderer;
  Scene s;
  s.width = 40;
  s.height = 4;
  FieldLayer f;
  f.rect = {0, 0, 40, 4};
  f.columns = 4;
  f.rows = 1;
  f.values = {0.1f, 0.35f, 0.6f, 0.85f};
  f.smooth = false;
  f.clipToRect({10, 0, 40, 4});
  s.fields.push_back(f);
  const Image im = renderer.render(s);
  const Colormap& map = colormap(ColormapName::Viridis);
  EXPECT_EQ(im.at(5, 2), (Rgba8{255, 255, 255, 255}));  // clipped away
  EXPECT_EQ(im.at(15, 2), map(0.35));
  EXPECT_EQ(im.at(25, 2), map(0.6));
  EXPECT_EQ(im.at(35, 2), map(0.85));
}

}  // namespace
}  // namespace rotorsim

namespace rotorsim {
namespace {

// A feathered line (single sample, video frames) keeps its width: summed over a column,
// the ink of a 3 px line is 3 px (core 2 px opaque + two 1 px ramps of mean 1/2), wherever
// the line sits between pixel rows.
TEST(Renderer, FeatheredLineInkEqualsItsWidth) {
  Renderer renderer;
  for (float y : {20.0f, 20.3f, 20.5f, 20.85f}) {
    Scene s;
    s.width = 40;
    s.height = 40;
    s.samples = 1;
    s.canvas.feather = 1;
    s.canvas.line({5, y}, {35, y}, 3, {0, 0, 0, 255});
    const Image im = renderer.render(s);
    double ink = 0;
    for (int row = 0; row < 40; ++row) ink += (255 - im.at(20, row).r) / 255.0;
    EXPECT_NEAR(ink, 3.0, 0.02) << "line at y = " << y;  // 8-bit rounding of a few pixels
  }
}

}  // namespace
}  // namespace rotorsim
