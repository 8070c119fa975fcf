// Loading a volume off the UI thread; see background_load.h.
#include "app/background_load.h"

namespace tfs::app {

namespace {
bool ready(const std::future<LoadedVolume>& f) {
  return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}
}  // namespace

BackgroundLoad::~BackgroundLoad() {
  cancel();
  for (auto& j : abandoned_) {
    j.control->cancel = true;
  }
  // std::async futures wait for their worker when destroyed; the workers see the cancel soon.
}

void BackgroundLoad::start(const std::string& spec, const std::optional<RawSpec>& raw,
                           const std::optional<glm::dvec3>& spacing) {
  if (current_) {
    current_->control->cancel = true;
    abandoned_.push_back(std::move(*current_));
    current_.reset();
  }
  Job job;
  job.spec = spec;
  job.raw = raw;
  job.control = std::make_shared<LoadControl>();
  job.started = std::chrono::steady_clock::now();
  auto control = job.control;
  const auto started = job.started;
  LoadOptions options = options_;
  options.spacing = spacing;
  job.result =
      std::async(std::launch::async, [spec, raw, control, started, prepare = prepare_, options] {
        LoadedVolume out;
        // A series opens at step 0; the window plays the rest (docs/contract.md §13).
        OpenedVolume opened = openVolume(spec, raw, control.get(), options);
        out.series = std::move(opened.series);
        out.volume = std::move(opened.first);
        out.raw = raw;
        out.spacing = options.spacing;
        out.histogram = computeHistogram(out.volume, 512);
        out.blocks = computeBlockRanges(out.volume);
        out.joint = computeJointHistogram(out.volume, 256, 128, out.blocks.gradientMax);
        if (control->cancel) {
          throw LoadCancelled();  // stop before the upload
        }
        if (prepare) {
          prepare(out);
        }
        out.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return out;
      });
  current_ = std::move(job);
  reapAbandoned();
}

void BackgroundLoad::cancel() {
  if (current_) {
    current_->control->cancel = true;
  }
}

const std::string& BackgroundLoad::spec() const {
  static const std::string kNone;
  return current_ ? current_->spec : kNone;
}

float BackgroundLoad::progress() const { return current_ ? current_->control->progress.load() : 0; }

void BackgroundLoad::reapAbandoned() {
  std::erase_if(abandoned_, [](const Job& j) { return ready(j.result); });
}

std::optional<LoadedVolume> BackgroundLoad::poll() {
  reapAbandoned();
  if (!current_ || !ready(current_->result)) {
    return std::nullopt;
  }
  Job job = std::move(*current_);
  current_.reset();
  return job.result.get();  // rethrows the worker's exception
}

}  // namespace tfs::app
