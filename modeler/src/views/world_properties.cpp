#include "views/world_properties.h"

#include "views/property_forms_logic.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "commands/world_edits.h"
#include "preview/preview_world.h"
#include "somod/formats/io.h"

namespace somod::modeler {

namespace {

QDoubleSpinBox* spin(double value, double lo, double hi, int decimals, const QString& suffix) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setKeyboardTracking(false);
  s->setValue(value);
  return s;
}

QLineEdit* line(const std::string& text) {
  return new QLineEdit(QString::fromStdString(text));
}

}  // namespace

std::optional<formats::Value> parseVariableValue(const formats::Variable& v, const QString& text,
                                                 bool* ok, QString* why) {
  *ok = true;
  if (text.trimmed().isEmpty()) return std::nullopt;  // no override
  // The object editor's parser of initial values, so both say the same about the same text.
  std::optional<formats::Value> value = parseVariableValue(v, text.toStdString(), why);
  *ok = value.has_value();
  return value;
}

WorldProperties::WorldProperties(WorldDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  connect(document, &WorldDocument::currentItemChanged, this, &WorldProperties::rebuild);
  connect(document, &WorldDocument::worldChanged, this, [this] {
    if (!applying_) rebuild();
  });
  rebuild();
}

void WorldProperties::rebuild() {
  // Later: rebuild may run inside a signal of a field of the old form.
  if (form_) {
    form_->hide();
    form_->deleteLater();
  }
  form_ = new QWidget(this);
  variables_ = nullptr;
  layout()->addWidget(form_);
  const WorldItem item = document_->currentItem();
  if (item.kind == WorldItem::Kind::Instance)
    buildInstance(item.index);
  else if (item.kind == WorldItem::Kind::Agent)
    buildAgent(item.index);
  else
    (new QVBoxLayout(form_))->addWidget(new QLabel(tr("Select an object or an agent."), form_));
}

void WorldProperties::buildInstance(int index) {
  const formats::ObjectInstance& o = document_->world().objects.at(std::size_t(index));
  auto* form = new QFormLayout(form_);
  auto edit = [this, index](const QString& field, auto change) {
    applying_ = true;
    editInstance(document_, index, field, change);
    applying_ = false;
  };
  QLineEdit* name = line(o.name);
  form->addRow(tr("Name"), name);
  connect(name, &QLineEdit::editingFinished, this, [edit, name] {
    edit("name", [&](formats::ObjectInstance& x) { x.name = name->text().toStdString(); });
  });
  QLineEdit* file = line(o.file);
  form->addRow(tr("Object file"), file);
  connect(file, &QLineEdit::editingFinished, this, [this, edit, file] {
    edit("file", [&](formats::ObjectInstance& x) { x.file = file->text().toStdString(); });
    rebuild();  // other variables
  });
  static const char* const kAxes[] = {"x", "y", "z"};
  static const char* const kAngles[] = {"roll", "pitch", "yaw"};
  for (int k = 0; k < 3; ++k) {
    QDoubleSpinBox* s = spin(o.pose.translation[k], -1000, 1000, 3, tr(" m"));
    form->addRow(tr("Position %1").arg(kAxes[k]), s);
    connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [edit, k](double v) {
      edit(QStringLiteral("position %1").arg(kAxes[k]),
           [&](formats::ObjectInstance& x) { x.pose.translation[k] = v; });
    });
  }
  for (int k = 0; k < 3; ++k) {
    QDoubleSpinBox* s = spin(o.pose.rpy[k] * kDegrees, -360, 360, 1, tr(" °"));
    form->addRow(tr("Rotation %1").arg(kAngles[k]), s);
    connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [edit, k](double v) {
      edit(QString::fromLatin1(kAngles[k]),
           [&](formats::ObjectInstance& x) { x.pose.rpy[k] = v / kDegrees; });
    });
  }
  // The object's variables, with the world's overrides of their initial values.
  const std::string path =
      (std::filesystem::path(document_->baseDirectory().toStdString()) / o.file)
          .lexically_normal()
          .string();
  const formats::ObjectRead read = formats::readObjectFile(path);
  variables_ = new QTableWidget(0, 3, form_);
  variables_->setHorizontalHeaderLabels({tr("Variable"), tr("Initial"), tr("Override")});
  variables_->horizontalHeader()->setStretchLastSection(true);
  variables_->verticalHeader()->hide();
  if (read.object) {
    for (const formats::Variable& v : read.object->variables) {
      const int row = variables_->rowCount();
      variables_->insertRow(row);
      auto* n = new QTableWidgetItem(QString::fromStdString(v.name));
      n->setFlags(Qt::ItemIsEnabled);
      n->setToolTip(QString::fromLatin1(formats::varTypeName(v.type)));
      auto* initial = new QTableWidgetItem(QString::fromStdString(formats::valueToText(v.initial)));
      initial->setFlags(Qt::ItemIsEnabled);
      QString override;
      for (const auto& [variable, value] : o.variables)
        if (variable == v.name) override = QString::fromStdString(formats::valueToText(value));
      variables_->setItem(row, 0, n);
      variables_->setItem(row, 1, initial);
      variables_->setItem(row, 2, new QTableWidgetItem(override));
    }
  } else {
    form->addRow(new QLabel(tr("<span style='color:#b00'>%1 cannot be read</span>")
                                .arg(QString::fromStdString(o.file).toHtmlEscaped())));
  }
  form->addRow(tr("Variables"), variables_);
  connect(variables_, &QTableWidget::itemChanged, this, [this, index](QTableWidgetItem* cell) {
    if (cell->column() == 2) overrideEdited(index, cell->row(), cell->text());
  });
}

