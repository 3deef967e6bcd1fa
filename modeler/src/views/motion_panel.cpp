#include "views/motion_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>

#include <cmath>

#include "document/kinematics.h"

namespace somod::modeler {

namespace {

constexpr int kSteps = 1000;

}  // namespace

MotionPanel::MotionPanel(ViewScene* scene, QWidget* parent)
    : QWidget(parent),
      scene_(scene),
      choice_(new QComboBox(this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      play_(new QPushButton(this)),
      label_(new QLabel(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  choice_->setMinimumWidth(180);
  slider_->setRange(0, kSteps);
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play or pause (F5)"));
  auto* reset =
      new QPushButton(style()->standardIcon(QStyle::SP_MediaSkipBackward), QString(), this);
  reset->setToolTip(tr("Back to the initial pose (Shift+F5)"));
  label_->setMinimumWidth(170);
  layout->addWidget(new QLabel(tr("Play"), this));
  layout->addWidget(choice_);
  layout->addWidget(play_);
  layout->addWidget(reset);
  layout->addWidget(slider_, 1);
  layout->addWidget(label_);
  timer_.setInterval(16);
  connect(&timer_, &QTimer::timeout, this, [this] {
    const double d = std::max(duration(), 1e-3);
    double f = fractionAtStart_ + clock_.elapsed() / 1000.0 / d;
    if (f >= 1.0) {
      f = 1.0;
      togglePlay();
    }
    setFraction(f);
  });
  connect(play_, &QPushButton::clicked, this, &MotionPanel::togglePlay);
  connect(reset, &QPushButton::clicked, this, &MotionPanel::reset);
  connect(slider_, &QSlider::valueChanged, this, &MotionPanel::apply);
  connect(choice_, QOverload<int>::of(&QComboBox::activated), this, [this] { setFraction(0.0); });
  ObjectDocument* doc = scene->document();
  connect(doc, &ObjectDocument::changed, this, &MotionPanel::fillChoices);
  connect(doc, &ObjectDocument::currentItemChanged, this, [this](ItemRef ref) {
    if (!timer_.isActive()) choose(ref);
  });
  fillChoices();
}

void MotionPanel::fillChoices() {
  const ItemRef keep = chosen();
  const QSignalBlocker block(choice_);
  choice_->clear();
  const formats::SmartObject& o = scene_->document()->object();
  for (int i = 0; i < int(o.actions.size()); ++i)
    choice_->addItem(tr("action %1").arg(QString::fromStdString(o.actions[std::size_t(i)].name)),
                     QVariantList{int(ItemKind::Action), i});
  for (int i = 0; i < int(o.commands.size()); ++i)
    choice_->addItem(tr("command %1").arg(QString::fromStdString(o.commands[std::size_t(i)].name)),
                     QVariantList{int(ItemKind::Command), i});
  for (int i = 0; i < choice_->count(); ++i) {
    const QVariantList v = choice_->itemData(i).toList();
    if (keep.valid() && v[0].toInt() == int(keep.kind) && v[1].toInt() == keep.index)
      choice_->setCurrentIndex(i);
  }
  const bool any = choice_->count() > 0;
  play_->setEnabled(any);
  slider_->setEnabled(any);
  if (!any) label_->setText(tr("no actions"));
}

ItemRef MotionPanel::chosen() const {
  const QVariantList v = choice_->currentData().toList();
  if (v.size() != 2) return {};
  return ItemRef{static_cast<ItemKind>(v[0].toInt()), v[1].toInt()};
}

bool MotionPanel::choose(ItemRef ref) {
  if (ref.kind != ItemKind::Action && ref.kind != ItemKind::Command) return false;
  for (int i = 0; i < choice_->count(); ++i) {
    const QVariantList v = choice_->itemData(i).toList();
    if (v[0].toInt() == int(ref.kind) && v[1].toInt() == ref.index) {
      choice_->setCurrentIndex(i);
      setFraction(slider_->value() / double(kSteps));
      return true;
    }
  }
  return false;
}

double MotionPanel::duration() const {
  const formats::SmartObject& o = scene_->document()->object();
  const ItemRef ref = chosen();
  if (ref.kind == ItemKind::Action && ref.index < int(o.actions.size())) {
    const formats::Action& a = o.actions[std::size_t(ref.index)];
    return std::abs(a.max - a.min) / std::max(a.speed, 1e-6);
  }
  if (ref.kind == ItemKind::Command && ref.index < int(o.commands.size()))
    return commandDuration(o, o.commands[std::size_t(ref.index)], initialActionValues(o));
  return 0.0;
}

void MotionPanel::setFraction(double fraction) {
  slider_->setValue(int(std::lround(std::clamp(fraction, 0.0, 1.0) * kSteps)));
  apply();
}

void MotionPanel::apply() {
  const formats::SmartObject& o = scene_->document()->object();
  const ItemRef ref = chosen();
  const double f = slider_->value() / double(kSteps);
  std::vector<double> values = initialActionValues(o);
  if (ref.kind == ItemKind::Action && ref.index < int(o.actions.size())) {
    const formats::Action& a = o.actions[std::size_t(ref.index)];
    values[std::size_t(ref.index)] = a.min + f * (a.max - a.min);
    const bool rotation = a.type == formats::ActionType::Rotation;
    label_->setText(rotation ? tr("%1° of %2°")
                                   .arg(values[std::size_t(ref.index)] * 57.2958, 0, 'f', 1)
                                   .arg(a.max * 57.2958, 0, 'f', 1)
                             : tr("%1 m of %2 m")
                                   .arg(values[std::size_t(ref.index)], 0, 'f', 3)
                                   .arg(a.max, 0, 'f', 3));
  } else if (ref.kind == ItemKind::Command && ref.index < int(o.commands.size())) {
    const double d = duration();
    values = commandValuesAt(o, o.commands[std::size_t(ref.index)], values, f * d);
    label_->setText(tr("%1 s of %2 s").arg(f * d, 0, 'f', 2).arg(d, 0, 'f', 2));
  } else {
    return;
  }
  scene_->setActionValues(values);
}

void MotionPanel::togglePlay() {
  if (timer_.isActive()) {
    timer_.stop();
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    return;
  }
  if (!chosen().valid()) return;
  if (slider_->value() >= kSteps) setFraction(0.0);
  fractionAtStart_ = slider_->value() / double(kSteps);
  clock_.start();
  timer_.start();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
}

void MotionPanel::reset() {
  if (timer_.isActive()) togglePlay();
  const QSignalBlocker block(slider_);
  slider_->setValue(0);
  scene_->setActionValues(std::nullopt);
  label_->clear();
}

}  // namespace somod::modeler
