#include "web/dom_keys.h"

namespace gd {

Key key_from_dom(const std::string& code) {
  if (code.size() == 4 && code.compare(0, 3, "Key") == 0 && code[3] >= 'A' && code[3] <= 'Z')
    return static_cast<Key>(static_cast<int>(Key::A) + (code[3] - 'A'));
  if (code.size() == 6 && code.compare(0, 5, "Digit") == 0 && code[5] >= '0' && code[5] <= '9')
    return static_cast<Key>(static_cast<int>(Key::Num0) + (code[5] - '0'));
  if (code.size() == 7 && code.compare(0, 6, "Numpad") == 0 && code[6] >= '0' && code[6] <= '9')
    return static_cast<Key>(static_cast<int>(Key::Num0) + (code[6] - '0'));
  if (code == "Space") return Key::Space;
  if (code == "Enter" || code == "NumpadEnter") return Key::Enter;
  if (code == "Escape") return Key::Escape;
  if (code == "Tab") return Key::Tab;
  if (code == "Minus" || code == "NumpadSubtract") return Key::Minus;
  // '+' is Shift+'=' on most layouts; both make the HUD bigger, as on the desktop
  if (code == "Equal" || code == "NumpadAdd") return Key::Plus;
  if (code == "F1") return Key::F1;
  if (code == "Home") return Key::Home;
  if (code == "PageUp") return Key::PageUp;
  if (code == "PageDown") return Key::PageDown;
  if (code == "Period") return Key::Period;
  return Key::Unknown;
}

}  // namespace gd
