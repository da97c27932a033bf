// A headless OpenGL context through EGL. Tries, in order: the EGL device
// platform (every device, or only $MUJOCO_EGL_DEVICE_ID when set), Mesa's
// surfaceless platform, the default display. The first that initialises and
// makes a context current wins.
#pragma once

#include <memory>
#include <string>

namespace salsa::sim {

// Which renderer a world uses (goes into report provenance).
struct RendererInfo {
  std::string egl_platform;  // "device:<index>", "surfaceless_mesa" or "default_display"
  std::string egl_device;    // EGL device extensions string (device platform only), else ""
  std::string egl_vendor;    // EGL_VENDOR
  std::string egl_version;   // EGL_VERSION
  std::string gl_vendor;     // GL_VENDOR
  std::string gl_renderer;   // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string gl_version;    // GL_VERSION
};

class EglContext {
 public:
  // Throws EnvironmentError when no platform works, listing every attempt and
  // its EGL error code in hex. Leaves the new context current on this thread.
  EglContext();
  ~EglContext();
  EglContext(EglContext&&) noexcept;
  EglContext& operator=(EglContext&&) noexcept;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes this context current on the calling thread (one context per thread at
  // a time). Throws EnvironmentError on failure.
  void MakeCurrent() const;

  const RendererInfo& info() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace salsa::sim
