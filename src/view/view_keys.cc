#include "view/view_keys.h"

namespace mm::view {

bool HandleViewKey(Key key, const ViewKeyState& s) {
  switch (key) {
    case Key::kFaster: s.speed->Faster(); return true;
    case Key::kSlower: s.speed->Slower(); return true;
    case Key::kCameraReset: s.mouse->Reset(); return true;
    case Key::kHelp: *s.help = !*s.help; return true;
    case Key::kQuit: *s.quit = true; return true;
    case Key::kPlots: *s.plots = !*s.plots; return true;
    default: {
      const int layer = static_cast<int>(key) - static_cast<int>(Key::kLayer);
      if (layer < 0 || layer >= kNumLayers) return false;
      s.layers->Toggle(static_cast<Layer>(layer));
      return true;
    }
  }
}

}  // namespace mm::view
