#pragma once
// The GLSL sources of shaders/*.glsl, compiled into the binary (render/EmbedShaders.cmake).
#include <string>
#include <string_view>

namespace rotorsim {

struct EmbeddedShader {
  const char* name;    // file name, e.g. "plot.vert.glsl"
  const char* source;  // the file's text
};

extern const EmbeddedShader kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;

// The source of shaders/<name>; throws std::runtime_error naming the file if it is absent.
std::string_view embeddedShaderSource(std::string_view name);

}  // namespace rotorsim
