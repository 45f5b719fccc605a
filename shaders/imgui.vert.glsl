#version 330 core
// Dear ImGui's vertices (ImDrawVert: pos, uv, col) in pixel coordinates.
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 texCoord;
layout(location = 2) in vec4 color;
uniform vec2 viewportSize;
out vec2 vTexCoord;
out vec4 vColor;
void main() {
  vec2 ndc = vec2(position.x / viewportSize.x * 2.0 - 1.0, 1.0 - position.y / viewportSize.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
  vTexCoord = texCoord;
  vColor = color;
}
