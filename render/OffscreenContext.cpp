// Backend choice and the context queries common to both backends.
#include "render/OffscreenContext.h"

#include <stdexcept>

namespace rotorsim {

std::string OffscreenContext::version() const {
  return reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
}
std::string OffscreenContext::renderer() const {
  return reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
}

std::unique_ptr<OffscreenContext> createOffscreenContext(ContextBackend backend) {
  if (backend == ContextBackend::OSMesa) return createOsmesaContext();
  if (backend == ContextBackend::EGL) return createEglContext();
  try {
    return createOsmesaContext();
  } catch (const std::exception& osmesaError) {
    try {
      return createEglContext();
    } catch (const std::exception& eglError) {
      throw std::runtime_error(std::string("no off-screen OpenGL context: ") + osmesaError.what() +
                               "; " + eglError.what());
    }
  }
}

}  // namespace rotorsim
