#pragma once
// Off-screen rendering with no X server: an OSMesa context that VTK draws into through
// vtkGenericOpenGLRenderWindow (docs/report.md, "Figures").
// One Canvas per image; images are byte-identical run to run, which the snapshot tests use.
#include <filesystem>
#include <memory>

#include <vtkSmartPointer.h>

class vtkContextView;
class vtkGenericOpenGLRenderWindow;

namespace riprap::render {

class Canvas {
 public:
  /// Creates an OSMesa core-profile 3.2 context of width x height pixels and a VTK window that
  /// draws into it. Throws std::runtime_error when OSMesa cannot create the context.
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  vtkGenericOpenGLRenderWindow* window();
  /// A 2-D context view (charts) drawing into this canvas, created on first use.
  vtkContextView* context_view();
  /// Renders and writes the image as PNG (atomically: NAME.tmp, then renamed).
  void write_png(const std::filesystem::path& file);

  struct Impl;  // the OSMesa context and the VTK window (offscreen.cpp)

 private:
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace riprap::render
