// Browser keys -> the key table's Key (app/verbs/keymap.h), as viewer/glfw_input.h does for
// GLFW's key codes. The page passes KeyboardEvent.code: the physical key, whatever the layout,
// as the desktop's GLFW key codes are.
#pragma once

#include <string>

#include "app/verbs/keymap.h"

namespace gd {

// "KeyW" -> Key::W, "Digit3" and "Numpad3" -> Key::Num3, "PageDown" -> Key::PageDown, ...;
// Key::Unknown for a key the table does not use.
Key key_from_dom(const std::string& code);

}  // namespace gd
