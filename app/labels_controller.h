// The label map's controller: opening a map (and its table) onto the volume on show, closing it,
// what a newly landed volume does to it, a table loaded over the one on show (one undo step), and
// labels asked for before their volume lands. It counts the changes that the views and the
// probe key on. It knows nothing of windows or GL: App hands the map and table to the caster and
// draws the Labels tab (Document::toScene saves the labels), and tests drive it without a display.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "app/document.h"
#include "ui/labels_panel.h"

namespace tfs::app {

class LabelsController {
 public:
  /// Opens the map at `path` on the document's volume, with `table` (else the table file
  /// `tablePath`, else distinct colours) completed for its ids. Throws (naming the file) when
  /// there is no volume or the map or table is bad; the labels on show then stay. Returns the
  /// status line's word on it.
  std::string open(Document& doc, const std::string& path, const std::string& tablePath,
                   const std::optional<LabelTable>& table, LabelMode mode);
  void close(Document& doc);
  /// Loads the table file at `path` over the one on show (one undo step); throws when it is bad
  /// or no map is open, and the table on show stays.
  void loadTable(Document& doc, const std::string& path);

  /// What a volume that landed does to the labels.
  enum class AfterLoad {
    OpenPending,  ///< labels asked for (--labels, a scene, the last session) open now: `pending`
    Close,        ///< a volume of another source: the labels on show go
    Keep,         ///< the same source again: the caster takes the map again
    None,         ///< no labels either way
  };
  AfterLoad afterLoad(const Document& doc, bool anotherSource) const;

  /// After any change of the labels (map, table, mode): what the views and probe key on.
  void changed() { ++version_; }
  std::uint64_t version() const { return version_; }

  ui::LabelsPanelState panel;
  /// Labels to open once the volume now loading lands (--labels, a scene, the last session).
  std::optional<SceneLabels> pending;

 private:
  std::uint64_t version_ = 0;
};

}  // namespace tfs::app
