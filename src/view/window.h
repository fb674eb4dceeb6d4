// The viewer's window: GLFW 3.3 on X11, showing frames drawn elsewhere (the off-screen
// renderer's RGB images), and the user's keys and mouse as plain values.
//
// Why frames and not a second renderer on the window's own GL context: the scene, the
// overlays and the camera presets live in sim::Renderer, which the videos use; showing its
// frames keeps one definition of what a run looks like, and a screenshot of the window is the
// frame a video of the same moment would hold.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

struct GLFWwindow;

namespace mm::view {

/// No display to open a window on (DISPLAY unset, or the X server refused): the CLI exits 2.
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws NoDisplayError, naming DISPLAY and the alternatives, unless DISPLAY (or
/// WAYLAND_DISPLAY) is set. Cheap: call it before anything is written.
void CheckDisplay();

enum class Key {
  kPause, kStep, kReset, kReload, kFaster, kSlower, kScreenshot, kQuit, kCameraReset, kHelp,
  kPlots,
  kBack,         ///< left arrow: a replay's tick back
  kSeekBack,     ///< '[': a replay's second back
  kSeekForward,  ///< ']': a replay's second forward
  kHome,         ///< Home: a replay's start
  kLayer,  ///< kLayer + i toggles overlay i (layers.h); the kNumLayers values from here
};
/// The key that toggles `layer`.
inline Key LayerKey(int layer) { return static_cast<Key>(static_cast<int>(Key::kLayer) + layer); }

struct MouseDrag {
  double orbit_dx = 0.0, orbit_dy = 0.0;  ///< pixels moved with the left button held
  double pan_dx = 0.0, pan_dy = 0.0;      ///< pixels moved with the right button held
  double zoom = 0.0;  ///< scroll steps (+: closer)
  double move_dx = 0.0, move_dy = 0.0;  ///< shift + left button: the EE target moves
  double turn_dx = 0.0, turn_dy = 0.0;  ///< ctrl + left button: the EE target turns
  bool clicked = false;  ///< the left button went down (at click_x, click_y from the top left)
  double click_x = 0.0, click_y = 0.0;
  bool camera() const { return orbit_dx != 0 || orbit_dy != 0 || pan_dx != 0 || pan_dy != 0 || zoom != 0; }
  bool target() const { return move_dx != 0 || move_dy != 0 || turn_dx != 0 || turn_dy != 0; }
  bool any() const { return camera() || target(); }
};

class Window {
 public:
  /// Opens a window of width x height pixels titled `title` (not resizable: its size is the
  /// renderer's). Throws NoDisplayError if GLFW cannot reach a display.
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// Draws an RGB image (rows top-down, the window's size) and shows it. `shown` (optional)
  /// gets what the window then shows, read back from its framebuffer, RGB rows top-down.
  void Present(const std::uint8_t* rgb, std::vector<std::uint8_t>* shown = nullptr);
  /// The framebuffer's size in pixels.
  void Size(int* width, int* height) const;

  /// Handles pending events, waiting up to timeout_s for one (0: do not wait). A waiting
  /// window sleeps in the X connection, so a paused view uses no CPU to speak of.
  void Poll(double timeout_s);
  bool should_close() const;
  /// The keys pressed and the mouse moves since the last call.
  std::vector<Key> TakeKeys();
  MouseDrag TakeMouse();

 private:
  void MakeCurrent();
  void ReadBack(std::vector<std::uint8_t>* rgb);
  static void OnKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void OnChar(GLFWwindow* w, unsigned int codepoint);
  static void OnCursor(GLFWwindow* w, double x, double y);
  static void OnScroll(GLFWwindow* w, double dx, double dy);
  static void OnButton(GLFWwindow* w, int button, int action, int mods);

  GLFWwindow* window_ = nullptr;
  int width_, height_;
  std::vector<Key> keys_;
  MouseDrag mouse_;
  double last_x_ = 0.0, last_y_ = 0.0;
  bool have_cursor_ = false;
};

}  // namespace mm::view
