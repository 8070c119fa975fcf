// The light of docs/contract.md §7: its text form, its direction, the phase factor.
#include "renderer/render/light.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "renderer/core/text_util.h"

namespace tfs {

namespace {

/// The comma-separated finite numbers of `text`, or an empty list when one is not a number.
std::vector<double> numbersOf(std::string_view text) {
  std::vector<double> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string_view part = text.substr(at, comma - at);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size() ||
        !std::isfinite(v)) {
      return {};
    }
    out.push_back(v);
    at = comma + 1;
  }
  return out;
}

}  // namespace

std::optional<glm::dvec3> unitVector(const glm::dvec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(m > 0.0) || !std::isfinite(m)) {
    return std::nullopt;  // zero, or a component NaN or infinite
  }
  const glm::dvec3 s = v / m;  // the largest component is ±1: the length is in [1, √3]
  return s / std::sqrt(glm::dot(s, s));
}

std::optional<Light> parseLight(std::string_view text) {
  Light light;
  std::size_t expected = 0;
  if (text.rfind("camera:", 0) == 0) {
    light.frame = LightFrame::Camera;
    text.remove_prefix(7);
    expected = 2;
  } else if (text.rfind("world:", 0) == 0) {
    light.frame = LightFrame::World;
    text.remove_prefix(6);
    expected = 3;
  } else {
    return std::nullopt;
  }
  const std::vector<double> v = numbersOf(text);
  if (v.size() != expected) {
    return std::nullopt;
  }
  light.value = {v[0], v[1], expected == 3 ? v[2] : 0.0};
  if (light.frame == LightFrame::World && !unitVector(light.value)) {
    return std::nullopt;
  }
  if (light.frame == LightFrame::Camera && std::abs(light.value.y) > 90.0) {
    return std::nullopt;
  }
  return light;
}

std::string lightText(const Light& light) {
  const glm::dvec3& v = light.value;
  if (light.frame == LightFrame::Camera) {
    return "camera:" + detail::numberText(v.x) + "," + detail::numberText(v.y);
  }
  return "world:" + detail::numberText(v.x) + "," + detail::numberText(v.y) + "," +
         detail::numberText(v.z);
}

glm::dvec3 lightDirection(const Light& light, const glm::dvec3& forward, const glm::dvec3& right,
                          const glm::dvec3& up, const glm::dmat3& boxToDisplay) {
  if (light.frame == LightFrame::World) {
    // boxToDisplay is a rotation or a reflection: its inverse is its transpose.
    const std::optional<glm::dvec3> l = unitVector(light.value);
    // parseLight refuses a vector with no direction; should one reach here, the headlight.
    return l ? glm::transpose(boxToDisplay) * *l : -forward;
  }
  const double az = glm::radians(light.value.x);
  const double el = glm::radians(light.value.y);
  return glm::normalize(std::cos(el) * std::sin(az) * right + std::sin(el) * up -
                        std::cos(el) * std::cos(az) * forward);
}

namespace {
// v turned by `degrees` about the unit axis k (right-handed; Rodrigues).
glm::dvec3 turned(const glm::dvec3& v, const glm::dvec3& k, double degrees) {
  const double a = glm::radians(degrees);
  return v * std::cos(a) + glm::cross(k, v) * std::sin(a) +
         k * glm::dot(k, v) * (1.0 - std::cos(a));
}
}  // namespace

Light turnLight(const Light& light, double dAzimuth, double dElevation, const glm::dvec3& right,
                const glm::dvec3& up) {
  Light out = light;
  if (light.frame == LightFrame::Camera) {
    out.value.x = std::remainder(light.value.x + dAzimuth, 360.0);
    out.value.y = std::clamp(light.value.y + dElevation, -90.0, 90.0);
    return out;
  }
  // About up, a vector toward the eye (−forward) moves to the right; about right, to −up.
  // The unit vector turns, so that a huge one cannot overflow the turn; the length comes back
  // where a double holds it.
  const std::optional<glm::dvec3> v = unitVector(light.value);
  if (!v) {
    return out;
  }
  const double m =
      std::max({std::abs(light.value.x), std::abs(light.value.y), std::abs(light.value.z)});
  const double length = m * glm::length(light.value / m);
  out.value = turned(turned(*v, glm::normalize(up), dAzimuth), glm::normalize(right), -dElevation) *
              (std::isfinite(length) ? length : 1.0);
  return out;
}

double phaseFactor(double g, double mu) {
  // 1 + g² − 2gμ written as (1 − g)² + 2g(1 − μ): no cancellation as g → ±1, and with μ in
  // [−1, 1] it is at least min((1 − g)², (1 + g)²) > 0 for every g of the open range, so the
  // factor stays finite (at most 2/(1 − |g|)²) where the textbook form gives 0/0.
  const double m = std::clamp(mu, -1.0, 1.0);
  const double d = (1.0 - g) * (1.0 - g) + 2.0 * g * (1.0 - m);
  return (1.0 - g) * (1.0 + g) / (d * std::sqrt(d));
}

}  // namespace tfs
