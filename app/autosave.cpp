#include "app/autosave.h"

#include <sys/types.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>
#include <fstream>
#include <iterator>
#include <regex>

#include "app/user_folders.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/tf/preset_io.h"

namespace tfs::app {
namespace fs = std::filesystem;

fs::path autosaveDir() { return configDir() / "autosave"; }

fs::path autosavePath(long pid) {
  return autosaveDir() / ("session-" + std::to_string(pid) + ".scene.json");
}

fs::path autosaveAnimationPath(const fs::path& sceneFile) {
  std::string name = sceneFile.filename().string();
  const std::string scene = ".scene.json";
  if (name.size() > scene.size() &&
      name.compare(name.size() - scene.size(), scene.size(), scene) == 0) {
    name.resize(name.size() - scene.size());
  }
  return sceneFile.parent_path() / (name + ".animation.json");
}

namespace {
/// Whether `pid` is a running TF Studio: alive (not a zombie, which a killed process is until
/// its parent reaps it) and named tfstudio (a pid reused by another program does not count).
bool processRuns(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) {
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
  }
  const std::string line((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t open = line.find('(');
  const std::size_t close = line.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close + 2 >= line.size()) {
    return false;
  }
  const char state = line[close + 2];
  return line.substr(open + 1, close - open - 1) == "tfstudio" && state != 'Z' && state != 'X';
}
}  // namespace

std::optional<CrashedSession> findCrashedSession() {
  std::error_code ec;
  std::optional<CrashedSession> newest;
  fs::file_time_type newestTime{};
  // A process id has at most 7 digits (pid_max <= 2^22): longer names are not ours.
  static const std::regex name(R"(session-(\d{1,9})\.scene\.json)");
  for (fs::directory_iterator it(autosaveDir(), ec), end; !ec && it != end; it.increment(ec)) {
    std::smatch m;
    const std::string file = it->path().filename().string();
    if (!std::regex_match(file, m, name)) {
      continue;
    }
    long long pid = 0;
    if (!detail::parseLongLong(m[1].str(), pid) || pid < 1) {
      continue;
    }
    std::error_code timeEc;
    const fs::file_time_type t = fs::last_write_time(it->path(), timeEc);
    if (timeEc || processRuns(pid) || (newest && t <= newestTime)) {
      continue;
    }
    newestTime = t;
    CrashedSession s;
    s.file = it->path();
    s.pid = static_cast<long>(pid);
    const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
        t - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
    const std::time_t tt = std::chrono::system_clock::to_time_t(sys);
    char buf[32] = {};
    std::tm local{};
    localtime_r(&tt, &local);
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", &local);
    s.when = buf;
    if (fs::exists(autosaveAnimationPath(s.file), timeEc)) {
      s.animation = autosaveAnimationPath(s.file);
    }
    newest = s;
  }
  return newest;
}

bool Autosaver::tick(double now, const std::string& snapshot) {
  if (snapshot != seen_) {
    seen_ = snapshot;
    seenSince_ = now;
  }
  if (seen_ == written_ || now - seenSince_ < settle_) {
    return false;
  }
  if (seen_.empty()) {
    remove();
    return true;
  }
  std::error_code ec;
  fs::create_directories(file_.parent_path(), ec);
  writeFileAtomically(file_.string(), seen_);
  written_ = seen_;
  return true;
}

void Autosaver::remove() {
  std::error_code ec;
  fs::remove(file_, ec);
  written_.clear();
}

}  // namespace tfs::app
