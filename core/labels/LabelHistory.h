#pragma once
// Applies label edits to a cloud's class column and keeps an unlimited undo/redo history.
// Observers (the project journal, the review panel) hear about every change as it happens.

#include "core/labels/LabelEdit.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace trestle
{

class LabelHistory
{
public:
  enum class Event
  {
    Applied, ///< a new edit was committed (and any redo stack dropped)
    Undone,
    Redone
  };
  using Observer = std::function<void(Event, const LabelEdit&)>;

  /// `labels` is the class column of a cloud of `size` points; it must outlive the history.
  LabelHistory(std::uint8_t* labels, std::size_t size);

  /// Paints `newClass` onto `points` (any order, duplicates allowed). Points already of that
  /// class are left alone, and with `onlyFrom` so is every point whose class is not *onlyFrom.
  /// Returns the committed edit, or null when nothing changed (no history entry then).
  const LabelEdit* paint(std::vector<std::uint32_t> points, std::uint8_t newClass, int level,
    std::optional<std::uint8_t> onlyFrom = std::nullopt);

  /// Reverts the latest applied edit; null when there is none.
  const LabelEdit* undo();
  /// Re-applies the latest undone edit; null when there is none.
  const LabelEdit* redo();
  bool canUndo() const noexcept { return applied_ > 0; }
  bool canRedo() const noexcept { return applied_ < edits_.size(); }

  /// All edits: [0, appliedCount()) are applied, the rest form the redo stack.
  const std::vector<LabelEdit>& edits() const noexcept { return edits_; }
  std::size_t appliedCount() const noexcept { return applied_; }
  std::uint64_t nextId() const noexcept { return nextId_; }

  /// Installs a history read back from a project. The class column must already hold the
  /// result of the applied edits.
  void restore(std::vector<LabelEdit> edits, std::size_t applied);

  void setObserver(Observer observer) { observer_ = std::move(observer); }

private:
  void notify(Event event, const LabelEdit& edit) const;

  std::uint8_t* labels_;
  std::size_t size_;
  std::vector<LabelEdit> edits_;
  std::size_t applied_ = 0;
  std::uint64_t nextId_ = 1;
  Observer observer_;
};

} // namespace trestle
