#include "app/state/motion_types.h"

namespace gd {

const char* plot_name(PlotKind k) {
  switch (k) {
    case PlotKind::Off: return "off";
    case PlotKind::Angles: return "angles";
    case PlotKind::Rates: return "rates";
    case PlotKind::Speed: return "speed";
  }
  return "?";
}

const char* method_name(InterpMethod m) {
  switch (m) {
    case InterpMethod::Slerp: return "slerp";
    case InterpMethod::Nlerp: return "nlerp";
    case InterpMethod::Euler: return "euler";
  }
  return "?";
}

}  // namespace gd
