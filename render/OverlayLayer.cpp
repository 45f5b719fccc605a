#include "render/OverlayLayer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rotorsim {

namespace {

bool empty(const PixelRect& r) { return !(r.x1 > r.x0 && r.y1 > r.y0); }

PixelRect unite(const PixelRect& a, const PixelRect& b) {
  if (empty(a)) return b;
  if (empty(b)) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

// The pixels a triangle can touch (a pixel is drawn when its centre is inside), within its
// command's clip rectangle, on whole pixels with one to spare.
PixelRect triangleBox(const ImDrawVert& a, const ImDrawVert& b, const ImDrawVert& c, const ImVec4& clip) {
  const float x0 = std::max(std::floor(std::min({a.pos.x, b.pos.x, c.pos.x})) - 1, std::floor(clip.x));
  const float y0 = std::max(std::floor(std::min({a.pos.y, b.pos.y, c.pos.y})) - 1, std::floor(clip.y));
  const float x1 = std::min(std::ceil(std::max({a.pos.x, b.pos.x, c.pos.x})) + 1, std::ceil(clip.z));
  const float y1 = std::min(std::ceil(std::max({a.pos.y, b.pos.y, c.pos.y})) + 1, std::ceil(clip.w));
  return {x0, y0, x1, y1};
}

bool touch(const PixelRect& a, const PixelRect& b) {
  return a.x0 <= b.x1 + 1 && b.x0 <= a.x1 + 1 && a.y0 <= b.y1 + 1 && b.y0 <= a.y1 + 1;
}

// Adds a box to disjoint rectangles, merging it with every one it touches: the glyphs of a
// changed text become one rectangle per line, and two lines far apart stay two.
void addBox(std::vector<PixelRect>& rects, PixelRect box) {
  for (std::size_t k = 0; k < rects.size();) {
    if (touch(rects[k], box)) {
      box = unite(box, rects[k]);
      rects[k] = rects.back();
      rects.pop_back();
      k = 0;  // the grown box may touch one seen before
    } else {
      ++k;
    }
  }
  rects.push_back(box);
}

bool sameVertex(const ImDrawVert& a, const ImDrawVert& b) {
  return a.pos.x == b.pos.x && a.pos.y == b.pos.y && a.uv.x == b.uv.x && a.uv.y == b.uv.y && a.col == b.col;
}

}  // namespace

OverlayLayer::OverlayLayer(const GlApi& gl, int width, int height) : gl_(gl), width_(width), height_(height) {
  gl_.GenTextures(1, &texture_);
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // Laid over the frame pixel for pixel.
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.GenFramebuffers(1, &fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("overlay layer framebuffer incomplete");
}

OverlayLayer::~OverlayLayer() {
  gl_.DeleteFramebuffers(1, &fbo_);
  gl_.DeleteTextures(1, &texture_);
}

const std::vector<PixelRect>& OverlayLayer::update(const ImDrawData& data) {
  const PixelRect all{0, 0, float(width_), float(height_)};
  bool same = kept_ && int(lists_.size()) == data.CmdListsCount;
  for (int n = 0; same && n < data.CmdListsCount; ++n) {
    const ImDrawList& l = *data.CmdLists[n];
    const List& k = lists_[std::size_t(n)];
    same = std::size_t(l.VtxBuffer.Size) == k.vertices.size() && std::size_t(l.IdxBuffer.Size) == k.indices.size() &&
           std::size_t(l.CmdBuffer.Size) == k.commands.size();
    for (int c = 0; same && c < l.CmdBuffer.Size; ++c) {
      const ImDrawCmd& a = l.CmdBuffer[c];
      const Command& b = k.commands[std::size_t(c)];
      same = a.ClipRect.x == b.clip.x && a.ClipRect.y == b.clip.y && a.ClipRect.z == b.clip.z &&
             a.ClipRect.w == b.clip.w && a.ElemCount == b.elements && a.IdxOffset == b.indexOffset &&
             a.VtxOffset == b.vertexOffset && (a.UserCallback != nullptr) == b.callback;
    }
  }
  // Triangle by triangle where the structure is the same: a pixel none of the changed
  // triangles (old or new) touches is covered by the same triangles in the same order.
  dirty_.clear();
  PixelRect bounds{};
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& l = *data.CmdLists[n];
    for (int c = 0; c < l.CmdBuffer.Size; ++c) {
      const ImDrawCmd& cmd = l.CmdBuffer[c];
      if (cmd.UserCallback) continue;
      const Command* old = same ? &lists_[std::size_t(n)].commands[std::size_t(c)] : nullptr;
      for (unsigned e = 0; e + 2 < cmd.ElemCount; e += 3) {
        const unsigned i = cmd.IdxOffset + e;
        const ImDrawVert* v[3];
        for (int j = 0; j < 3; ++j) v[j] = &l.VtxBuffer[int(cmd.VtxOffset + l.IdxBuffer[int(i) + j])];
        const PixelRect box = triangleBox(*v[0], *v[1], *v[2], cmd.ClipRect);
        bounds = unite(bounds, box);
        if (!old) continue;
        const List& k = lists_[std::size_t(n)];
        const ImDrawVert* w[3];
        for (int j = 0; j < 3; ++j) w[j] = &k.vertices[old->vertexOffset + k.indices[i + j]];
        if (!sameVertex(*v[0], *w[0]) || !sameVertex(*v[1], *w[1]) || !sameVertex(*v[2], *w[2]))
          addBox(dirty_, unite(box, triangleBox(*w[0], *w[1], *w[2], old->clip)));
      }
    }
  }
  if (!same) dirty_.assign(1, all);
  // The copy for the next call (vectors keep their capacity).
  lists_.resize(std::size_t(data.CmdListsCount));
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& l = *data.CmdLists[n];
    List& k = lists_[std::size_t(n)];
    k.vertices.assign(l.VtxBuffer.Data, l.VtxBuffer.Data + l.VtxBuffer.Size);
    k.indices.assign(l.IdxBuffer.Data, l.IdxBuffer.Data + l.IdxBuffer.Size);
    k.commands.resize(std::size_t(l.CmdBuffer.Size));
    for (int c = 0; c < l.CmdBuffer.Size; ++c) {
      const ImDrawCmd& a = l.CmdBuffer[c];
      k.commands[std::size_t(c)] = {a.ClipRect, a.ElemCount, a.IdxOffset, a.VtxOffset, a.UserCallback != nullptr};
    }
  }
  kept_ = true;
  bounds_ = {std::max(bounds.x0, 0.0f), std::max(bounds.y0, 0.0f), std::min(bounds.x1, all.x1), std::min(bounds.y1, all.y1)};
  // Within the layer; beyond 16 rectangles one around them all (each is a pass of its own).
  if (dirty_.size() > 16) {
    PixelRect u{};
    for (const PixelRect& r : dirty_) u = unite(u, r);
    dirty_.assign(1, u);
  }
  for (PixelRect& r : dirty_)
    r = {std::max(r.x0, 0.0f), std::max(r.y0, 0.0f), std::min(r.x1, all.x1), std::min(r.y1, all.y1)};
  dirty_.erase(std::remove_if(dirty_.begin(), dirty_.end(), [](const PixelRect& r) { return empty(r); }), dirty_.end());
  return dirty_;
}

}  // namespace rotorsim
