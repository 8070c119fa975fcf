// Undo/redo history.
#include "ui/tf_history.h"

namespace tfs::ui {

void TfHistory::reset(const TransferFunction& tf) {
  states_.assign(1, tf);
  index_ = 0;
}

void TfHistory::commit(const TransferFunction& tf) {
  if (states_.empty()) {
    reset(tf);
    return;
  }
  if (states_[index_].sameContent(tf)) {
    return;
  }
  states_.resize(index_ + 1);
  states_.push_back(tf);
  if (states_.size() > limit_) {
    states_.erase(states_.begin());
  }
  index_ = states_.size() - 1;
}

bool TfHistory::undo(TransferFunction& tf) {
  if (!canUndo()) {
    return false;
  }
  --index_;
  tf = states_[index_];
  tf.markChanged();
  return true;
}

bool TfHistory::redo(TransferFunction& tf) {
  if (!canRedo()) {
    return false;
  }
  ++index_;
  tf = states_[index_];
  tf.markChanged();
  return true;
}

}  // namespace tfs::ui
