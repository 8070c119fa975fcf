// The four-view layout (docs/contract.md §9): the 3D view and the axial, coronal and sagittal
// slices through one cursor. A slice's image is made on the CPU (renderSlice, as `tfstudio slice`
// makes it) only when what it shows changes; a frame otherwise draws three textured quads and
// their overlays.
#include <chrono>
#include <cstdio>
#include <future>
#include <memory>

#include "app/gui_app.h"
#include "renderer/render/camera.h"
#include "ui/key_bindings.h"

namespace tfs::app {

namespace {

constexpr const char* kPaneNames[] = {"Axial", "Coronal", "Sagittal"};
// Slicer's colours: axial red, coronal green, sagittal yellow.
constexpr ImU32 kPaneColours[] = {IM_COL32(240, 90, 80, 255), IM_COL32(110, 200, 90, 255),
                                  IM_COL32(235, 210, 80, 255)};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void App::layoutSliceViews() {
  if (slices_.fourViews && doc_.volume) {
    view_ = slices_.layout(view_);
  }
}

namespace {

/// RGBA floats (bottom row first) as 8-bit RGBA.
std::vector<std::uint8_t> toBytes(const std::vector<float>& rgba) {
  std::vector<std::uint8_t> bytes(rgba.size());
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    bytes[i] = static_cast<std::uint8_t>(std::lround(std::clamp(rgba[i], 0.0f, 1.0f) * 255.0f));
  }
  return bytes;
}

}  // namespace

void App::ensureSliceWindow() {
  if (slices_.ensureWindow(doc_)) {
    logSliceWindow();
  }
}

void App::logSliceWindow() {
  if (hooks_.keyLog) {
    std::fprintf(hooks_.keyLog.get(), "slice window %.9g %.9g frame %d\n", slices_.windowCentre(),
                 slices_.windowWidth(), times_.count);
    std::fflush(hooks_.keyLog.get());
  }
}

namespace {
/// The CT windows radiology reads with (Radiopaedia's "windowing"), in Hounsfield units.
struct CtWindow {
  const char* name;
  double width;
  double level;
};
constexpr CtWindow kCtWindows[] = {
    {"Brain", 80, 40}, {"Soft tissue", 400, 40}, {"Lung", 1500, -600}, {"Bone", 1800, 400}};
}  // namespace

void App::drawSliceWindowMenu() {
  if (!slices_.fourViews || !doc_.volume) {
    return;
  }
  if (ImGui::MenuItem("Slices through a window (grey)", nullptr, slices_.grey)) {
    slices_.toggleGrey();  // grey starts from the TF's span as it is now
  }
  if (!ImGui::BeginMenu("Slice window")) {
    return;
  }
  if (ImGui::MenuItem("The TF's visible span")) {
    slices_.windowFromTf();
  }
  // Only a CT's values are Hounsfield units.
  const bool ct = doc_.volume->modality == "CT";
  for (const CtWindow& w : kCtWindows) {
    char item[96];
    std::snprintf(item, sizeof item, "CT %s (W %g, L %g)", w.name, w.width, w.level);
    if (ImGui::MenuItem(item, nullptr, false, ct)) {
      slices_.setWindow(w.width, w.level);
      logSliceWindow();
    }
  }
  ImGui::EndMenu();
}

void App::logSliceCursor() {
  if (hooks_.keyLog) {
    std::fprintf(hooks_.keyLog.get(), "slice cursor %d %d %d frame %d\n", slices_.cursor[0],
                 slices_.cursor[1], slices_.cursor[2], times_.count);
    std::fflush(hooks_.keyLog.get());
  }
}

void App::dragSliceWindow(bool free) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!slices_.grey) {
    slices_.endWindowDrag();
    return;
  }
  if (!slices_.windowDragging()) {
    if (free && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
      slices_.beginWindowDrag(io.MousePos.x, io.MousePos.y);
    }
    return;
  }
  const Volume& v = *doc_.volume;
  slices_.dragWindowTo(io.MousePos.x, io.MousePos.y, v.range[1] - v.range[0], io.KeyShift);
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
    slices_.endWindowDrag();
    logSliceWindow();
  }
}

