// The process's one off-screen OpenGL context (OSMesa, software, no display).
//
// Created on first use and kept for the life of the process: creating a Mesa
// context costs tens of milliseconds, so every camera reuses it. OpenGL
// contexts are bound to a thread: render from the thread that first used it.
#pragma once

namespace sim {

class OffscreenGlContext {
 public:
  // The context, created and made current on first call. Throws
  // std::runtime_error if OSMesa cannot create or bind a context.
  static OffscreenGlContext& instance();

  // Makes the context current on the calling thread (cheap when it already is).
  void make_current();

  OffscreenGlContext(const OffscreenGlContext&) = delete;
  OffscreenGlContext& operator=(const OffscreenGlContext&) = delete;

 private:
  OffscreenGlContext();
  ~OffscreenGlContext();

  void* context_ = nullptr;  // OSMesaContext
  void* buffer_ = nullptr;   // default framebuffer (unused by MuJoCo's off-screen FBO)
};

}  // namespace sim
