// The EGL context: which platform it chose, and the strings it reports.
#include "sim/egl_context.h"
#include "sim/errors.h"

#include <EGL/egl.h>
#include <gtest/gtest.h>

#include <cstdlib>

namespace salsa::sim {
namespace {

// Sets an environment variable for the scope of a test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(EglContext, ReportsPlatformVendorAndRenderer) {
  EglContext ctx;
  const RendererInfo& info = ctx.info();
  EXPECT_TRUE(info.egl_platform.starts_with("device:") || info.egl_platform == "surfaceless_mesa" ||
              info.egl_platform == "default_display")
      << info.egl_platform;
  EXPECT_FALSE(info.egl_vendor.empty());
  EXPECT_FALSE(info.egl_version.empty());
  EXPECT_FALSE(info.gl_vendor.empty());
  EXPECT_FALSE(info.gl_renderer.empty());
  EXPECT_FALSE(info.gl_version.empty());
  ctx.MakeCurrent();
}

TEST(EglContext, HonoursTheDeviceIdAndRefusesAnInvalidOne) {
  {
    ScopedEnv env("MUJOCO_EGL_DEVICE_ID", "0");
    try {
      EglContext ctx;
      // Device 0 exists wherever the device platform exists.
      if (ctx.info().egl_platform.starts_with("device:")) {
        EXPECT_EQ(ctx.info().egl_platform, "device:0");
      }
    } catch (const EnvironmentError& e) {  // a device 0 that cannot render is named, not skipped
      EXPECT_NE(std::string(e.what()).find("MUJOCO_EGL_DEVICE_ID=0"), std::string::npos)
          << e.what();
    }
  }
  // A typo must not quietly fall back to software rendering: an environment error naming it.
  for (const char* bad : {"99", "abc", "-1", "1x"}) {
    ScopedEnv env("MUJOCO_EGL_DEVICE_ID", bad);
    try {
      EglContext ctx;
      ADD_FAILURE() << "MUJOCO_EGL_DEVICE_ID=" << bad << " gave " << ctx.info().egl_platform;
    } catch (const EnvironmentError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("MUJOCO_EGL_DEVICE_ID=") + bad),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(EglContext, SeveralContextsCoexistAndSwitch) {
  EglContext a, b;
  a.MakeCurrent();
  const EGLContext ca = eglGetCurrentContext();
  b.MakeCurrent();
  const EGLContext cb = eglGetCurrentContext();
  EXPECT_NE(ca, EGL_NO_CONTEXT);
  EXPECT_NE(cb, EGL_NO_CONTEXT);
  EXPECT_NE(ca, cb);  // two contexts, not one shared
  a.MakeCurrent();
  EXPECT_EQ(eglGetCurrentContext(), ca);
  EglContext c = std::move(b);  // the context moves with the object
  c.MakeCurrent();
  EXPECT_EQ(eglGetCurrentContext(), cb);
}

}  // namespace
}  // namespace salsa::sim
