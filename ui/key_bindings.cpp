// The key-binding table; see key_bindings.h.
#include "ui/key_bindings.h"

#include <array>

namespace tfs::ui {

namespace {

int gFunctionKeyBase = -1;

constexpr Key named(ImGuiKey k) { return Key{k, 0, 0}; }
constexpr Key chr(char c) { return Key{ImGuiKey_COUNT, c, 0}; }
constexpr Key fn(int n) { return Key{ImGuiKey_COUNT, 0, n}; }

constexpr std::array<KeyBinding, 25> kBindings{{
    {Action::ResetCamera, {chr('R')}, "R", "reset the camera"},
    {Action::ViewAnterior,
     {chr('1')},
     "1 / 2",
     "anterior / posterior view (face / back of the head)"},
    {Action::ViewPosterior, {chr('2')}, "", ""},
    {Action::ViewLeft, {chr('3')}, "3 / 4", "view from the patient's left / right"},
    {Action::ViewRight, {chr('4')}, "", ""},
    {Action::ViewSuperior, {chr('5')}, "5 / 6", "superior / inferior view (from above / below)"},
    {Action::ViewInferior, {chr('6')}, "", ""},
    {Action::RollLeft, {chr('[')}, "[ / ]", "roll the view 15 degrees left / right"},
    {Action::RollRight, {chr(']')}, "", ""},
    {Action::OpenVolume, {chr('O'), true}, "Ctrl+O", "open a volume"},
    {Action::SavePreset, {chr('S'), true}, "Ctrl+S", "save the preset"},
    {Action::Screenshot, {fn(12)}, "F12", "screenshot"},
    {Action::Undo,
     {named(ImGuiKey_Z), true, Shift::Off, true},
     "Ctrl+Z",
     "undo TF edit (wherever the focus is, text fields aside)"},
    {Action::Redo, {named(ImGuiKey_Z), true, Shift::On, true}, "Ctrl+Shift+Z / Ctrl+Y", "redo"},
    {Action::Redo, {named(ImGuiKey_Y), true, Shift::Off, true}, "", ""},
    {Action::DeletePoint,
     {named(ImGuiKey_Delete), false, Shift::Off, true},
     "Delete / Backspace",
     "delete the selected point"},
    {Action::DeletePoint, {named(ImGuiKey_Backspace), false, Shift::Off, true}, "", ""},
    {Action::NudgeLeft,
     {named(ImGuiKey_LeftArrow), false, Shift::Any, true},
     "Arrows (Shift: x10)",
     "nudge the selected point"},
    {Action::NudgeRight, {named(ImGuiKey_RightArrow), false, Shift::Any, true}, "", ""},
    {Action::NudgeUp, {named(ImGuiKey_UpArrow), false, Shift::Any, true}, "", ""},
    {Action::NudgeDown, {named(ImGuiKey_DownArrow), false, Shift::Any, true}, "", ""},
    {Action::ColourPicker,
     {named(ImGuiKey_Enter), false, Shift::Off, true},
     "Enter (or double-click a stop)",
     "colour picker of the selected stop"},
    {Action::SliceNext,
     {named(ImGuiKey_PageUp), false, Shift::Off, true},
     "Page Up / Page Down",
     "next / previous slice of the slice view under the mouse"},
    {Action::SlicePrevious, {named(ImGuiKey_PageDown), false, Shift::Off, true}, "", ""},
    {Action::Cancel,
     {named(ImGuiKey_Escape)},
     "Escape",
     "close the topmost dialog or popup (the colour picker drops its change)"},
}};

constexpr std::array<Gesture, 18> kGestures{{
    {"Left drag (view)", "orbit"},
    {"Ctrl + left click (view)",
     "pin the pixel: the ray inspector plots its ray (click its value plot to add a bump)"},
    {"Shift + left drag (view)",
     "window/level of the whole TF: level (horizontal), width (vertical)"},
    {"Ctrl + left drag (view)", "scale every opacity of the TF (up: more opaque)"},
    {"Alt + left drag (view)", "turn the light (shadows): right, left, up, down as seen"},
    {"Right drag / wheel (view)", "zoom"},
    {"Middle drag (view)", "pan"},
    {"Click canvas", "add an opacity point"},
    {"Click colour bar", "add a colour stop"},
    {"Drag point", "move it (end points keep their x)"},
    {"Right-click point", "delete it"},
    {"Double-click stop", "colour picker"},
    {"Wheel / middle drag (canvas)", "zoom / pan the TF range"},
    {"Wheel (slice view)", "step through the slices"},
    {"Click (slice view)", "move the cursor there (all four views follow)"},
    {"Ctrl + click (slice view)", "pin the ray inspector on the 3D view's pixel through there"},
    {"Right drag (slice view, grey)", "window: right wider, left narrower; level: up higher"},
    {"Drop a file on the window", "open it"},
}};

int keyIndex(const Key& k) {
  if (k.named != ImGuiKey_COUNT) {
    return ImGui::GetKeyIndex(k.named);
  }
  if (k.character != 0) {
    return k.character;
  }
  if (k.function > 0 && gFunctionKeyBase >= 0) {
    return gFunctionKeyBase + k.function - 1;
  }
  return -1;
}

bool chordPressed(const KeyChord& c) {
  const ImGuiIO& io = ImGui::GetIO();
  const int index = keyIndex(c.key);
  if (index < 0 || index >= static_cast<int>(IM_ARRAYSIZE(io.KeysDown))) {
    return false;
  }
  if (io.KeyCtrl != c.ctrl) {
    return false;
  }
  if ((c.shift == Shift::On && !io.KeyShift) || (c.shift == Shift::Off && io.KeyShift)) {
    return false;
  }
  return ImGui::IsKeyPressed(index, c.repeat);
}

}  // namespace

std::span<const KeyBinding> keyBindings() { return kBindings; }

std::span<const Gesture> mouseGestures() { return kGestures; }

void setFunctionKeyBase(int f1) { gFunctionKeyBase = f1; }

bool actionPressed(Action action) {
  for (const KeyBinding& b : keyBindings()) {
    if (b.action == action && chordPressed(b.chord)) {
      return true;
    }
  }
  return false;
}

void drawShortcutsTable() {
  // Columns as wide as their longest text, in a window that fits them: nothing is cut.
  if (!ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    return;
  }
  auto row = [](const char* a, const char* b) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(a);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(b);
  };
  for (const KeyBinding& b : keyBindings()) {
    if (b.keys[0] != '\0') {
      row(b.keys, b.what);
    }
  }
  for (const Gesture& g : mouseGestures()) {
    row(g.input, g.what);
  }
  ImGui::EndTable();
}

}  // namespace tfs::ui
