#include "render/Renderer.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/OverlayLayer.h"
#include "render/RegionCache.h"
#include "render/RenderTarget.h"
#include "render/ShaderProgram.h"

namespace rotorsim {

namespace {

// The font atlas and the ImGui context that draws with it, for one resolution.
struct TextResources {
  std::unique_ptr<FontSet> fonts;
  ImGuiContext* imgui = nullptr;
  GLuint texture = 0;
};

}  // namespace

struct Renderer::Impl {
  const GlApi& gl;
  int samples;
  ShaderProgram plot, field, imgui, surface;
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLuint colormapTextures[2] = {0, 0};
  GLuint fieldTexture = 0;
  std::map<long, TextResources> text;  // by dpi * 1000
  std::map<const ImFontAtlas*, GLuint> overlayAtlases;
  std::unique_ptr<RenderTarget> target;
  std::vector<std::unique_ptr<RegionCache>> regionCaches;  // per scene region, for `target`
  std::unique_ptr<OverlayLayer> overlayLayer;               // of `target`'s size

  Impl(const GlApi& g, int s)
      : gl(g), samples(s),
        plot(g, "plot.vert.glsl", "plot.frag.glsl"),
        field(g, "field.vert.glsl", "field.frag.glsl"),
        imgui(g, "imgui.vert.glsl", "imgui.frag.glsl"),
        surface(g, "surface.vert.glsl", "surface.frag.glsl") {
    gl.GenVertexArrays(1, &vao);
    gl.GenBuffers(1, &vbo);
    gl.GenBuffers(1, &ibo);
    for (ColormapName name : {ColormapName::Viridis, ColormapName::CoolWarm}) {
      const Colormap& map = colormap(name);
      GLuint& tex = colormapTextures[int(name)];
      gl.GenTextures(1, &tex);
      gl.BindTexture(GL_TEXTURE_2D, tex);
      gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 256, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, map.table.data());
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    gl.GenTextures(1, &fieldTexture);
  }

  ~Impl() {
    for (auto& [atlas, texture] : overlayAtlases) gl.DeleteTextures(1, &texture);
    for (auto& [key, t] : text) {
      ImGui::DestroyContext(t.imgui);
      gl.DeleteTextures(1, &t.texture);
    }
    gl.DeleteTextures(2, colormapTextures);
    gl.DeleteTextures(1, &fieldTexture);
    gl.DeleteBuffers(1, &vbo);
    gl.DeleteBuffers(1, &ibo);
    gl.DeleteVertexArrays(1, &vao);
  }

  GLuint uploadAtlas(ImFontAtlas& atlas) {
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    atlas.GetTexDataAsRGBA32(&pixels, &w, &h);
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    atlas.SetTexID(reinterpret_cast<ImTextureID>(std::uintptr_t(texture)));
    return texture;
  }

  GLuint overlayAtlas(ImFontAtlas& atlas) {
    auto it = overlayAtlases.find(&atlas);
    if (it != overlayAtlases.end()) return it->second;
    return overlayAtlases.emplace(&atlas, uploadAtlas(atlas)).first->second;
  }

  TextResources& textFor(double dpi) {
    const long key = std::lround(dpi * 1000);
    auto it = text.find(key);
    if (it != text.end()) return it->second;
    TextResources t;
    t.fonts = std::make_unique<FontSet>(dpi);
    ImFontAtlas& atlas = t.fonts->atlas();
    t.texture = uploadAtlas(atlas);
    t.imgui = ImGui::CreateContext(&atlas);
    ImGui::SetCurrentContext(t.imgui);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini: a figure must not depend on a file
    io.LogFilename = nullptr;
    io.BackendRendererName = "rotorsim";
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;  // > 64k vertices per list
    return text.emplace(key, std::move(t)).first->second;
  }

  void setViewport(const ShaderProgram& p, const Scene& s) const {
    gl.Uniform2f(p.uniform("viewportSize"), float(s.width), float(s.height));
  }

