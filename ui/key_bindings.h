// Every keyboard shortcut and mouse gesture of the GUI, in one table that the code that acts on
// a key and Help > Shortcuts both read, so the help can never drift from what the keys do.
#pragma once

#include <imgui.h>

#include <span>

namespace tfs::ui {

enum class Action {
  // the volume view (when no text field has focus)
  ResetCamera,
  // the named views of docs/contract.md §2, in kNamedViews' order (anterior ... inferior)
  ViewAnterior,
  ViewPosterior,
  ViewLeft,
  ViewRight,
  ViewSuperior,
  ViewInferior,
  RollLeft,   ///< turn the picture 15 degrees counter-clockwise
  RollRight,  ///< ... clockwise
  // anywhere
  OpenVolume,
  SavePreset,
  Screenshot,
  // anywhere but in a text field: the TF's history
  Undo,
  Redo,
  // the TF editor (when it has focus)
  DeletePoint,
  NudgeLeft,
  NudgeRight,
  NudgeUp,
  NudgeDown,
  ColourPicker,
  // the slice view under the mouse
  SliceNext,      ///< one slice on (toward the higher voxel index, as the wheel up)
  SlicePrevious,  ///< one slice back
  // the topmost popup or dialog
  Cancel,  ///< closes it; the colour picker's unfinished change is dropped
};

/// A key: an ImGui named key, a character (letters and digits, whose key index is their ASCII
/// code in the GLFW backend), or function key Fn (the backend's codes, from setFunctionKeyBase).
struct Key {
  ImGuiKey named = ImGuiKey_COUNT;
  char character = 0;
  int function = 0;
};

enum class Shift { Off, On, Any };  ///< Any: Shift modifies the action (nudges x10)

struct KeyChord {
  Key key;
  bool ctrl = false;
  Shift shift = Shift::Off;
  bool repeat = false;  ///< fires again while held (the OS key repeat)
};

struct KeyBinding {
  Action action;
  KeyChord chord;
  const char* keys;  ///< as Help shows it; empty for a second chord of the row above
  const char* what;
};

/// Every binding, in the order Help lists them.
std::span<const KeyBinding> keyBindings();

/// Mouse gestures, for Help (they are handled by the widgets that own the areas).
struct Gesture {
  const char* input;
  const char* what;
};
std::span<const Gesture> mouseGestures();

/// The backend's key index of F1 (GLFW_KEY_F1 for the GLFW backend); F2... follow it.
void setFunctionKeyBase(int f1);

/// True when a chord bound to `action` was pressed this frame (no key repeat), its modifiers
/// matching.
bool actionPressed(Action action);

/// Help > Shortcuts: the table above as an ImGui table (keys, then what they do).
void drawShortcutsTable();

}  // namespace tfs::ui
