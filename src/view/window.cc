#include "view/window.h"

#include "view/layers.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>

namespace mm::view {
namespace {

// The few GL 1.x calls the window needs, looked up through GLFW for its own context. The
// binary also links libOSMesa, which exports functions of the same names for its context.
using GLenum = unsigned int;
using GLint = int;
using GLsizei = int;
constexpr GLenum kRgb = 0x1907, kUnsignedByte = 0x1401, kUnpackAlignment = 0x0CF5,
                 kPackAlignment = 0x0D05, kBack = 0x0405;
struct Gl {
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;
  void (*PixelStorei)(GLenum, GLint) = nullptr;
  void (*WindowPos2i)(GLint, GLint) = nullptr;
  void (*PixelZoom)(float, float) = nullptr;
  void (*DrawPixels)(GLsizei, GLsizei, GLenum, GLenum, const void*) = nullptr;
  void (*ReadBuffer)(GLenum) = nullptr;
  void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;
  void (*Finish)() = nullptr;
};
Gl gl;

template <typename F>
void Load(F* f, const char* name) {
  *f = reinterpret_cast<F>(glfwGetProcAddress(name));
  if (*f == nullptr) throw NoDisplayError(std::string("view: OpenGL function ") + name + " not available");
}

std::string GlfwError() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text != nullptr ? text : "unknown GLFW error";
}

const char* kNoDisplayHelp =
    "; the viewer needs a display. Without one, record the run instead (mmsim run FILE --video "
    "OUT.mp4) or give it a virtual display (xvfb-run -a mmsim view FILE)";

// Mesa's GLX loads a DRI driver (swrast_dri.so: llvmpipe on a virtual X server) for the
// window's context and unloads it in glfwTerminate. Two 56-byte blocks the driver's statics
// still point to then look leaked to LeakSanitizer, from frames it cannot name since the library
// is gone (with the driver kept loaded by LD_PRELOAD, nothing is reported). Pinning the loaded
// drivers (RTLD_NODELETE) keeps them mapped until the process ends, as they are at any exit.
int PinDriDriver(dl_phdr_info* info, std::size_t, void*) {
  const char* name = info->dlpi_name;
  if (name != nullptr && std::strstr(name, "_dri.so") != nullptr) {
    dlopen(name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);  // a reference never released
  }
  return 0;
}

}  // namespace

void CheckDisplay() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x11 == nullptr || *x11 == '\0') && (wayland == nullptr || *wayland == '\0')) {
    throw NoDisplayError(std::string("view: no display: DISPLAY is not set") + kNoDisplayHelp);
  }
}

Window::Window(int width, int height, const std::string& title) : width_(width), height_(height) {
  CheckDisplay();
  if (glfwInit() != GLFW_TRUE) {
    const char* display = std::getenv("DISPLAY");
    throw NoDisplayError(std::string("view: cannot open the display DISPLAY=") +
                         (display != nullptr ? display : "") + " (" + GlfwError() + ")" +
                         kNoDisplayHelp);
  }
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string error = GlfwError();
    glfwTerminate();
    throw NoDisplayError("view: cannot open a " + std::to_string(width) + "x" +
                         std::to_string(height) + " OpenGL window (" + error + ")" + kNoDisplayHelp);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);  // the display's rate where there is one (a virtual X server has none)
  dl_iterate_phdr(&PinDriDriver, nullptr);
  Load(&gl.Viewport, "glViewport");
  Load(&gl.PixelStorei, "glPixelStorei");
  Load(&gl.WindowPos2i, "glWindowPos2i");
  Load(&gl.PixelZoom, "glPixelZoom");
  Load(&gl.DrawPixels, "glDrawPixels");
  Load(&gl.ReadBuffer, "glReadBuffer");
  Load(&gl.ReadPixels, "glReadPixels");
  Load(&gl.Finish, "glFinish");
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, &Window::OnKey);
  glfwSetCharCallback(window_, &Window::OnChar);
  glfwSetCursorPosCallback(window_, &Window::OnCursor);
  glfwSetScrollCallback(window_, &Window::OnScroll);
  glfwSetMouseButtonCallback(window_, &Window::OnButton);
  keys_.reserve(64);
}

Window::~Window() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

void Window::Size(int* width, int* height) const { glfwGetFramebufferSize(window_, width, height); }

// The renderer makes its OSMesa context current behind GLFW's back, and GLFW skips making
// current a context it believes is current already: release it first, then bind it again.
void Window::MakeCurrent() {
  glfwMakeContextCurrent(nullptr);
  glfwMakeContextCurrent(window_);
}

void Window::Present(const std::uint8_t* rgb, std::vector<std::uint8_t>* shown) {
  MakeCurrent();
  gl.Viewport(0, 0, width_, height_);
  gl.PixelStorei(kUnpackAlignment, 1);
  // Rows arrive top-down; GL draws bottom-up from the raster position: start at the top row
  // and draw downwards.
  gl.WindowPos2i(0, height_);
  gl.PixelZoom(1.0f, -1.0f);
  gl.DrawPixels(width_, height_, kRgb, kUnsignedByte, rgb);
  // Read the back buffer before the swap: a software X server's front buffer is the X
  // window itself, which glReadPixels returns as black.
  if (shown != nullptr) ReadBack(shown);
  glfwSwapBuffers(window_);
}

