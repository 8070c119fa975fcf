// Label tables in Slicer's and ITK-SNAP's text, in scenes, and label maps from volume files.
#include "renderer/formats/labels/label_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "renderer/core/checked_number.h"
#include "renderer/core/error.h"
#include "renderer/core/files.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/volume/volume_loader.h"

namespace tfs {
using detail::fromJsonSafe;
using detail::jsonSafe;
using detail::splitWords;
using detail::trim;

namespace {

/// A label table is a few kilobytes; anything past this is not one.
constexpr std::size_t kMaxTableBytes = 16u << 20;

struct Line {
  int number = 0;
  std::string text;
};

/// The lines that hold entries: comments (`#`) and blank lines dropped.
std::vector<Line> entryLines(const std::string& text) {
  std::vector<Line> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string t = trim(line);
    if (!t.empty() && t[0] != '#') {
      out.push_back({n, t});
    }
  }
  return out;
}

std::string at(const std::string& file, int line) {
  return file + ": line " + std::to_string(line);
}

void addEntry(LabelTable& table, int id, LabelEntry e, const std::string& where) {
  if (!table.entries.emplace(id, std::move(e)).second) {
    throw InputError(where + ": label " + std::to_string(id) + " is listed twice");
  }
}

int parseId(const std::string& word, const std::string& where) {
  return static_cast<int>(parseInteger(word, where + ": label id", 0, kMaxLabelId));
}

/// The colour of words first .. first + 2, each an integer 0..255.
glm::dvec3 colourAt(const std::vector<std::string>& w, std::size_t first,
                    const std::string& where) {
  glm::dvec3 c;
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<double>(
               parseInteger(w[first + static_cast<std::size_t>(k)], where + ": colour", 0, 255)) /
           255.0;
  }
  return c;
}

/// IDX R G B A VIS MSH "LABEL" (ITK-SNAP's label description file).
void parseItkSnapLine(const Line& l, const std::string& file, LabelTable& table) {
  const std::string where = at(file, l.number);
  const std::size_t open = l.text.find('"');
  const std::size_t close = l.text.rfind('"');
  if (open == std::string::npos || close == open) {
    throw InputError(where + ": expected IDX R G B A VIS MSH \"LABEL\" (ITK-SNAP's label file)");
  }
  const std::vector<std::string> w = splitWords(l.text.substr(0, open));
  if (w.size() != 7) {
    throw InputError(where + ": expected 7 numbers before the quoted name (IDX R G B A VIS MSH), " +
                     "got " + std::to_string(w.size()));
  }
  const int id = parseId(w[0], where);
  LabelEntry e;
  e.colour = colourAt(w, 1, where);
  e.opacity = parseNumber(w[4], where + ": opacity", NumberRange{0.0, 1.0});
  e.visible = parseInteger(w[5], where + ": visibility", 0, 1) == 1;
  e.name = l.text.substr(open + 1, close - open - 1);
  if (e.opacity == 0.0) {
    e.visible = false;
  }
  addEntry(table, id, std::move(e), where);
}

/// id name R G B A (3D Slicer's colour table; A optional, 255 when absent).
void parseSlicerLine(const Line& l, const std::string& file, LabelTable& table) {
  const std::string where = at(file, l.number);
  const std::vector<std::string> w = splitWords(l.text);
  if (w.size() != 5 && w.size() != 6) {
    throw InputError(where + ": expected id name R G B A (3D Slicer's colour table), got " +
                     std::to_string(w.size()) + " fields");
  }
  const int id = parseId(w[0], where);
  LabelEntry e;
  e.name = w[1];
  e.colour = colourAt(w, 2, where);
  const long long a = w.size() == 6 ? parseInteger(w[5], where + ": alpha", 0, 255) : 255;
  e.opacity = static_cast<double>(a) / 255.0;
  e.visible = a > 0;
  addEntry(table, id, std::move(e), where);
}

}  // namespace

LabelTable parseLabelTable(const std::string& text, const std::string& file) {
  if (text.size() > kMaxTableBytes) {
    throw InputError(file + ": " + std::to_string(text.size()) +
                     " bytes is too large for a label table");
  }
  if (text.find('\0') != std::string::npos) {
    throw InputError(file +
                     ": holds NUL bytes: not a label table (Slicer's colour table or "
                     "ITK-SNAP's label file)");
  }
  const std::vector<Line> lines = entryLines(text);
  const bool itk = std::any_of(lines.begin(), lines.end(), [](const Line& l) {
    return !l.text.empty() && l.text.back() == '"';
  });
  LabelTable table;
  table.source = file;
  for (const Line& l : lines) {
    if (itk) {
      parseItkSnapLine(l, file, table);
    } else {
      parseSlicerLine(l, file, table);
    }
  }
  if (table.entries.empty()) {
    throw InputError(file +
                     ": no labels: expected lines id name R G B A (3D Slicer) or IDX R G B "
                     "A VIS MSH \"LABEL\" (ITK-SNAP)");
  }
  return table;
}

