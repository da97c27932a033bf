#include "sim/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "sim/errors.h"

namespace salsa::sim {
namespace {

constexpr unsigned kGlVendor = 0x1F00, kGlRenderer = 0x1F01, kGlVersion = 0x1F02;
using GetStringFn = const unsigned char* (*)(unsigned);

std::string Hex(EGLint code) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(code));
  return buf;
}

std::string Str(const char* s) {
  return s ? s : "";
}

}  // namespace

struct EglContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  RendererInfo info;

  ~Impl() {
    if (context != EGL_NO_CONTEXT) {
      if (eglGetCurrentContext() == context) {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      }
      eglDestroyContext(display, context);
    }
    // The display is not terminated: EGL displays are shared per device within
    // the process, and terminating one would break other worlds' contexts.
  }

  // Initialises `dpy` and makes a context current on it; on failure returns
  // the failing step and its EGL error code.
  std::optional<std::string> TryDisplay(EGLDisplay dpy) {
    if (dpy == EGL_NO_DISPLAY) return "no display (" + Hex(eglGetError()) + ")";
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor))
      return "eglInitialize failed (" + Hex(eglGetError()) + ")";
    const EGLint config_attribs[] = {EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_ALPHA_SIZE,
                                     8,
                                     EGL_DEPTH_SIZE,
                                     24,
                                     EGL_STENCIL_SIZE,
                                     8,
                                     EGL_COLOR_BUFFER_TYPE,
                                     EGL_RGB_BUFFER,
                                     EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, config_attribs, &config, 1, &n) || n < 1) {
      return "eglChooseConfig found no RGBA8/depth24/stencil8 OpenGL config (" +
             Hex(eglGetError()) + ")";
    }
    if (!eglBindAPI(EGL_OPENGL_API))
      return "eglBindAPI(EGL_OPENGL_API) failed (" + Hex(eglGetError()) + ")";
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
    if (ctx == EGL_NO_CONTEXT) return "eglCreateContext failed (" + Hex(eglGetError()) + ")";
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
      const EGLint err = eglGetError();
      eglDestroyContext(dpy, ctx);
      return "eglMakeCurrent failed (" + Hex(err) + ")";
    }
    display = dpy;
    context = ctx;
    info.egl_vendor = Str(eglQueryString(dpy, EGL_VENDOR));
    info.egl_version = Str(eglQueryString(dpy, EGL_VERSION));
    if (auto get = reinterpret_cast<GetStringFn>(eglGetProcAddress("glGetString"))) {
      info.gl_vendor = Str(reinterpret_cast<const char*>(get(kGlVendor)));
      info.gl_renderer = Str(reinterpret_cast<const char*>(get(kGlRenderer)));
      info.gl_version = Str(reinterpret_cast<const char*>(get(kGlVersion)));
    }
    return std::nullopt;
  }
};

EglContext::EglContext() : impl_(std::make_unique<Impl>()) {
  std::vector<std::string> attempts;
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  auto platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));

  // 1. The device platform.
  if (query_devices && platform_display) {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query_devices(16, devices, &count)) {
      attempts.push_back("device platform: eglQueryDevicesEXT failed (" + Hex(eglGetError()) + ")");
      count = 0;
    }
    int first = 0, last = count;  // [first, last)
    if (const char* env = std::getenv("MUJOCO_EGL_DEVICE_ID"); env && *env) {
      char* end = nullptr;
      const long id = std::strtol(env, &end, 10);
      if (*end != '\0' || id < 0 || id >= count) {
        // A typo must not quietly give software rendering on a GPU machine.
        throw EnvironmentError("MUJOCO_EGL_DEVICE_ID=" + std::string(env) +
                               " is not an EGL device index" +
                               (count > 0 ? " in [0, " + std::to_string(count - 1) + "]"
                                          : std::string(" (this machine has no EGL devices)")) +
                               "; unset it to let salsa choose the display");
      } else {
        first = static_cast<int>(id);
        last = first + 1;
      }
    }
    if (count == 0) attempts.push_back("device platform: no EGL devices");
    for (int i = first; i < last; ++i) {
      EGLDisplay dpy = platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      if (auto err = impl_->TryDisplay(dpy)) {
        if (last - first == 1 && std::getenv("MUJOCO_EGL_DEVICE_ID")) {
          throw EnvironmentError("MUJOCO_EGL_DEVICE_ID=" + std::to_string(i) +
                                 ": the device cannot render: " + *err +
                                 "; unset it to let salsa choose the display");
        }
        attempts.push_back("device " + std::to_string(i) + ": " + *err);
        continue;
      }
      impl_->info.egl_platform = "device:" + std::to_string(i);
      if (query_device_string)
        impl_->info.egl_device = Str(query_device_string(devices[i], EGL_EXTENSIONS));
      return;
    }
  } else {
    if (const char* env = std::getenv("MUJOCO_EGL_DEVICE_ID"); env && *env) {
      throw EnvironmentError("MUJOCO_EGL_DEVICE_ID=" + std::string(env) +
                             " names an EGL device, but this EGL has no device platform "
                             "(EGL_EXT_device_enumeration); unset it");
    }
    attempts.push_back(
        "device platform: EGL_EXT_device_enumeration/EGL_EXT_platform_base unavailable");
  }

  // 2. Mesa's surfaceless platform.
  if (platform_display) {
    EGLDisplay dpy = platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (auto err = impl_->TryDisplay(dpy)) {
      attempts.push_back("surfaceless_mesa: " + *err);
    } else {
      impl_->info.egl_platform = "surfaceless_mesa";
      return;
    }
  }

  // 3. The default display.
  if (auto err = impl_->TryDisplay(eglGetDisplay(EGL_DEFAULT_DISPLAY))) {
    attempts.push_back("default_display: " + *err);
  } else {
    impl_->info.egl_platform = "default_display";
    return;
  }

  std::string msg = "no EGL display could render off-screen; tried:";
  for (const auto& a : attempts) msg += "\n  " + a;
  throw EnvironmentError(msg);
}

EglContext::~EglContext() = default;
EglContext::EglContext(EglContext&&) noexcept = default;
EglContext& EglContext::operator=(EglContext&&) noexcept = default;

void EglContext::MakeCurrent() const {
  if (eglGetCurrentContext() == impl_->context) return;
  if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context)) {
    throw EnvironmentError("eglMakeCurrent failed (" + Hex(eglGetError()) + ")");
  }
}

const RendererInfo& EglContext::info() const {
  return impl_->info;
}

}  // namespace salsa::sim