std::array<std::string, 3> App::sliceKeys() {
  const Volume& v = *doc_.volume;
  ensureSliceWindow();
  slices_.keepCursorInside(v.dims);
  std::array<std::string, 3> wanted;
  for (int p = 0; p < 3; ++p) {
    SlicePane& pane = panes_[static_cast<std::size_t>(p)];
    pane.axes = sliceAxes(v, static_cast<SlicePlane>(p));
    pane.index = slices_.cursor[static_cast<std::size_t>(pane.axes.normal)];
    wanted[static_cast<std::size_t>(p)] = slices_.paneKey(doc_, p, pane.index, labels_.version()) +
                                          " channels " + std::to_string(channels_.version());
  }
  return wanted;
}

void App::takeSliceImages() {
  // A finished job's images go up (each texture a few hundred kilobytes).
  if (sliceJob_.valid() &&
      sliceJob_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    std::array<SliceImage, 3> images = sliceJob_.get();
    for (std::size_t p = 0; p < 3; ++p) {
      SlicePane& pane = panes_[p];
      const SliceImage& img = images[p];
      if (img.key.empty()) {
        continue;
      }
      if (!pane.texture || img.width != pane.texWidth || img.height != pane.texHeight) {
        pane.texture = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(pane.texture.id(), 1, GL_RGBA8, img.width, img.height);
        // Nearest: one screen block per voxel, as a slice viewer shows voxels.
        glTextureParameteri(pane.texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(pane.texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTextureParameteri(pane.texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(pane.texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        pane.texWidth = img.width;
        pane.texHeight = img.height;
      }
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTextureSubImage2D(pane.texture.id(), 0, 0, 0, img.width, img.height, GL_RGBA,
                          GL_UNSIGNED_BYTE, img.rgba.data());
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      pane.key = img.key;
    }
    times_.slicesMs = images[0].ms;
  }
}

void App::updateSliceImages() {
  std::array<std::string, 3> wanted = sliceKeys();
  takeSliceImages();
  if (sliceJob_.valid()) {
    return;  // one job at a time; the next one takes what changed meanwhile
  }
  bool stale = false;
  for (std::size_t p = 0; p < 3; ++p) {
    stale |= panes_[p].key != wanted[p];
  }
  if (!stale) {
    return;
  }
  startSliceJob(std::move(wanted));
}

void App::startSliceJob(std::array<std::string, 3> wanted) {
  const std::shared_ptr<Volume> volume = doc_.volume;
  const bool labels = doc_.labels && doc_.labelMode == LabelMode::Mask;
  // The images are made on another thread from copies (the TF, the table) and shared, immutable
  // data (the volume, the map), so that a TF drag's frames pay only for the upload.
  SliceLook look;
  if (slices_.grey) {
    look.windowCentre = slices_.windowCentre();
    look.windowWidth = std::max(slices_.windowWidth(), 1e-12);
  }
  look.background = doc_.settings.background;
  look.labelFill = slices_.labelFill;
  look.labelOutline = slices_.labelOutline;
  std::array<SliceAxes, 3> axes;
  std::array<int, 3> index{};
  for (std::size_t p = 0; p < 3; ++p) {
    axes[p] = panes_[p].axes;
    index[p] = panes_[p].index;
    if (panes_[p].key == wanted[p]) {
      wanted[p].clear();  // up to date: not made again
    }
  }
  auto tf = std::make_shared<const TransferFunction>(doc_.tf);
  // A multi-channel volume's slices sum the visible channels' colours (docs/contract.md §11):
  // copies of every channel's TF, as of the document's.
  std::vector<TransferFunction> channelTfs;
  std::vector<bool> channelShown;
  if (channels_.several()) {
    for (int k = 0; k < channels_.count(); ++k) {
      channelTfs.push_back(channels_.tfOf(k, doc_.tf));
      channelShown.push_back(channels_.channel(k).visible);
    }
  }
  auto channelCopies = std::make_shared<const std::vector<TransferFunction>>(std::move(channelTfs));
  const bool window = slices_.grey;
  std::shared_ptr<const LabelMap> map = labels ? doc_.labels : nullptr;
  auto table = std::make_shared<const LabelTable>(doc_.labelTable);
  auto make = [volume, tf, window, map, table, look, axes, index, wanted, channelCopies,
               channelShown]() mutable {
    const auto t0 = std::chrono::steady_clock::now();
    if (!window) {
      look.tf = tf.get();
      for (std::size_t k = 0; k < channelCopies->size(); ++k) {
        look.channels.push_back({static_cast<int>(k), &(*channelCopies)[k], channelShown[k]});
      }
    }
    if (map) {
      look.labels = map.get();
      look.labelTable = table.get();
    }
    std::array<SliceImage, 3> out;
    for (std::size_t p = 0; p < 3; ++p) {
      if (wanted[p].empty()) {
        continue;
      }
      out[p].rgba = toBytes(renderSlice(*volume, axes[p], index[p], look));
      out[p].width = axes[p].width;
      out[p].height = axes[p].height;
      out[p].key = wanted[p];
    }
    out[0].ms = msSince(t0);
    return out;
  };
  if (!options_.screenshot.empty()) {
    // A screenshot shows what was asked for in the frame it is taken: made here.
    std::promise<std::array<SliceImage, 3>> done;
    done.set_value(make());
    sliceJob_ = done.get_future();
  } else {
    sliceJob_ = std::async(std::launch::async, std::move(make));
  }
}

void App::drawSliceViews() {
  if (!slices_.fourViews || !doc_.volume) {
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  updateSliceImages();
  const bool free = !ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow) &&
                    !ImGui::IsAnyItemActive() && !dialogs_.dialog.isOpen();
  dragSliceWindow(free);
  std::optional<double> hoverValue;
  for (int p = 0; p < 3; ++p) {
    drawSlicePane(p);
    if (free) {
      if (const std::optional<double> v = sliceInput(p)) {
        hoverValue = v;
      }
    }
  }
  if (hoverValue) {
    editor_.probeMarker = hoverValue;
  } else if (!inspector_.active()) {
    editor_.probeMarker.reset();
    editor2D_.probePoint.reset();
  }
  drawPlaneOutlines();
  times_.sliceDrawMs = msSince(t0);
}

void App::drawSlicePane(int p) {
  const Volume& v = *doc_.volume;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  SlicePane& pane = panes_[static_cast<std::size_t>(p)];
  const ViewRect& r = slices_.panes[static_cast<std::size_t>(p)];
  const SliceAxes& ax = pane.axes;
  dl->AddRectFilled(ImVec2(r.x, r.y), ImVec2(r.x + r.w, r.y + r.h), IM_COL32(0, 0, 0, 255));
  // Square millimetres: the image keeps the voxels' physical aspect.
  const double mmW = ax.width * v.spacing[ax.right];
  const double mmH = ax.height * v.spacing[ax.up];
  const float margin = 18.0f;
  const auto scale =
      static_cast<float>(std::min((r.w - 2.0f * margin) / mmW, (r.h - 2.0f * margin) / mmH));
  pane.pixel = ImVec2(scale * static_cast<float>(v.spacing[ax.right]),
                      scale * static_cast<float>(v.spacing[ax.up]));
  const ImVec2 size(pane.pixel.x * static_cast<float>(ax.width),
                    pane.pixel.y * static_cast<float>(ax.height));
  pane.image0 = ImVec2(r.x + 0.5f * (r.w - size.x), r.y + 0.5f * (r.h - size.y));
  const ImVec2 image1(pane.image0.x + size.x, pane.image0.y + size.y);
  // The texture's first row is the image's bottom row (GL order): v runs from 1 to 0.
  // ImGui's OpenGL backend takes the GL texture's name as its id.
  dl->AddImage(reinterpret_cast<ImTextureID>(  // NOLINT(performance-no-int-to-ptr)
                   static_cast<std::uintptr_t>(pane.texture.id())),
               pane.image0, image1, ImVec2(0, 1), ImVec2(1, 0));
  // The cursor: lines through its voxel's centre, in the other planes' colours.
  const std::array<int, 2> c = slicePixel(ax, slices_.cursor);
  const float cx = pane.image0.x + (static_cast<float>(c[0]) + 0.5f) * pane.pixel.x;
  const float cy = pane.image0.y + (static_cast<float>(c[1]) + 0.5f) * pane.pixel.y;
  dl->AddLine(ImVec2(pane.image0.x, cy), ImVec2(image1.x, cy), IM_COL32(255, 255, 255, 150));
  dl->AddLine(ImVec2(cx, pane.image0.y), ImVec2(cx, image1.y), IM_COL32(255, 255, 255, 150));
  dl->AddRect(ImVec2(r.x, r.y), ImVec2(r.x + r.w, r.y + r.h), kPaneColours[p]);
  char title[96];
  std::snprintf(title, sizeof title, "%s %d / %d", kPaneNames[p], pane.index + 1, ax.count);
  dl->AddText(ImVec2(r.x + 6, r.y + 4), kPaneColours[p], title);
  if (slices_.grey) {
    // The grey window at the top right, clear of the orientation letter at the top's middle.
    std::snprintf(title, sizeof title, "W %.4g  L %.4g", slices_.windowWidth(),
                  slices_.windowCentre());
    dl->AddText(ImVec2(r.x + r.w - ImGui::CalcTextSize(title).x - 6, r.y + 4), kPaneColours[p],
                title);
  }
  // Orientation letters at the image's edges (docs/contract.md §2, §9).
  const ImU32 letter = IM_COL32(230, 230, 230, 230);
  const float lh = ImGui::GetTextLineHeight();
  const auto text = [&](const std::string& s, ImVec2 at) { dl->AddText(at, letter, s.c_str()); };
  const float midY = 0.5f * (pane.image0.y + image1.y) - 0.5f * lh;
  const float midX = 0.5f * (pane.image0.x + image1.x);
  text(ax.edges[0], ImVec2(pane.image0.x - ImGui::CalcTextSize(ax.edges[0].c_str()).x - 3, midY));
  text(ax.edges[1], ImVec2(image1.x + 3, midY));
  text(ax.edges[2],
       ImVec2(midX - 0.5f * ImGui::CalcTextSize(ax.edges[2].c_str()).x, pane.image0.y - lh - 1));
  text(ax.edges[3], ImVec2(midX - 0.5f * ImGui::CalcTextSize(ax.edges[3].c_str()).x, image1.y + 1));
}

std::optional<double> App::sliceInput(int p) {
  const Volume& v = *doc_.volume;
  const ImGuiIO& io = ImGui::GetIO();
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  SlicePane& pane = panes_[static_cast<std::size_t>(p)];
  const ViewRect& r = slices_.panes[static_cast<std::size_t>(p)];
  const SliceAxes& ax = pane.axes;
  const float lh = ImGui::GetTextLineHeight();
  const ImVec2 m = io.MousePos;
  if (!r.contains(m.x, m.y)) {
    return std::nullopt;
  }
  // The wheel (or Page Up / Page Down) steps through the slices; a click moves the cursor there;
  // Ctrl+click also pins the ray inspector on the 3D view's pixel through that point.
  int step = io.MouseWheel > 0.0f ? 1 : (io.MouseWheel < 0.0f ? -1 : 0);
  if (!io.WantTextInput) {
    step += ui::actionPressed(ui::Action::SliceNext) ? 1 : 0;
    step -= ui::actionPressed(ui::Action::SlicePrevious) ? 1 : 0;
  }
  if (step != 0) {
    slices_.stepCursor(ax.normal, step, ax.count);
    logSliceCursor();
  }
  const int px = static_cast<int>(std::floor((m.x - pane.image0.x) / pane.pixel.x));
  const int py = static_cast<int>(std::floor((m.y - pane.image0.y) / pane.pixel.y));
  if (px < 0 || py < 0 || px >= ax.width || py >= ax.height) {
    return std::nullopt;
  }
  const std::array<int, 3> voxel = sliceVoxel(ax, pane.index, px, py);
  const double value = v.value(voxel[0], voxel[1], voxel[2]);
  std::string readout;
  char line[160];
  std::snprintf(line, sizeof line, "voxel (%d, %d, %d)  value %.6g", voxel[0], voxel[1], voxel[2],
                value);
  readout = line;
  if (doc_.tf.usesGradient()) {
    const glm::dvec3 tc = (glm::dvec3(voxel[0], voxel[1], voxel[2]) + 0.5) /
                          glm::dvec3(v.dims[0], v.dims[1], v.dims[2]);
    const double g = glm::length(sampleGradient(v, tc));
    editor2D_.probePoint = glm::dvec2(value, g);
    std::snprintf(line, sizeof line, "  g %.4g per mm", g);
    readout += line;
  }
  if (doc_.labels) {
    const int id = doc_.labels->at(voxel[0], voxel[1], voxel[2]);
    const auto it = doc_.labelTable.entries.find(id);
    readout += "  label " + std::to_string(id) +
               (it != doc_.labelTable.entries.end() ? " " + it->second.name : "");
  }
  dl->AddText(ImVec2(r.x + 6, r.y + r.h - lh - 4), IM_COL32(255, 255, 255, 230), readout.c_str());
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    slices_.cursor = voxel;
    logSliceCursor();
    if (io.KeyCtrl) {
      pinThroughVoxel(voxel);
    }
  }
  return value;
}

void App::pinThroughVoxel(const std::array<int, 3>& voxel) {
  const Volume& v = *doc_.volume;
  // The voxel's centre in the box frame, projected into the 3D view.
  const glm::dvec3 extent = v.extent();
  glm::dvec3 q;
  for (int a = 0; a < 3; ++a) {
    q[a] = (voxel[static_cast<std::size_t>(a)] + 0.5) * v.spacing[a] - 0.5 * extent[a];
  }
  const CameraFrame frame =
      inBoxFrame(resolveCamera(doc_.camera, extent, std::max(1, static_cast<int>(view_.w)),
                               std::max(1, static_cast<int>(view_.h))),
                 v.boxToDisplay());
  double fx = 0.0;
  double fy = 0.0;
  if (frame.project(q, fx, fy)) {
    pinAt(view_.x + static_cast<float>(fx / frame.width) * view_.w,
          view_.y + view_.h - static_cast<float>(fy / frame.height) * view_.h);
  }
}

void App::drawPlaneOutlines() {
  const Volume& v = *doc_.volume;
  const CameraFrame frame =
      inBoxFrame(resolveCamera(doc_.camera, v.extent(), std::max(1, static_cast<int>(view_.w)),
                               std::max(1, static_cast<int>(view_.h))),
                 v.boxToDisplay());
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  dl->PushClipRect(ImVec2(view_.x, view_.y), ImVec2(view_.x + view_.w, view_.y + view_.h));
  for (int p = 0; p < 3; ++p) {
    const SlicePane& pane = panes_[static_cast<std::size_t>(p)];
    const std::array<glm::dvec3, 4> corners = sliceOutline(v, pane.axes, pane.index);
    ImVec2 pts[4];
    bool ok = true;
    for (int k = 0; k < 4; ++k) {
      double fx = 0.0;
      double fy = 0.0;
      ok = ok && frame.project(corners[static_cast<std::size_t>(k)], fx, fy);
      pts[k] = ImVec2(view_.x + static_cast<float>(fx / frame.width) * view_.w,
                      view_.y + view_.h - static_cast<float>(fy / frame.height) * view_.h);
    }
    if (ok) {
      dl->AddPolyline(pts, 4, kPaneColours[p], ImDrawFlags_Closed, 1.5f);
    }
  }
  dl->PopClipRect();
}

}  // namespace tfs::app
