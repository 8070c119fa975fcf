// The compare view's choices; see compare_choice.h.
#include "renderer/render/compare_choice.h"

#include <array>

namespace tfs {

namespace {
constexpr std::array<CompareWhatInfo, 8> kChoices{{
    {CompareWhat::Compositing, "compositing", "front-to-back | back-to-front"},
    {CompareWhat::Association, "association", "associated | non-associated"},
    {CompareWhat::OpacityCorrection, "opacity-correction", "opacity correction on | off"},
    {CompareWhat::EarlyTermination, "early-termination", "early termination on | off"},
    {CompareWhat::Filtering, "filtering", "exact | texture-unit filtering"},
    {CompareWhat::Step, "step", "step | 4x step"},
    {CompareWhat::Classification, "classification", "post | pre-integrated classification"},
    {CompareWhat::Shadows, "shadows", "local light | shadows"},
}};

const CompareWhatInfo& infoOf(CompareWhat what) {
  for (const auto& c : kChoices) {
    if (c.what == what) {
      return c;
    }
  }
  return kChoices[0];
}
}  // namespace

std::span<const CompareWhatInfo> compareChoices() { return kChoices; }
const char* compareName(CompareWhat what) { return infoOf(what).name; }
const char* compareLabel(CompareWhat what) { return infoOf(what).label; }

std::optional<CompareWhat> parseCompareName(std::string_view name) {
  for (const auto& c : kChoices) {
    if (name == c.name) {
      return c.what;
    }
  }
  return std::nullopt;
}

RenderSettings compareSettings(const RenderSettings& a, CompareWhat what) {
  RenderSettings b = a;
  switch (what) {
    case CompareWhat::Compositing:
      b.compositing = a.compositing == Compositing::FrontToBack ? Compositing::BackToFront
                                                                : Compositing::FrontToBack;
      break;
    case CompareWhat::Association:
      b.associated = !a.associated;
      break;
    case CompareWhat::OpacityCorrection:
      b.opacityCorrection = !a.opacityCorrection;
      break;
    case CompareWhat::EarlyTermination:
      b.earlyTermination = !a.earlyTermination;
      break;
    case CompareWhat::Filtering:
      b.exactFiltering = !a.exactFiltering;
      break;
    case CompareWhat::Step:
      b.step = a.step * 4.0;
      break;
    case CompareWhat::Classification:
      b.classification = a.classification == Classification::Post ? Classification::PreIntegrated
                                                                  : Classification::Post;
      break;
    case CompareWhat::Shadows:
      b.shadows.enabled = !a.shadows.enabled;
      break;
  }
  return b;
}

}  // namespace tfs
