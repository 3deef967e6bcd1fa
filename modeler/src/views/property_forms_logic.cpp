#include "views/property_forms_logic.h"

#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "commands/rename_item.h"
#include "somod/formats/behaviour_text.h"

namespace somod::modeler {

namespace {

using formats::Command;
using formats::Variable;

/// A table with add/remove buttons; rows are read back whole on every edit.
struct EditableTable {
  QWidget* widget;
  QTableWidget* table;
};

EditableTable makeTable(QWidget* parent, const QStringList& headers, std::function<void()> add,
                        std::function<void(int)> remove) {
  auto* box = new QWidget(parent);
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* table = new QTableWidget(0, headers.size(), box);
  table->setHorizontalHeaderLabels(headers);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table->verticalHeader()->hide();
  table->setMinimumHeight(90);
  table->setMaximumHeight(160);
  layout->addWidget(table);
  auto* buttons = new QHBoxLayout;
  auto* plus = new QPushButton(QObject::tr("Add"), box);
  auto* minus = new QPushButton(QObject::tr("Remove"), box);
  buttons->addWidget(plus);
  buttons->addWidget(minus);
  buttons->addStretch();
  layout->addLayout(buttons);
  QObject::connect(plus, &QPushButton::clicked, box, add);
  QObject::connect(minus, &QPushButton::clicked, box, [table, remove] {
    if (table->currentRow() >= 0) remove(table->currentRow());
  });
  return {box, table};
}

QString cell(QTableWidget* t, int row, int column) {
  const QTableWidgetItem* item = t->item(row, column);
  return item ? item->text().trimmed() : QString();
}

void setRow(QTableWidget* t, int row, const QStringList& values) {
  for (int c = 0; c < values.size(); ++c) t->setItem(row, c, new QTableWidgetItem(values[c]));
}

QString number(double v) {
  return QString::fromStdString(formats::formatReal(v));
}

}  // namespace

void buildCommandForm(PropertyForm& form) {
  form.addSection(QObject::tr("Command"));
  form.addName<Command>();
  form.addText<Command>(
      QObject::tr("Description"), "description", [](const Command& c) { return c.description; },
      [](Command& c, const std::string& s) { c.description = s; });

  form.addSection(QObject::tr("Parameters"));
  EditableTable params = makeTable(
      &form, {QObject::tr("name"), QObject::tr("min"), QObject::tr("max"), QObject::tr("default")},
      [&form] {
        form.commit<Command>("parameters", [](Command& c) {
          formats::CommandParameter p;
          p.name = "p" + std::to_string(c.parameters.size() + 1);
          c.parameters.push_back(p);
        });
      },
      [&form](int row) {
        form.commit<Command>("parameters", [row](Command& c) {
          if (row < int(c.parameters.size())) c.parameters.erase(c.parameters.begin() + row);
        });
      });
  QObject::connect(params.table, &QTableWidget::cellChanged, &form,
                   [&form, t = params.table](int row, int) {
                     form.commit<Command>("parameters", [&](Command& c) {
                       if (row >= int(c.parameters.size())) return;
                       formats::CommandParameter& p = c.parameters[std::size_t(row)];
                       p.name = cell(t, row, 0).toStdString();
                       p.min = cell(t, row, 1).toDouble();
                       p.max = cell(t, row, 2).toDouble();
                       p.defaultValue = cell(t, row, 3).toDouble();
                     });
                   });
  form.addRow(QString(), params.widget, [&form, t = params.table] {
    const QSignalBlocker block(t);
    const Command c = form.current<Command>();
    t->setRowCount(int(c.parameters.size()));
    for (int r = 0; r < int(c.parameters.size()); ++r) {
      const formats::CommandParameter& p = c.parameters[std::size_t(r)];
      setRow(
          t, r,
          {QString::fromStdString(p.name), number(p.min), number(p.max), number(p.defaultValue)});
    }
  });

  form.addSection(QObject::tr("Moves (played together)"));
  EditableTable moves = makeTable(
      &form, {QObject::tr("action"), QObject::tr("to (value or parameter)"), QObject::tr("speed")},
      [&form] {
        form.commit<Command>("moves", [&form](Command& c) {
          formats::CommandMove m;
          const formats::SmartObject& o = form.document()->object();
          if (!o.actions.empty()) {
            m.action = o.actions.front().name;
            m.to = o.actions.front().max;
          } else {
            m.to = 0.0;
          }
          c.moves.push_back(m);
        });
      },
      [&form](int row) {
        form.commit<Command>("moves", [row](Command& c) {
          if (row < int(c.moves.size())) c.moves.erase(c.moves.begin() + row);
        });
      });
  moves.table->setToolTip(
      QObject::tr("Targets and speeds are in the action's unit: radians and rad/s "
                  "for rotations, metres and m/s for translations"));
  QObject::connect(moves.table, &QTableWidget::cellChanged, &form,
                   [&form, t = moves.table](int row, int) {
                     form.commit<Command>("moves", [&](Command& c) {
                       if (row >= int(c.moves.size())) return;
                       formats::CommandMove& m = c.moves[std::size_t(row)];
                       m.action = cell(t, row, 0).toStdString();
                       bool isNumber = false;
                       const double to = cell(t, row, 1).toDouble(&isNumber);
                       m.to = isNumber ? std::optional<double>(to) : std::nullopt;
                       m.toParameter = isNumber ? std::string() : cell(t, row, 1).toStdString();
                       bool hasSpeed = false;
                       const double speed = cell(t, row, 2).toDouble(&hasSpeed);
                       m.speed = hasSpeed ? std::optional<double>(speed) : std::nullopt;
                     });
                   });
  form.addRow(QString(), moves.widget, [&form, t = moves.table] {
    const QSignalBlocker block(t);
    const Command c = form.current<Command>();
    t->setRowCount(int(c.moves.size()));
    for (int r = 0; r < int(c.moves.size()); ++r) {
      const formats::CommandMove& m = c.moves[std::size_t(r)];
      setRow(t, r,
             {QString::fromStdString(m.action),
              m.to ? number(*m.to) : QString::fromStdString(m.toParameter),
              m.speed ? number(*m.speed) : QString()});
    }
  });
}

std::optional<formats::Value> parseVariableValue(const Variable& v, const std::string& text,
                                                 QString* problem) {
  const QString t = QString::fromStdString(text).trimmed();
  bool ok = false;
  switch (v.type) {
    case formats::VarType::Bool:
      if (t == "true" || t == "false") return formats::Value(t == "true");
      *problem = QObject::tr("a bool is true or false");
      return std::nullopt;
    case formats::VarType::Int: {
      const qlonglong n = t.toLongLong(&ok);
      if (ok) return formats::Value(std::int64_t(n));
      *problem = QObject::tr("not a whole number");
      return std::nullopt;
    }
    case formats::VarType::Float: {
      const double d = t.toDouble(&ok);
      if (ok) return formats::Value(d);
      *problem = QObject::tr("not a number");
      return std::nullopt;
    }
    case formats::VarType::String:
      return formats::Value(text);
    case formats::VarType::Enum:
      if (std::find(v.values.begin(), v.values.end(), t.toStdString()) != v.values.end())
        return formats::Value(t.toStdString());
      *problem = QObject::tr("not one of the values");
      return std::nullopt;
  }
  return std::nullopt;
}

void buildVariableForm(PropertyForm& form) {
  form.addSection(QObject::tr("Variable"));
  form.addName<Variable>();
  form.addChoice<Variable>(
      QObject::tr("Type"), "type",
      [] {
        return QStringList{"bool", "int", "float", "string", "enum"};
      },
      [](const Variable& v) { return std::string(formats::varTypeName(v.type)); },
      [](Variable& v, const std::string& s) {
        v.type = formats::parseVarType(s).value_or(v.type);
        // The initial value follows the type.
        switch (v.type) {
          case formats::VarType::Bool:
            v.initial = false;
            break;
          case formats::VarType::Int:
            v.initial = std::int64_t(0);
            break;
          case formats::VarType::Float:
            v.initial = 0.0;
            break;
          case formats::VarType::String:
            v.initial = std::string();
            break;
          case formats::VarType::Enum:
            if (v.values.empty()) v.values = {"off", "on"};
            v.initial = v.values.front();
            break;
        }
        if (v.type != formats::VarType::Int && v.type != formats::VarType::Float)
          v.min = v.max = std::nullopt;
        if (v.type != formats::VarType::Enum) v.values.clear();
      });
  const Variable now = form.current<Variable>();
  if (now.type == formats::VarType::Enum)
    form.addText<Variable>(
        QObject::tr("Values"), "values",
        [](const Variable& v) { return joinList(v.values).toStdString(); },
        [](Variable& v, const std::string& s) {
          v.values = splitList(s);
          const auto* initial = std::get_if<std::string>(&v.initial);
          if (!v.values.empty() &&
              (!initial || std::find(v.values.begin(), v.values.end(), *initial) == v.values.end()))
            v.initial = v.values.front();
        });
  auto* initial = new QLineEdit(&form);
  QObject::connect(initial, &QLineEdit::editingFinished, &form, [&form, initial] {
    QString problem;
    const Variable v = form.current<Variable>();
    std::optional<formats::Value> value =
        parseVariableValue(v, initial->text().toStdString(), &problem);
    initial->setStyleSheet(value ? QString() : QStringLiteral("background: #f4c7c3;"));
    initial->setToolTip(problem);
    if (value) form.commit<Variable>("initial", [&](Variable& x) { x.initial = *value; });
  });
  form.addRow(QObject::tr("Initial value"), initial, [&form, initial] {
    if (initial->hasFocus()) return;
    const Variable v = form.current<Variable>();
    const std::string* s = std::get_if<std::string>(&v.initial);
    initial->setText(s ? QString::fromStdString(*s)
                       : QString::fromStdString(formats::valueToText(v.initial)));
  });
  if (now.type == formats::VarType::Int || now.type == formats::VarType::Float) {
    auto bound = [&form](const QString& label, const char* field, bool isMin) {
      form.addText<Variable>(
              label, field,
              [isMin](const Variable& v) {
                const std::optional<double>& b = isMin ? v.min : v.max;
                return b ? formats::formatReal(*b) : std::string();
              },
              [isMin](Variable& v, const std::string& s) {
                bool ok = false;
                const double d = QString::fromStdString(s).toDouble(&ok);
                (isMin ? v.min : v.max) = ok ? std::optional<double>(d) : std::nullopt;
              })
          ->setPlaceholderText(QObject::tr("none"));
    };
    bound(QObject::tr("Minimum"), "minimum", true);
    bound(QObject::tr("Maximum"), "maximum", false);
  }
  form.addText<Variable>(
      QObject::tr("Description"), "description", [](const Variable& v) { return v.description; },
      [](Variable& v, const std::string& s) { v.description = s; });
}

void buildBehaviourForm(PropertyForm& form) {
  using formats::Behaviour;
  form.addSection(QObject::tr("Behaviour"));
  form.addName<Behaviour>();
  form.addText<Behaviour>(
      QObject::tr("Description"), "description", [](const Behaviour& b) { return b.description; },
      [](Behaviour& b, const std::string& s) { b.description = s; });
  form.addInteger<Behaviour>(
      QObject::tr("Capacity (agents)"), "capacity", 1, 1000,
      [](const Behaviour& b) { return b.capacity; }, [](Behaviour& b, int v) { b.capacity = v; });
  auto* when = new QLineEdit(&form);
  when->setPlaceholderText(QObject::tr("always available"));
  QObject::connect(when, &QLineEdit::editingFinished, &form, [&form, when] {
    const std::string text = when->text().trimmed().toStdString();
    if (text.empty()) {
      form.commit<Behaviour>("precondition", [](Behaviour& b) { b.precondition.reset(); });
      return;
    }
    formats::ConditionParse parsed = formats::parseCondition(text);
    if (!parsed.ok()) {
      when->setStyleSheet(QStringLiteral("background: #f4c7c3;"));
      when->setToolTip(QString::fromStdString(parsed.diagnostics.items().front().message));
      return;
    }
    when->setStyleSheet(QString());
    form.commit<Behaviour>("precondition",
                           [&](Behaviour& b) { b.precondition = parsed.condition; });
  });
  form.addRow(QObject::tr("When"), when, [&form, when] {
    if (when->hasFocus()) return;
    const Behaviour b = form.current<Behaviour>();
    when->setText(b.precondition ? QString::fromStdString(formats::printCondition(*b.precondition))
                                 : QString());
  });
  auto* steps = new QLabel(&form);
  steps->setWordWrap(true);
  form.addRow(QObject::tr("Instructions"), steps, [&form, steps] {
    steps->setText(QObject::tr("%n instruction(s); edit them in the Behaviour editor.", nullptr,
                               int(form.current<Behaviour>().instructions.size())));
  });
}

}  // namespace somod::modeler
