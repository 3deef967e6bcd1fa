#include "views/import_dialog.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace somod::modeler {

ImportDialog::ImportDialog(std::shared_ptr<const runtime::MeshFile> file, QWidget* parent)
    : QDialog(parent), file_(std::move(file)), list_(new QTreeWidget(this)) {
  setWindowTitle(tr("Import geometry"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(
      tr("<b>%1</b>: %2 triangles. Each checked node becomes a part (a node includes its "
         "children's geometry).")
          .arg(QFileInfo(QString::fromStdString(file_->path())).fileName())
          .arg(file_->whole().triangleCount()),
      this));
  list_->setHeaderLabels({tr("Node"), tr("Triangles"), tr("Parent")});
  list_->setRootIsDecorated(false);
  auto* whole = new QTreeWidgetItem(
      list_,
      {tr("(whole file as one part)"), QString::number(file_->whole().triangleCount()), QString()});
  whole->setData(0, Qt::UserRole, QString());
  whole->setCheckState(0, file_->nodes().empty() ? Qt::Checked : Qt::Unchecked);
  for (const runtime::MeshNode& n : file_->nodes()) {
    auto* item = new QTreeWidgetItem(
        list_, {QString::fromStdString(n.name), QString::number(n.mesh.triangleCount()),
                QString::fromStdString(n.parent)});
    item->setData(0, Qt::UserRole, QString::fromStdString(n.name));
    // Leaves by default: checking a node and its parent would import geometry twice.
    bool leaf = true;
    for (const runtime::MeshNode& m : file_->nodes()) leaf = leaf && m.parent != n.name;
    item->setCheckState(0, leaf ? Qt::Checked : Qt::Unchecked);
  }
  list_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  layout->addWidget(list_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(520, 420);
}

QStringList ImportDialog::chosenNodes() const {
  QStringList out;
  for (int i = 0; i < list_->topLevelItemCount(); ++i) {
    const QTreeWidgetItem* item = list_->topLevelItem(i);
    if (item->checkState(0) == Qt::Checked) out << item->data(0, Qt::UserRole).toString();
  }
  return out;
}

void ImportDialog::setChosen(const QStringList& nodes) {
  for (int i = 0; i < list_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = list_->topLevelItem(i);
    item->setCheckState(
        0, nodes.contains(item->data(0, Qt::UserRole).toString()) ? Qt::Checked : Qt::Unchecked);
  }
}

}  // namespace somod::modeler
