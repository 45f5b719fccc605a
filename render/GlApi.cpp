#include "render/GlApi.h"

#include <stdexcept>
#include <string>

namespace rotorsim {

void loadGlApi(GlApi& gl, GlProcLoader loader) {
#define ROTORSIM_GL_LOAD(type, name)                                                      \
  gl.name = reinterpret_cast<type>(loader("gl" #name));                                   \
  if (!gl.name) throw std::runtime_error("OpenGL function gl" #name " is not available");
  ROTORSIM_GL_FUNCTIONS(ROTORSIM_GL_LOAD)
#undef ROTORSIM_GL_LOAD
}

}  // namespace rotorsim
