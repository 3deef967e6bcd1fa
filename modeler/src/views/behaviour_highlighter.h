// Highlighting of the behaviour syntax: keywords, numbers, strings, comments, and names
// coloured by the class of item they refer to.
#pragma once

#include <QSyntaxHighlighter>

#include <functional>
#include <optional>

#include "document/item_kind.h"

namespace somod::modeler {

/// A highlighter for docs/behaviour-language.md.
class BehaviourHighlighter : public QSyntaxHighlighter {
  Q_OBJECT
 public:
  /// lookup tells which kind of item a name is (nullopt when it names nothing).
  BehaviourHighlighter(QTextDocument* document,
                       std::function<std::optional<ItemKind>(const QString&)> lookup);

  /// The keywords of the language.
  static const QStringList& keywords();

 protected:
  void highlightBlock(const QString& text) override;

 private:
  std::function<std::optional<ItemKind>(const QString&)> lookup_;
};

}  // namespace somod::modeler
