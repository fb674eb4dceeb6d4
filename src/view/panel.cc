#include "view/panel.h"

#include <bitset>
#include <cstdio>

#include "mm/control/input_fault.h"
#include "mm/control/qp.h"

namespace mm::view {
namespace {

std::string Printf(const char* format, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

std::string WatchdogText(unsigned faults) {
  if (faults == 0) return "ok";
  std::string out;
  for (int bit = 0; bit < control::kNumInputFaults; ++bit) {
    if ((faults >> bit) & 1u) out += (out.empty() ? "" : " ") + std::string(control::InputFaultName(bit));
  }
  return out;
}

}  // namespace

void FillPanel(const PanelStatus& status, const TickState& state, sim::SceneOverlay* overlay) {
  if (status.help) {
    overlay->caption =
        "space\nright arrow\n+ / -\nbackspace\nF5\np, F12\nleft / right drag, scroll\nc\nq, Esc\nF1";
    overlay->caption_values =
        "pause / run\none control tick\nspeed x1/8 .. max\nrestart\nreload the file\nscreenshot (PNG)\n"
        "orbit / pan, zoom\ncamera preset\nclose\nthis help";
    return;
  }
  std::string run = status.done ? "finished" : status.paused ? "paused" : "running";
  std::string left = status.name + "\nt\nspeed";
  std::string right = run + "\n" + Printf("%.3f / %.1f s", status.t_s, status.duration_s) + "\n" +
                      status.speed;
  if (state.have_tick()) {
    const control::ControllerOutput& out = state.output();
    left += "\nEE pos err\nEE rot err\n|f|\nQP\nfallback\nwatchdog";
    right += "\n" + Printf("%.1f mm", 1e3 * out.pose_error.head<3>().norm()) + "\n" +
             Printf("%.2f deg", out.pose_error.tail<3>().norm() * 57.29577951308232) + "\n" +
             Printf("%.1f N", state.force().norm()) + "\n" +
             std::string(control::ToString(out.qp1_status)) +
             Printf(", %.0f it, %.0f us", out.qp1_iterations, 1e6 * out.solve_time_s) + "\n" +
             std::string(control::ToString(out.fallback)) + "\n" + WatchdogText(out.input_faults);
  }
  if (status.active_faults != 0) {
    left += "\nfaults";
    right += "\n" + std::to_string(std::bitset<64>(status.active_faults).count()) + " active";
  }
  left += "\nF1";
  right += "\nkeys";
  if (!status.message.empty()) {
    left += "\n" + status.message;
    right += "\n";
  }
  overlay->caption = left;
  overlay->caption_values = right;
}

}  // namespace mm::view