LabelTable loadLabelTable(const std::string& path) {
  requireRegularFile(path, "label table");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open label table");
  }
  std::string text;
  text.resize(kMaxTableBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parseLabelTable(text, path);
}

std::string labelTableToSlicer(const LabelTable& table) {
  std::ostringstream out;
  out << "# Colour table written by TF Studio (3D Slicer's format: id name R G B A)\n";
  out << "# " << table.entries.size() << " values\n";
  for (const auto& [id, e] : table.entries) {
    std::string name = e.name.empty() ? "Label_" + std::to_string(id) : e.name;
    std::replace_if(
        name.begin(), name.end(), [](char ch) { return ch == ' ' || ch == '\t'; }, '_');
    const glm::dvec3 c = e.colour.value_or(glm::dvec3(0.5));
    const auto byte = [](double v) {
      return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
    };
    const int a = e.visible ? std::max(1, byte(e.opacity)) : 0;
    out << id << " " << name << " " << byte(c.r) << " " << byte(c.g) << " " << byte(c.b) << " " << a
        << "\n";
  }
  return out.str();
}

nlohmann::json labelTableToJson(const LabelTable& table) {
  nlohmann::json labels = nlohmann::json::array();
  for (const auto& [id, e] : table.entries) {
    nlohmann::json j = {
        {"id", id}, {"name", jsonSafe(e.name)}, {"opacity", e.opacity}, {"visible", e.visible}};
    if (e.colour) {
      j["color"] = {e.colour->r, e.colour->g, e.colour->b};
    }
    labels.push_back(std::move(j));
  }
  return {{"labels", labels}};
}

LabelTable labelTableFromJson(const nlohmann::json& j, const std::string& where) {
  auto fail = [&](const std::string& path, const std::string& what) {
    throw InputError(where + "." + path + ": " + what);
  };
  if (!j.is_object() || !j.contains("labels") || !j["labels"].is_array()) {
    throw InputError(where + ": expected an object {\"labels\": [...]}, got " + describeJson(j));
  }
  LabelTable table;
  table.source = where;
  const nlohmann::json& list = j["labels"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = "labels[" + std::to_string(i) + "]";
    const nlohmann::json& l = list[i];
    if (!l.is_object()) {
      fail(p, "expected an object, got " + describeJson(l));
    }
    const auto id = l.find("id");
    if (id == l.end() || !id->is_number_integer() || id->get<long long>() < 0 ||
        id->get<long long>() > kMaxLabelId) {
      fail(p + ".id", "expected an integer in [0, " + std::to_string(kMaxLabelId) + "]");
    }
    LabelEntry e;
    if (const auto n = l.find("name"); n != l.end()) {
      if (!n->is_string()) {
        fail(p + ".name", "expected a string, got " + describeJson(*n));
      }
      e.name = fromJsonSafe(n->get<std::string>());
    }
    if (const auto c = l.find("color"); c != l.end()) {
      if (!c->is_array() || c->size() != 3 ||
          !std::all_of(c->begin(), c->end(), [](const nlohmann::json& v) {
            return v.is_number() && v.get<double>() >= 0.0 && v.get<double>() <= 1.0;
          })) {
        fail(p + ".color", "expected 3 numbers in [0, 1], got " + describeJson(*c));
      }
      e.colour = glm::dvec3((*c)[0].get<double>(), (*c)[1].get<double>(), (*c)[2].get<double>());
    }
    if (const auto o = l.find("opacity"); o != l.end()) {
      if (!o->is_number() || !(o->get<double>() >= 0.0 && o->get<double>() <= 1.0)) {
        fail(p + ".opacity", "expected a number in [0, 1], got " + describeJson(*o));
      }
      e.opacity = o->get<double>();
    }
    if (const auto v = l.find("visible"); v != l.end()) {
      if (!v->is_boolean()) {
        fail(p + ".visible", "expected true or false, got " + describeJson(*v));
      }
      e.visible = v->get<bool>();
    }
    addEntry(table, id->get<int>(), std::move(e), where + "." + p);
  }
  return table;
}

LabelMap loadLabelMap(const std::string& path, const Volume& intensity) {
  const Volume labels = loadVolume(path);
  return labelMapFromVolume(labels, intensity);
}

}  // namespace tfs
