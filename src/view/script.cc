#include "view/script.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "view/layers.h"
#include "view/speed.h"

namespace mm::view {
namespace {

using Action = ScriptEvent::Action;

struct ActionName {
  const char* name;
  Action action;
  bool takes_argument;
};
constexpr ActionName kActions[] = {
    {"pause", Action::kPause, false},   {"resume", Action::kResume, false},
    {"step", Action::kStep, true},      {"speed", Action::kSpeed, true},
    {"screenshot", Action::kScreenshot, true}, {"report", Action::kReport, false},
    {"reload", Action::kReload, false},
    {"wait", Action::kWait, true},      {"quit", Action::kQuit, false},
    {"overlay", Action::kOverlay, true}, {"drag", Action::kDrag, true},
    {"seek", Action::kSeek, true},
};

std::string Choices() {
  std::string out;
  for (const ActionName& a : kActions) out += (out.empty() ? "" : ", ") + std::string(a.name);
  return out;
}

// A whole-token number, or NaN.
double Number(const std::string& token) {
  std::size_t used = 0;
  try {
    const double v = std::stod(token, &used);
    return used == token.size() ? v : std::nan("");
  } catch (const std::exception&) {
    return std::nan("");
  }
}

// "X Y Z over S" after `drag`.
void ParseDrag(std::istringstream* words, const std::string& where, ScriptEvent* e) {
  std::string x, y, z, over, seconds, extra;
  const std::string expected = "drag: expected 'drag X Y Z over S' (m, m, m, simulated s)";
  if (!(*words >> x >> y >> z >> over >> seconds) || over != "over") {
    throw std::invalid_argument(where + expected);
  }
  if (*words >> extra) throw std::invalid_argument(where + "unexpected '" + extra + "' after 'drag'");
  const double values[4] = {Number(x), Number(y), Number(z), Number(seconds)};
  for (const double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument(where + expected);
  }
  if (values[3] < 0.0 || values[3] > 3600.0) {
    throw std::invalid_argument(where + "drag over '" + seconds + "': expected 0..3600 seconds");
  }
  for (int i = 0; i < 3; ++i) e->point[i] = values[i];
  e->seconds = values[3];
}

// The argument of `name` (the rest of the line after it), checked, into e.
void ParseArgument(std::istringstream* words, const std::string& where, const std::string& name,
                   bool takes_argument, ScriptEvent* e) {
  std::string argument, extra;
  if (takes_argument && !(*words >> argument)) {
    throw std::invalid_argument(where + "'" + name + "' needs an argument");
  }
  if (*words >> extra) {
    throw std::invalid_argument(where + "unexpected '" + extra + "' after '" + name + "'");
  }
  if (e->action == Action::kStep) {
    const double n = Number(argument);
    if (!(n >= 1.0) || n != std::floor(n) || n > 1e9) {
      throw std::invalid_argument(where + "step '" + argument + "': expected a whole number >= 1");
    }
    e->count = static_cast<long>(n);
  } else if (e->action == Action::kSeek) {
    e->seconds = Number(argument);
    if (!(e->seconds >= 0.0) || e->seconds > 1e7) {
      throw std::invalid_argument(where + "seek '" + argument + "': expected seconds >= 0");
    }
  } else if (e->action == Action::kWait) {
    e->seconds = Number(argument);
    if (!(e->seconds >= 0.0) || e->seconds > 3600.0) {
      throw std::invalid_argument(where + "wait '" + argument + "': expected 0..3600 seconds");
    }
  } else if (e->action == Action::kSpeed) {
    try {
      Speed::Parse(argument);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(where + error.what());
    }
    e->text = argument;
  } else if (e->action == Action::kOverlay) {
    if (argument != "plots") {
      try {
        LayerNamed(argument);
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(where + error.what() + " or plots");
      }
    }
    e->text = argument;
  } else {
    e->text = argument;
  }
}

}  // namespace

std::vector<ScriptEvent> ParseScript(const std::string& text, const std::string& source) {
  std::vector<ScriptEvent> events;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string where = source + ":" + std::to_string(line) + ": ";
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
    std::istringstream words(raw);
    std::string time, name;
    if (!(words >> time)) continue;  // blank or comment
    if (!(words >> name)) throw std::invalid_argument(where + "expected TIME ACTION, found '" + time + "'");
    ScriptEvent e;
    e.line = line;
    if (time == "end") {
      e.t_s = kAtEnd;
    } else {
      e.t_s = Number(time);
      if (!std::isfinite(e.t_s) || e.t_s < 0.0) {
        throw std::invalid_argument(where + "time '" + time +
                                    "': expected seconds >= 0 or 'end'");
      }
    }
    const ActionName* found = nullptr;
    for (const ActionName& a : kActions) {
      if (name == a.name) found = &a;
    }
    if (found == nullptr) {
      throw std::invalid_argument(where + "action '" + name + "' not known; available: [" +
                                  Choices() + "]");
    }
    e.action = found->action;
    if (e.action == Action::kDrag) {
      ParseDrag(&words, where, &e);
    } else {
      ParseArgument(&words, where, name, found->takes_argument, &e);
    }
    if (!events.empty() && e.t_s < events.back().t_s) {
      throw std::invalid_argument(where + "time " + time + " is before the previous event's");
    }
    events.push_back(std::move(e));
  }
  return events;
}

std::vector<ScriptEvent> LoadScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--script " + path + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseScript(text.str(), path);
}

}  // namespace mm::view
