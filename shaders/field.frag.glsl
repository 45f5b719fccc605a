#version 330 core
in vec2 vTexCoord;
uniform sampler2D field;     // R32F values
uniform sampler2D colormap;  // 256 x 1 RGBA8 table
uniform float valueMin;      // value at the first table entry
uniform float valueMax;      // value at the last table entry
out vec4 fragColor;
void main() {
  float v = texture(field, vTexCoord).r;
  // Entry k covers [k, k+1)/256 of the range: the same binning as Colormap::index().
  float u = clamp((v - valueMin) / (valueMax - valueMin), 0.0, 1.0);
  float k = min(floor(u * 256.0), 255.0);
  fragColor = vec4(texelFetch(colormap, ivec2(int(k), 0), 0).rgb, 1.0);
}
