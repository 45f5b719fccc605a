#version 330 core
in vec2 vTexCoord;
in vec4 vColor;
uniform sampler2D fontAtlas;  // RGBA8; glyph coverage in alpha, white in rgb
out vec4 fragColor;
void main() { fragColor = vColor * texture(fontAtlas, vTexCoord); }
