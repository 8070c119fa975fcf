// Undo/redo history of transfer-function edits: snapshots taken when an edit gesture ends.
#pragma once

#include <cstddef>
#include <vector>

#include "renderer/tf/transfer_function.h"

namespace tfs::ui {

class TfHistory {
 public:
  explicit TfHistory(std::size_t limit = 200) : limit_(limit < 2 ? 2 : limit) {}

  /// Forgets everything; `tf` becomes the only state (after loading a preset or a volume).
  void reset(const TransferFunction& tf);
  /// Records `tf` as the state after a finished edit; drops the redo branch. No-op when `tf`
  /// equals the current state.
  void commit(const TransferFunction& tf);
  bool canUndo() const { return index_ > 0; }
  bool canRedo() const { return index_ + 1 < states_.size(); }
  /// Steps back (forward); writes the state into `tf` and marks it changed. False at the end.
  bool undo(TransferFunction& tf);
  bool redo(TransferFunction& tf);
  std::size_t size() const { return states_.size(); }
  std::size_t limit() const { return limit_; }

 private:
  std::vector<TransferFunction> states_;
  std::size_t index_ = 0;
  std::size_t limit_;
};

}  // namespace tfs::ui
