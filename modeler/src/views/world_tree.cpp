#include "views/world_tree.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QMenu>
#include <QPushButton>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "commands/world_edits.h"
#include "preview/preview_world.h"

namespace somod::modeler {

namespace {

constexpr int kItemRole = Qt::UserRole + 1;

QString bodyName(const formats::Json& body) {
  if (body.is_string()) return QString::fromStdString(body.get<std::string>());
  if (body.is_object() && body.contains("preset") && body["preset"].is_string())
    return QString::fromStdString(body["preset"].get<std::string>()) + QObject::tr(" (modified)");
  return QObject::tr("custom body");
}

}  // namespace

WorldTree::WorldTree(WorldDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), tree_(new QTreeWidget(this)) {
  tree_->setColumnCount(2);
  tree_->setHeaderLabels({tr("Name"), tr("What")});
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  auto* addObject = new QPushButton(tr("Place object…"), this);
  auto* addAgent = new QToolButton(this);
  addAgent->setText(tr("Add agent"));
  addAgent->setPopupMode(QToolButton::InstantPopup);
  auto* presets = new QMenu(addAgent);
  for (const std::string& preset : bodyPresetNames()) {
    const QString name = QString::fromStdString(preset);
    presets->addAction(name, this, [this, name] { emit addAgentRequested(name); });
  }
  addAgent->setMenu(presets);
  auto* remove = new QPushButton(tr("Remove"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(addObject);
  buttons->addWidget(addAgent);
  buttons->addWidget(remove);
  buttons->addStretch();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(tree_);
  layout->addLayout(buttons);
  connect(addObject, &QPushButton::clicked, this, &WorldTree::addObjectRequested);
  connect(remove, &QPushButton::clicked, this,
          [this] { removeWorldItem(document_, document_->currentItem()); });
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (updating_) return;
    const QVariant v = item ? item->data(0, kItemRole) : QVariant();
    if (!v.isValid()) return document_->setCurrentItem({});
    const QPoint p = v.toPoint();
    document_->setCurrentItem({WorldItem::Kind(p.x()), p.y()});
  });
  connect(document, &WorldDocument::worldChanged, this, &WorldTree::rebuild);
  connect(document, &WorldDocument::currentItemChanged, this, &WorldTree::select);
  rebuild();
}

int WorldTree::rowCount(WorldItem::Kind kind) const {
  return kind == WorldItem::Kind::Instance ? objects_->childCount() : agents_->childCount();
}

void WorldTree::rebuild() {
  updating_ = true;
  tree_->clear();
  const formats::WorldSpec& w = document_->world();
  objects_ = new QTreeWidgetItem(tree_, {tr("Objects"), QString::number(w.objects.size())});
  agents_ = new QTreeWidgetItem(tree_, {tr("Agents"), QString::number(w.agents.size())});
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    const formats::ObjectInstance& o = w.objects[i];
    auto* item = new QTreeWidgetItem(
        objects_, {QString::fromStdString(o.name), QString::fromStdString(o.file)});
    item->setData(0, kItemRole, QPoint(int(WorldItem::Kind::Instance), int(i)));
  }
  for (std::size_t i = 0; i < w.agents.size(); ++i) {
    const formats::AgentSpec& a = w.agents[i];
    auto* item = new QTreeWidgetItem(
        agents_, {QString::fromStdString(a.name),
                  bodyName(a.body) + ", " + QString::fromStdString(a.perception.perceiver)});
    item->setData(0, kItemRole, QPoint(int(WorldItem::Kind::Agent), int(i)));
  }
  tree_->expandAll();
  updating_ = false;
  select(document_->currentItem());
}

void WorldTree::select(WorldItem item) {
  updating_ = true;
  QTreeWidgetItem* parent = item.kind == WorldItem::Kind::Instance ? objects_
                            : item.kind == WorldItem::Kind::Agent  ? agents_
                                                                   : nullptr;
  QTreeWidgetItem* row =
      parent && item.index < parent->childCount() ? parent->child(item.index) : nullptr;
  tree_->setCurrentItem(row);
  if (!row) tree_->clearSelection();
  updating_ = false;
}

}  // namespace somod::modeler