void WorldProperties::overrideEdited(int index, int row, const QString& text) {
  const formats::ObjectInstance& o = document_->world().objects.at(std::size_t(index));
  const std::string path =
      (std::filesystem::path(document_->baseDirectory().toStdString()) / o.file)
          .lexically_normal()
          .string();
  const formats::ObjectRead read = formats::readObjectFile(path);
  if (!read.object || row >= int(read.object->variables.size())) return;
  const formats::Variable& v = read.object->variables[std::size_t(row)];
  bool ok = false;
  QString why;
  const std::optional<formats::Value> value = parseVariableValue(v, text, &ok, &why);
  QTableWidgetItem* cell = variables_->item(row, 2);
  if (!ok) {
    const QSignalBlocker block(variables_);
    cell->setBackground(QColor(0xff, 0xd0, 0xd0));
    cell->setToolTip(why);
    return;
  }
  applying_ = true;
  editInstance(document_, index,
               QStringLiteral("override of %1").arg(QString::fromStdString(v.name)),
               [&](formats::ObjectInstance& x) {
                 auto& list = x.variables;
                 list.erase(std::remove_if(list.begin(), list.end(),
                                           [&](const auto& p) { return p.first == v.name; }),
                            list.end());
                 if (value) list.emplace_back(v.name, *value);
               });
  applying_ = false;
  const QSignalBlocker block(variables_);
  cell->setBackground(QBrush());
  cell->setToolTip(QString());
}

