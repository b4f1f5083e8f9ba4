#include "render/offscreen.hpp"

#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <vtkCallbackCommand.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

// Debian's VTK links a GLX build of GLEW, which fetches every GL entry point through
// glXGetProcAddressARB and asks GLX for the display and version. Answering these from OSMesa
// lets GLEW initialise with no X server (Debian 12's VTK 9.1 is built for X; docs/report.md). They
// must have C linkage and be exported from the program so that the dynamic linker binds GLEW's
// calls to them. GLEW also looks the GLX functions themselves up by name (its GLX 1.2 check), so
// the lookup answers those with the stubs below and everything else from OSMesa.
extern "C" {
using RiprapGlProc = void (*)();
__attribute__((visibility("default"))) void* glXGetCurrentDisplay();
__attribute__((visibility("default"))) int glXQueryVersion(void*, int* major, int* minor);
__attribute__((visibility("default"))) const char* glXGetClientString(void*, int);
__attribute__((visibility("default"))) RiprapGlProc glXGetProcAddressARB(const unsigned char* n) {
  const char* name = reinterpret_cast<const char*>(n);
  if (std::strcmp(name, "glXGetCurrentDisplay") == 0) {
    return reinterpret_cast<RiprapGlProc>(&glXGetCurrentDisplay);
  }
  if (std::strcmp(name, "glXQueryVersion") == 0) {
    return reinterpret_cast<RiprapGlProc>(&glXQueryVersion);
  }
  if (std::strcmp(name, "glXGetClientString") == 0) {
    return reinterpret_cast<RiprapGlProc>(&glXGetClientString);
  }
  return reinterpret_cast<RiprapGlProc>(OSMesaGetProcAddress(name));
}
__attribute__((visibility("default"))) RiprapGlProc glXGetProcAddress(const unsigned char* n) {
  return glXGetProcAddressARB(n);
}
__attribute__((visibility("default"))) void* glXGetCurrentDisplay() {
  static char dummy_display[64];  // never dereferenced: GLEW only tests it against null
  return dummy_display;
}
__attribute__((visibility("default"))) int glXQueryVersion(void*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}
__attribute__((visibility("default"))) const char* glXGetClientString(void*, int) {
  return "";
}
}

namespace riprap::render {

struct Canvas::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkSmartPointer<vtkContextView> view;
  vtkNew<vtkCallbackCommand> make_current, is_current, supports, is_direct;
  int w = 0, h = 0;

  void bind() const {
    if (!OSMesaMakeCurrent(ctx, const_cast<unsigned char*>(buffer.data()), GL_UNSIGNED_BYTE, w,
                           h)) {
      throw std::runtime_error("OSMesa: cannot make the rendering context current");
    }
  }
};

namespace {

void on_make_current(vtkObject*, unsigned long, void* client, void*) {
  static_cast<const Canvas::Impl*>(client)->bind();
}
void on_is_current(vtkObject*, unsigned long, void* client, void* call) {
  *static_cast<bool*>(call) = OSMesaGetCurrentContext() == static_cast<Canvas::Impl*>(client)->ctx;
}
void on_true(vtkObject*, unsigned long, void*, void* call) {
  *static_cast<int*>(call) = 1;
}

}  // namespace

Canvas::Canvas(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw std::runtime_error("Canvas: image size " + std::to_string(width) + " x " +
                             std::to_string(height) + " outside 16..8192 pixels");
  }
  Impl& m = *impl_;
  m.w = width;
  m.h = height;
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         2,
                         0};
  m.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!m.ctx) throw std::runtime_error("OSMesa: cannot create a core-profile 3.2 context");
  m.buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  m.bind();

  m.window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  m.window->SetSize(width, height);
  m.window->SetOwnContext(false);
  m.window->SetMultiSamples(0);
  m.window->SetReadyForRendering(true);
  m.window->SetMapped(1);
  m.window->SetIsDirect(1);
  m.window->SetSupportsOpenGL(1);
  m.make_current->SetCallback(on_make_current);
  m.make_current->SetClientData(&m);
  m.is_current->SetCallback(on_is_current);
  m.is_current->SetClientData(&m);
  m.supports->SetCallback(on_true);
  m.is_direct->SetCallback(on_true);
  m.window->AddObserver(vtkCommand::WindowMakeCurrentEvent, m.make_current);
  m.window->AddObserver(vtkCommand::WindowIsCurrentEvent, m.is_current);
  m.window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, m.supports);
  m.window->AddObserver(vtkCommand::WindowIsDirectEvent, m.is_direct);
}

Canvas::~Canvas() {
  Impl& m = *impl_;
  m.view = nullptr;
  if (m.window) {
    m.window->Finalize();
    m.window = nullptr;
  }
  if (m.ctx) OSMesaDestroyContext(m.ctx);
}

vtkGenericOpenGLRenderWindow* Canvas::window() {
  return impl_->window;
}

vtkContextView* Canvas::context_view() {
  Impl& m = *impl_;
  if (!m.view) {
    m.view = vtkSmartPointer<vtkContextView>::New();
    m.view->SetRenderWindow(m.window);
    m.view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  }
  return m.view;
}

void Canvas::write_png(const std::filesystem::path& file) {
  Impl& m = *impl_;
  m.bind();
  m.window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(m.window);
  grab->ReadFrontBufferOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  const std::filesystem::path tmp = file.string() + ".tmp";
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(tmp.c_str());
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  if (png->GetErrorCode() != 0) throw std::runtime_error("cannot write " + tmp.string());
  std::filesystem::rename(tmp, file);
}

}  // namespace riprap::render