void Window::ReadBack(std::vector<std::uint8_t>* rgb) {
  int w = 0, h = 0;
  Size(&w, &h);
  const std::size_t row = static_cast<std::size_t>(w) * 3;
  std::vector<std::uint8_t> bottom_up(row * h);
  gl.Finish();
  gl.PixelStorei(kPackAlignment, 1);
  gl.ReadBuffer(kBack);
  gl.ReadPixels(0, 0, w, h, kRgb, kUnsignedByte, bottom_up.data());
  rgb->resize(bottom_up.size());
  for (int y = 0; y < h; ++y) {
    std::memcpy(rgb->data() + y * row, bottom_up.data() + (h - 1 - y) * row, row);
  }
}

void Window::Poll(double timeout_s) {
  if (timeout_s > 0.0) {
    glfwWaitEventsTimeout(timeout_s);
  } else {
    glfwPollEvents();
  }
}

bool Window::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

std::vector<Key> Window::TakeKeys() {
  std::vector<Key> keys;
  keys.swap(keys_);
  keys_.reserve(64);
  return keys;
}

MouseDrag Window::TakeMouse() {
  const MouseDrag m = mouse_;
  mouse_ = MouseDrag();
  return m;
}

void Window::OnKey(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  switch (key) {
    case GLFW_KEY_SPACE: self->keys_.push_back(Key::kPause); break;
    case GLFW_KEY_RIGHT: self->keys_.push_back(Key::kStep); break;
    case GLFW_KEY_LEFT: self->keys_.push_back(Key::kBack); break;
    case GLFW_KEY_HOME: self->keys_.push_back(Key::kHome); break;
    case GLFW_KEY_BACKSPACE: self->keys_.push_back(Key::kReset); break;
    case GLFW_KEY_F5: self->keys_.push_back(Key::kReload); break;
    case GLFW_KEY_F1: self->keys_.push_back(Key::kHelp); break;
    case GLFW_KEY_KP_ADD: self->keys_.push_back(Key::kFaster); break;
    case GLFW_KEY_KP_SUBTRACT: self->keys_.push_back(Key::kSlower); break;
    case GLFW_KEY_P:
    case GLFW_KEY_F12: self->keys_.push_back(Key::kScreenshot); break;
    case GLFW_KEY_C: self->keys_.push_back(Key::kCameraReset); break;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: self->keys_.push_back(Key::kQuit); break;
    default: break;
  }
}

// '+' and '-' as typed (any keyboard layout); the keypad's are keys above.
void Window::OnChar(GLFWwindow* w, unsigned int codepoint) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  if (codepoint == '+' || codepoint == '=') self->keys_.push_back(Key::kFaster);
  if (codepoint == '-') self->keys_.push_back(Key::kSlower);
  if (codepoint == 'g') self->keys_.push_back(Key::kPlots);
  if (codepoint == '[') self->keys_.push_back(Key::kSeekBack);
  if (codepoint == ']') self->keys_.push_back(Key::kSeekForward);
  Layer layer = Layer::kPaths;
  if (LayerOnKey(codepoint, &layer)) self->keys_.push_back(LayerKey(static_cast<int>(layer)));
}

void Window::OnCursor(GLFWwindow* w, double x, double y) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  if (self->have_cursor_) {
    const double dx = x - self->last_x_, dy = y - self->last_y_;
    const auto held = [w](int key) { return glfwGetKey(w, key) == GLFW_PRESS; };
    const bool shift = held(GLFW_KEY_LEFT_SHIFT) || held(GLFW_KEY_RIGHT_SHIFT);
    const bool ctrl = held(GLFW_KEY_LEFT_CONTROL) || held(GLFW_KEY_RIGHT_CONTROL);
    if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && ctrl) {
      self->mouse_.turn_dx += dx;
      self->mouse_.turn_dy += dy;
    } else if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && shift) {
      self->mouse_.move_dx += dx;
      self->mouse_.move_dy += dy;
    } else if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
      self->mouse_.orbit_dx += dx;
      self->mouse_.orbit_dy += dy;
    } else if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
               glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS) {
      self->mouse_.pan_dx += dx;
      self->mouse_.pan_dy += dy;
    }
  }
  self->last_x_ = x;
  self->last_y_ = y;
  self->have_cursor_ = true;
}

void Window::OnButton(GLFWwindow* w, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  self->mouse_.clicked = true;
  glfwGetCursorPos(w, &self->mouse_.click_x, &self->mouse_.click_y);
}
void Window::OnScroll(GLFWwindow* w, double, double dy) {
  static_cast<Window*>(glfwGetWindowUserPointer(w))->mouse_.zoom += dy;
}

}  // namespace mm::view