  void drawCanvas(const Canvas& c, const Scene& s) {
    if (c.vertices.empty()) return;
    plot.use();
    setViewport(plot, s);
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(c.vertices.size() * sizeof(ColorVertex)), c.vertices.data(),
                  GL_STREAM_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ColorVertex), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ColorVertex),
                           reinterpret_cast<void*>(offsetof(ColorVertex, r)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(ColorVertex),
                           reinterpret_cast<void*>(offsetof(ColorVertex, across)));
    gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(c.vertices.size()));
  }

  void drawField(const FieldLayer& f, const Scene& s) {
    if (f.columns < 1 || f.rows < 1 || f.values.size() != std::size_t(f.columns) * f.rows)
      throw std::invalid_argument("FieldLayer: values must be columns x rows");
    field.use();
    setViewport(field, s);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, fieldTexture);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, f.columns, f.rows, 0, GL_RED, GL_FLOAT, f.values.data());
    const GLint filter = f.smooth ? GL_LINEAR : GL_NEAREST;
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, f.periodicColumns ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, colormapTextures[int(f.map)]);
    gl.Uniform1i(field.uniform("field"), 0);
    gl.Uniform1i(field.uniform("colormap"), 1);
    gl.Uniform1f(field.uniform("valueMin"), f.valueMin);
    gl.Uniform1f(field.uniform("valueMax"), f.valueMax);
    // Two triangles; t = 0 at the bottom edge (row 0), 1 at the top.
    const float s0 = f.texS0, s1 = f.texS1, t0 = f.texT0, t1 = f.texT1;
    const float q[] = {f.rect.x0, f.rect.y1, s0, t0, f.rect.x1, f.rect.y1, s1, t0, f.rect.x1, f.rect.y0, s1, t1,
                       f.rect.x0, f.rect.y1, s0, t0, f.rect.x1, f.rect.y0, s1, t1, f.rect.x0, f.rect.y0, s0, t1};
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof q, q, GL_STREAM_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), reinterpret_cast<void*>(2 * sizeof(float)));
    gl.DrawArrays(GL_TRIANGLES, 0, 6);
    gl.ActiveTexture(GL_TEXTURE0);
  }

  void drawSurface(const SurfaceLayer& m, const Scene& s) {
    const std::size_t n = m.positions.size() / 3;
    if (m.normals.size() != 3 * n || m.values.size() != n) throw std::invalid_argument("SurfaceLayer: sizes differ");
    std::vector<float> interleaved(n * 7);
    for (std::size_t k = 0; k < n; ++k) {
      for (int c = 0; c < 3; ++c) {
        interleaved[k * 7 + c] = m.positions[k * 3 + c];
        interleaved[k * 7 + 3 + c] = m.normals[k * 3 + c];
      }
      interleaved[k * 7 + 6] = m.values[k];
    }
    // GL's viewport origin is the bottom-left corner.
    gl.Viewport(GLint(m.viewport.x0), GLint(s.height - m.viewport.y1), GLsizei(m.viewport.width()),
                GLsizei(m.viewport.height()));
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    surface.use();
    gl.UniformMatrix4fv(surface.uniform("viewProjection"), 1, GL_FALSE, m.viewProjection.data());
    gl.Uniform3f(surface.uniform("lightDirection"), m.light[0], m.light[1], m.light[2]);
    gl.Uniform3f(surface.uniform("eyePosition"), m.eye[0], m.eye[1], m.eye[2]);
    gl.Uniform1f(surface.uniform("valueMin"), m.valueMin);
    gl.Uniform1f(surface.uniform("valueMax"), m.valueMax);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, colormapTextures[int(m.map)]);
    gl.Uniform1i(surface.uniform("colormap"), 1);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(), GL_STREAM_DRAW);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(unsigned)), m.indices.data(),
                  GL_STREAM_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(6 * sizeof(float)));
    gl.DrawElements(GL_TRIANGLES, GLsizei(m.indices.size()), GL_UNSIGNED_INT, nullptr);
    gl.Disable(GL_DEPTH_TEST);
    gl.Viewport(0, 0, s.width, s.height);
  }

  // `clip`: the part of the scene the text may draw into.
  void drawText(const std::vector<TextItem>& texts, const Scene& s, const PixelRect& clip) {
    if (texts.empty()) return;
    TextResources& t = textFor(s.dpi);
    ImGui::SetCurrentContext(t.imgui);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(s.width), float(s.height));
    io.DeltaTime = 1.0f / 60.0f;  // fixed: nothing may depend on wall time
    ImGui::NewFrame();
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    // ImGui culls glyphs outside the clip rectangle before we rotate them: a vertical label
    // laid out horizontally may reach past the image edge, so clip only after rotation.
    list->PushClipRect(ImVec2(-1e5f, -1e5f), ImVec2(1e5f, 1e5f), false);
    for (const TextItem& item : texts) {
      ImFont* font = t.fonts->font(item.sizePt, item.bold);
      const float size = t.fonts->pixels(item.sizePt);
      const ImVec2 box = font->CalcTextSizeA(size, 1e9f, 0.0f, item.text.c_str());
      // Top-left of the unrotated box, on whole pixels so horizontal text stays crisp.
      const float left = std::round(item.x - item.alignX * box.x), top = std::round(item.y - item.alignY * box.y);
      const int first = list->VtxBuffer.Size;
      const ImU32 col = IM_COL32(item.color.r, item.color.g, item.color.b, item.color.a);
      list->AddText(font, size, ImVec2(left, top), col, item.text.c_str());
      if (item.vertical) {
        // Rotate the glyph quads 90° counter-clockwise about the anchor: (dx, dy) -> (dy, -dx).
        const float ax = std::round(item.x), ay = std::round(item.y);
        for (int k = first; k < list->VtxBuffer.Size; ++k) {
          ImVec2& p = list->VtxBuffer[k].pos;
          const float dx = p.x - ax, dy = p.y - ay;
          p = ImVec2(ax + dy, ay - dx);
        }
      }
    }
    list->PopClipRect();
    ImGui::Render();
    renderImGui(ImGui::GetDrawData(), t.texture, s, clip);
  }

  static PixelRect whole(const Scene& s) { return {0, 0, float(s.width), float(s.height)}; }

  // The overlay through its layer: the changed rectangles drawn again on transparent black,
  // then the layer laid over the frame (premultiplied "over") within its bounds. Returns the
  // pixels drawn again.
  double drawLayered(const ImDrawData& data, GLuint atlas, const Scene& s) {
    if (!overlayLayer) overlayLayer = std::make_unique<OverlayLayer>(gl, target->width(), target->height());
    OverlayLayer& layer = *overlayLayer;
    double redrawn = 0;
    for (const PixelRect& dirty : layer.update(data)) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, layer.framebuffer());
      gl.Enable(GL_SCISSOR_TEST);
      gl.Scissor(GLint(dirty.x0), GLint(s.height - dirty.y1), GLsizei(dirty.width()), GLsizei(dirty.height()));
      gl.ClearColor(0, 0, 0, 0);
      gl.Clear(GL_COLOR_BUFFER_BIT);
      gl.Disable(GL_SCISSOR_TEST);
      renderImGui(&data, atlas, s, dirty);
      redrawn += double(dirty.width()) * dirty.height();
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, target->framebuffer());
    const PixelRect b = layer.bounds();
    if (!(b.x1 > b.x0 && b.y1 > b.y0)) return redrawn;
    // One quad of ImDrawVerts through the ImGui shader (white: the texel as it is); the
    // layer's row 0 is GL's bottom row.
    const float W = float(s.width), H = float(s.height);
    const ImU32 white = IM_COL32(255, 255, 255, 255);
    auto v = [&](float x, float y) { return ImDrawVert{ImVec2(x, y), ImVec2(x / W, 1 - y / H), white}; };
    const ImDrawVert quad[6] = {v(b.x0, b.y0), v(b.x1, b.y0), v(b.x1, b.y1), v(b.x0, b.y0), v(b.x1, b.y1), v(b.x0, b.y1)};
    imgui.use();
    setViewport(imgui, s);
    gl.Uniform1i(imgui.uniform("fontAtlas"), 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, layer.texture());
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STREAM_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
    gl.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied
    gl.DrawArrays(GL_TRIANGLES, 0, 6);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    return redrawn;
  }

  // Region k of the scene: its kept pixels if they show the same content, else drawn on the
  // background (cleared just before) within its rectangle and kept.
  void drawRegion(std::size_t k, const Scene& s, RenderTimes& times) {
    const SceneRegion& g = s.regions[k];
    const bool cacheable = target->samples() == 1;
    if (cacheable && regionCaches.size() > k && regionCaches[k] && regionCaches[k]->holds(g, s)) {
      regionCaches[k]->restore(target->framebuffer());
      ++times.regionsReused;
      return;
    }
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(GLint(g.rect.x0), GLint(s.height - g.rect.y1), GLsizei(g.rect.width()), GLsizei(g.rect.height()));
    drawCanvas(g.canvas, s);
    gl.Disable(GL_SCISSOR_TEST);
    drawText(g.texts, s, g.rect);  // scissors each command itself, within the rectangle
    ++times.regionsDrawn;
    if (!cacheable) return;
    if (regionCaches.size() <= k) regionCaches.resize(k + 1);
    if (!regionCaches[k]) regionCaches[k] = std::make_unique<RegionCache>(gl, target->width(), target->height());
    regionCaches[k]->store(g, s, target->framebuffer());
  }

  // The project's own renderer of ImGui's draw lists (ImGui's OpenGL3 backend loads GL
  // through its own loader, which cannot reach OSMesa's entry points).
  // Each command is scissored to its own clip rectangle within `clip`.
  void renderImGui(const ImDrawData* data, GLuint texture, const Scene& s, const PixelRect& clip) {
    imgui.use();
    setViewport(imgui, s);
    gl.Uniform1i(imgui.uniform("fontAtlas"), 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.BindVertexArray(vao);
    gl.Enable(GL_SCISSOR_TEST);
    for (int n = 0; n < data->CmdListsCount; ++n) {
      const ImDrawList* list = data->CmdLists[n];
      gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
      gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(list->VtxBuffer.Size * sizeof(ImDrawVert)), list->VtxBuffer.Data,
                    GL_STREAM_DRAW);
      gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
      gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(list->IdxBuffer.Size * sizeof(ImDrawIdx)),
                    list->IdxBuffer.Data, GL_STREAM_DRAW);
      gl.EnableVertexAttribArray(0);
      gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert),
                             reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
      gl.EnableVertexAttribArray(1);
      gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert),
                             reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
      gl.EnableVertexAttribArray(2);
      gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert),
                             reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
      for (const ImDrawCmd& cmd : list->CmdBuffer) {
        if (cmd.UserCallback || cmd.ElemCount == 0) continue;
        const float x0 = std::max(cmd.ClipRect.x, clip.x0), y0 = std::max(cmd.ClipRect.y, clip.y0);
        const float x1 = std::min(cmd.ClipRect.z, clip.x1), y1 = std::min(cmd.ClipRect.w, clip.y1);
        if (x1 <= x0 || y1 <= y0) continue;
        gl.Scissor(GLint(x0), GLint(s.height - y1), GLsizei(x1 - x0), GLsizei(y1 - y0));
        gl.DrawElementsBaseVertex(GL_TRIANGLES, GLsizei(cmd.ElemCount),
                                  sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                                  reinterpret_cast<void*>(cmd.IdxOffset * sizeof(ImDrawIdx)), GLint(cmd.VtxOffset));
      }
    }
    gl.Disable(GL_SCISSOR_TEST);
  }
};

