#include "view/panel.h"

#include <bitset>
#include <cmath>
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

// F1: the keys, and for each overlay its key, what it shows and whether it is on.
void FillHelp(const PanelStatus& status, sim::SceneOverlay* overlay) {
  std::string left =
      "space\nright arrow\n+ / -\nbackspace\nF5\np, F12\nleft / right drag, scroll\nc\nq, Esc\nF1";
  std::string right =
      "pause / run\none control tick\nspeed x1/8 .. max\nrestart\nreload the file\nscreenshot (PNG)\n"
      "orbit / pan, zoom\ncamera preset\nclose\nthis help";
  for (const LayerInfo& info : AllLayers()) {
    left += "\n" + std::string(1, info.key);
    right += "\n" + std::string(info.what) + (status.layers.on(info.layer) ? " (on)" : " (off)");
  }
  left += "\ng";
  right += std::string("\nplots: EE error, force, clearance") + (status.plots ? " (on)" : " (off)");
  overlay->caption = left;
  overlay->caption_values = right;
}

std::string Clearance(double m) { return std::isfinite(m) ? Printf("%.3f m", m) : "-"; }

}  // namespace

void FillPanel(const PanelStatus& status, const TickState& state, sim::SceneOverlay* overlay) {
  if (status.help) {
    FillHelp(status, overlay);
    return;
  }
  std::string run = status.done ? "finished" : status.paused ? "paused" : "running";
  std::string left = status.name + "\nt\nspeed";
  std::string right = run + "\n" + Printf("%.3f / %.1f s", status.t_s, status.duration_s) + "\n" +
                      status.speed;
  if (state.have_tick()) {
    const control::ControllerOutput& out = state.output();
    left += "\nEE pos err\nEE rot err\n|f| / |f_d|\nclearance base / arm\nQP\nfallback\nwatchdog";
    right += "\n" + Printf("%.1f mm", 1e3 * out.pose_error.head<3>().norm()) + "\n" +
             Printf("%.2f deg", out.pose_error.tail<3>().norm() * 57.29577951308232) + "\n" +
             Printf("%.1f / %.1f N", state.force().norm(), state.desired_force().norm()) + "\n" +
             Clearance(state.base_clearance_m()) + " / " + Clearance(out.min_arm_distance_m) +
             "\n" +
             std::string(control::ToString(out.qp1_status)) +
             Printf(", %.0f it, %.0f us", out.qp1_iterations, 1e6 * out.solve_time_s) + "\n" +
             std::string(control::ToString(out.fallback)) + "\n" + WatchdogText(out.input_faults);
  }
  if (status.active_faults != 0) {
    left += "\nfaults";
    right += "\n" + std::to_string(std::bitset<64>(status.active_faults).count()) + " active" +
             (status.fault_names.empty() ? "" : ": " + status.fault_names);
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
