#include "widgets/ClassVisibilityActions.h"

#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "widgets/CloudView.h"
#include "translations/ClassNameTranslation.h"

#include <QAction>
#include <bitset>

namespace trestle::widgets
{

ClassVisibilityActions::ClassVisibilityActions(CloudView* view, QObject* parent)
  : QObject(parent)
  , view_(view)
{
  showAll_ = new QAction(tr("Show &all classes"), this);
  showAll_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F12));
  showAll_->setToolTip(tr("Draw the points of every class (Shift+F12)"));
  connect(showAll_, &QAction::triggered, this, &ClassVisibilityActions::showAll);
  // Hidden classes may change elsewhere too (the app, a project being opened).
  connect(view, &CloudView::hiddenClassesChanged, this, &ClassVisibilityActions::refresh);
  setSchema(view->schema());
}

void ClassVisibilityActions::setSchema(const ClassSchema& schema)
{
  qDeleteAll(toggles_);
  qDeleteAll(solos_);
  toggles_.clear();
  solos_.clear();
  std::vector<std::uint8_t> ids;
  for (std::size_t k = 0; k < schema.classes().size() && k < 4; ++k)
    ids.push_back(schema.classes()[k].id);
  ids.push_back(kUnlabelled);
  for (std::size_t k = 0; k < ids.size(); ++k)
  {
    const std::uint8_t id = ids[k];
    const QString name = translatedClassName(schema.label(id));
    const int key = Qt::Key_F1 + static_cast<int>(k);

    auto* toggle = new QAction(tr("Show \"%1\"").arg(name), this);
    toggle->setCheckable(true);
    toggle->setShortcut(QKeySequence(Qt::SHIFT | key));
    toggle->setToolTip(
      tr("Show or hide the points of \"%1\" (%2)")
        .arg(name, QKeySequence(Qt::SHIFT | key).toString(QKeySequence::NativeText)));
    toggle->setData(id);
    connect(toggle,
            &QAction::toggled,
            this,
            [this, id](bool shown)
            {
              std::bitset<256> hidden = view_->hiddenClasses();
              if (hidden[id] == !shown)
                return;
              hidden[id] = !shown;
              view_->setHiddenClasses(hidden);
            });
    toggles_ << toggle;

    auto* soloAction = new QAction(tr("Only \"%1\"").arg(name), this);
    soloAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | key));
    soloAction->setToolTip(
      tr("Show only the points of \"%1\"; again to show all (%2)")
        .arg(name, QKeySequence(Qt::CTRL | Qt::SHIFT | key).toString(QKeySequence::NativeText)));
    connect(soloAction, &QAction::triggered, this, [this, id] { solo(id); });
    solos_ << soloAction;
  }
  refresh();
  Q_EMIT actionsChanged();
}

QList<QAction*> ClassVisibilityActions::actions() const
{
  QList<QAction*> all = toggles_;
  all << solos_ << showAll_;
  return all;
}

void ClassVisibilityActions::solo(std::uint8_t classId)
{
  std::bitset<256> alone;
  alone.set();
  alone[classId] = false;
  view_->setHiddenClasses(view_->hiddenClasses() == alone ? std::bitset<256>() : alone);
  refresh();
}

void ClassVisibilityActions::showAll()
{
  view_->setHiddenClasses({});
  refresh();
}

void ClassVisibilityActions::refresh()
{
  const std::bitset<256> hidden = view_->hiddenClasses();
  for (QAction* toggle : toggles_)
  {
    const QSignalBlocker block(toggle);
    toggle->setChecked(!hidden[toggle->data().toUInt()]);
  }
}

} // namespace trestle::widgets