Renderer::Renderer(ContextBackend backend, int samples)
    : context_(createOffscreenContext(backend)), meter_("llvmpipe") {
  impl_ = std::make_unique<Impl>(context_->gl(), samples);
}

Renderer::~Renderer() {
  context_->makeCurrent();
  impl_.reset();
}

int Renderer::samples() const { return impl_->target ? impl_->target->samples() : impl_->samples; }

const FontSet& Renderer::fonts(double dpi) {
  context_->makeCurrent();
  return *impl_->textFor(dpi).fonts;
}

void Renderer::render(const Scene& scene, Image& out) { render(scene, ImGuiOverlay{}, out); }

void Renderer::render(const Scene& scene, const ImGuiOverlay& overlay, Image& out, bool sameScene) {
  const CpuSample t0 = meter_.now();
  context_->makeCurrent();
  Impl& r = *impl_;
  const GlApi& gl = context_->gl();
  const int samples = std::min(scene.samples, r.samples);
  if (!r.target || r.target->width() != scene.width || r.target->height() != scene.height ||
      r.target->requestedSamples() != samples) {
    r.regionCaches.clear();
    r.overlayLayer.reset();
    r.target = std::make_unique<RenderTarget>(gl, scene.width, scene.height, samples);
  }
  r.target->bind();
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_BLEND);
  // Colour blends "over"; destination alpha accumulates so an opaque background stays opaque.
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const bool withOverlay = overlay.drawData && overlay.atlas;
  times_.regionsDrawn = times_.regionsReused = 0;
  times_.overlayRedrawnPx = 0;
  if (!(sameScene && withOverlay && r.target->restoreScene())) {
    gl.ClearColor(scene.background.r / 255.0f, scene.background.g / 255.0f, scene.background.b / 255.0f,
                  scene.background.a / 255.0f);
    gl.ClearDepth(1.0);
    gl.Clear(GL_COLOR_BUFFER_BIT);  // depth is cleared by the surfaces that use it
    for (std::size_t k = 0; k < scene.regions.size(); ++k) r.drawRegion(k, scene, times_);
    r.drawCanvas(scene.underlay, scene);
    for (const SurfaceLayer& m : scene.surfaces) r.drawSurface(m, scene);
    for (const FieldLayer& f : scene.fields) r.drawField(f, scene);
    r.drawCanvas(scene.canvas, scene);
    r.drawText(scene.texts, scene, Impl::whole(scene));
    if (withOverlay) r.target->keepScene();
  }
  CpuSample t1 = t0;
  if (withOverlay) {
    // Finished here only to split the costs: keepScene's copy waits for the scene anyway.
    gl.Finish();
    t1 = meter_.now();
    // Straight "over" for the panel's own colours, as ImGui's backends blend.
    const GLuint atlas = r.overlayAtlas(*overlay.atlas);
    if (overlay.layered)
      times_.overlayRedrawnPx = r.drawLayered(*overlay.drawData, atlas, scene);
    else
      r.renderImGui(overlay.drawData, atlas, scene, Impl::whole(scene));
  }
  gl.Finish();  // the read-back waits for it anyway; here it splits the time
  const CpuSample t2 = meter_.now();
  r.target->readPixels(out);
  const CpuSample t3 = meter_.now();
  auto part = [](const CpuSample& a, const CpuSample& b) {
    return RenderPart{b.wall - a.wall, b.thread - a.thread, b.helpers - a.helpers};
  };
  times_.scene = part(t0, withOverlay ? t1 : t2);
  times_.overlay = withOverlay ? part(t1, t2) : RenderPart{};
  times_.readback = part(t2, t3);
  if (GLenum e = gl.GetError(); e != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(e) + " while rendering");
}

}  // namespace rotorsim