void WorldProperties::buildAgent(int index) {
  const formats::AgentSpec& a = document_->world().agents.at(std::size_t(index));
  auto* form = new QFormLayout(form_);
  auto edit = [this, index](const QString& field, auto change) {
    applying_ = true;
    editAgent(document_, index, field, change);
    applying_ = false;
  };
  QLineEdit* name = line(a.name);
  form->addRow(tr("Name"), name);
  connect(name, &QLineEdit::editingFinished, this, [edit, name] {
    edit("name", [&](formats::AgentSpec& x) { x.name = name->text().toStdString(); });
  });
  auto* body = new QComboBox;
  for (const std::string& p : bodyPresetNames()) body->addItem(QString::fromStdString(p));
  if (a.body.is_string()) {
    body->setCurrentText(QString::fromStdString(a.body.get<std::string>()));
  } else {
    body->addItem(tr("custom (as in the file)"));
    body->setCurrentIndex(body->count() - 1);
  }
  form->addRow(tr("Body"), body);
  connect(body, QOverload<int>::of(&QComboBox::activated), this, [edit, body](int i) {
    if (i >= int(bodyPresetNames().size())) return;
    edit("body", [&](formats::AgentSpec& x) { x.body = body->itemText(i).toStdString(); });
  });
  const double pose[] = {a.pose.translation.x(), a.pose.translation.y(), a.pose.rpy.z() * kDegrees};
  static const char* const kPose[] = {"start x", "start y", "heading"};
  for (int k = 0; k < 3; ++k) {
    QDoubleSpinBox* s =
        k < 2 ? spin(pose[k], -1000, 1000, 3, tr(" m")) : spin(pose[k], -360, 360, 1, tr(" °"));
    form->addRow(tr(kPose[k]), s);
    connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [edit, k](double v) {
      edit(QString::fromLatin1(kPose[k]), [&](formats::AgentSpec& x) {
        if (k < 2)
          x.pose.translation[k] = v;
        else
          x.pose.rpy.z() = v / kDegrees;
      });
    });
  }
  const formats::PerceptionSettings& p = a.perception;
  auto choice = [&](const QString& label, const QStringList& items, const std::string& value,
                    std::string formats::PerceptionSettings::*member) {
    auto* c = new QComboBox;
    c->addItems(items);
    c->setCurrentText(QString::fromStdString(value));
    form->addRow(label, c);
    connect(c, QOverload<int>::of(&QComboBox::activated), this, [edit, c, label, member](int i) {
      edit(label,
           [&](formats::AgentSpec& x) { x.perception.*member = c->itemText(i).toStdString(); });
    });
  };
  choice(tr("Perceiver"), {"retina", "oracle"}, p.perceiver,
         &formats::PerceptionSettings::perceiver);
  choice(tr("Retina"), {"1d", "2d"}, p.retina, &formats::PerceptionSettings::retina);
  struct Field {
    QString label;
    double formats::PerceptionSettings::*member;
    double lo, hi, scale;
    int decimals;
    QString suffix;
  };
  const Field fields[] = {
      {tr("Field of view"), &formats::PerceptionSettings::fieldOfView, 1, 179, kDegrees, 1,
       tr(" °")},
      {tr("Range"), &formats::PerceptionSettings::range, 0.1, 100, 1, 2, tr(" m")},
      {tr("Retina noise"), &formats::PerceptionSettings::noise, 0, 1, 1, 3, QString()},
      {tr("Confidence"), &formats::PerceptionSettings::confidence, 0, 1, 1, 2, QString()},
      {tr("Odometry noise"), &formats::PerceptionSettings::odometryNoise, 0, 1, 1, 3, tr(" m/m")},
      {tr("Memory"), &formats::PerceptionSettings::memory, 0.01, 3600, 1, 2, tr(" s")},
      {tr("Refresh"), &formats::PerceptionSettings::refresh, 0.01, 3600, 1, 2, tr(" s")},
      {tr("Saccade interval"), &formats::PerceptionSettings::saccadeInterval, 0, 60, 1, 2,
       tr(" s")}};
  for (const Field& f : fields) {
    QDoubleSpinBox* s = spin(p.*(f.member) * f.scale, f.lo, f.hi, f.decimals, f.suffix);
    s->setAccessibleName(f.label);
    form->addRow(f.label, s);
    connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [edit, f](double v) {
      edit(f.label, [&](formats::AgentSpec& x) { x.perception.*(f.member) = v / f.scale; });
    });
  }
  for (int k = 0; k < 2; ++k) {
    auto* s = new QSpinBox;
    s->setRange(1, 4096);
    s->setSuffix(tr(" px"));
    s->setKeyboardTracking(false);
    s->setValue(k == 0 ? p.width : p.height);
    form->addRow(k == 0 ? tr("Retina width") : tr("Retina height"), s);
    connect(s, QOverload<int>::of(&QSpinBox::valueChanged), this, [edit, k](int v) {
      edit(k == 0 ? "retina width" : "retina height",
           [&](formats::AgentSpec& x) { (k == 0 ? x.perception.width : x.perception.height) = v; });
    });
  }
  QLineEdit* mission = line(a.mission);
  form->addRow(tr("Mission file"), mission);
  connect(mission, &QLineEdit::editingFinished, this, [edit, mission] {
    edit("mission", [&](formats::AgentSpec& x) { x.mission = mission->text().toStdString(); });
  });
}

}  // namespace somod::modeler
