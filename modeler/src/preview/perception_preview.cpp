#include "preview/perception_preview.h"

#include <cmath>
#include <filesystem>

#include "preview/behaviour_preview.h"
#include "somod/runtime/compile.h"
#include "somod/runtime/random.h"

namespace somod::modeler {

namespace {

constexpr double kSightRange = 30.0;  ///< metres the preview's eyes see

runtime::Vec3 objectCentre(const runtime::Model& model) {
  const runtime::Aabb& b = model.objects.front().restBounds;
  return b.empty() ? runtime::Vec3::Zero() : b.center();
}

}  // namespace

PerceptionPreview::PerceptionPreview(ObjectDocument* document,
                                     const formats::PostureLibrary* postures, QObject* parent)
    : QObject(parent), document_(document), postures_(postures) {}

PerceptionPreview::~PerceptionPreview() = default;

QString PerceptionPreview::defaultModel(const QString& retina) {
  const std::filesystem::path p = std::filesystem::path(runtime::resourceDir()) / "models" /
                                  ("default-" + retina.toStdString() + ".yml");
  return QString::fromStdString(p.string());
}

bool PerceptionPreview::loadModel(const QString& path) {
  problems_ = {};
  std::shared_ptr<const runtime::PerceptionModel> loaded =
      runtime::PerceptionModel::load(path.toStdString(), problems_);
  if (!loaded) {
    emit updated();
    return false;
  }
  classifier_ = std::move(loaded);
  modelPath_ = path;
  perceiver_.reset();
  model_.reset();
  return true;
}

void PerceptionPreview::setViewpoint(const Viewpoint& viewpoint) {
  viewpoint_ = viewpoint;
}

void PerceptionPreview::setAgentSource(const BehaviourPreview* source) {
  source_ = source;
}

bool PerceptionPreview::compile() {
  const std::string body = source_ != nullptr ? source_->body() : std::string("humanoid");
  if (model_ && perceiver_ && body == modelBody_) return true;
  perceiver_.reset();
  model_.reset();
  const runtime::PipelineSettings& pipeline = classifier_->pipeline();
  PreviewWorldOptions options;
  options.postures = postures_;
  options.body = body;
  options.perception.perceiver = "retina";
  options.perception.retina = pipeline.retina.height > 1 ? "2d" : "1d";
  options.perception.width = pipeline.retina.width;
  options.perception.height = pipeline.retina.height;
  options.perception.fieldOfView = pipeline.retina.fieldOfView;
  options.perception.range = kSightRange;
  options.perception.model = modelPath_.toStdString();
  model_ = buildPreviewWorld(document_->object(), options, problems_);
  if (!model_) return false;
  perceiver_ = std::make_unique<runtime::RetinaPerceiver>(*model_, classifier_);
  modelBody_ = body;
  return true;
}

void PerceptionPreview::placeEyes(runtime::State& state) const {
  runtime::AgentState& a = state.agents.at(kPreviewAgent);
  const formats::HeadSpec& head = model_->agents.at(kPreviewAgent).body.spec.head;
  const runtime::Run* run = source_ != nullptr ? source_->run() : nullptr;
  if (run != nullptr && run->state().instances.size() == state.instances.size()) {
    // The stand-in's eyes as the behaviour preview has them, on the object as it is there.
    const runtime::AgentState& other = run->state().agents.at(kPreviewAgent);
    a.x = other.x;
    a.y = other.y;
    a.z = other.z;
    a.yaw = other.yaw;
    a.pan = other.pan;
    a.tilt = other.tilt;
    a.vergence = other.vergence;
    state.instances = run->state().instances;
    state.time = run->state().time;
  } else {
    // Eyes at the viewpoint, the head turned to the centre, both eyes verged on it.
    const runtime::Vec3 c = objectCentre(*model_);
    const Viewpoint& v = viewpoint_;
    const runtime::Vec3 e =
        c + v.distance * runtime::Vec3(std::cos(v.elevation) * std::cos(v.azimuth),
                                       std::cos(v.elevation) * std::sin(v.azimuth),
                                       std::sin(v.elevation));
    a.yaw = std::atan2(c.y() - e.y(), c.x() - e.x());
    a.x = e.x() - head.forward * std::cos(a.yaw);
    a.y = e.y() - head.forward * std::sin(a.yaw);
    a.z = e.z() - head.height;
    a.pan = 0.0;
    a.tilt = std::atan2(c.z() - e.z(), (c - e).head<2>().norm());
    a.vergence = 2.0 * std::atan(0.5 * head.baseline / std::max(v.distance, 0.05));
  }
  const runtime::InstanceState& is = state.instances.at(kPreviewInstance);
  const runtime::Vec3 eye(a.x, a.y, a.z + head.height);
  a.near = {{kPreviewInstance, (is.bounds.empty() ? eye : is.bounds.center() - eye).norm()}};
}

bool PerceptionPreview::refresh() {
  glance_.reset();
  bestClass_.clear();
  bestConfidence_ = 0.0;
  if (!classifier_ && !loadModel(defaultModel())) return false;
  problems_ = {};
  if (!compile()) {
    emit updated();
    return false;
  }
  runtime::State state = runtime::makeState(*model_);
  placeEyes(state);
  eyes_ = runtime::eyePoses(*model_, state, kPreviewAgent);
  // The same noise for the same view: moving a slider back shows the same picture.
  runtime::Rng rng = runtime::Rng::stream(state.seed, 0, 0x9e3779b9u);
  glance_ = perceiver_->glance(*model_, state, kPreviewAgent, rng, {});
  if (glance_->look.observation) {
    const runtime::Prediction best = classifier_->predict(glance_->look.observation->features);
    if (best.label >= 0) {
      bestClass_ = QString::fromStdString(classifier_->classes().at(std::size_t(best.label)));
      bestConfidence_ = best.confidence;
    }
  }
  emit updated();
  return true;
}

QString PerceptionPreview::predictionText() const {
  if (!glance_) return tr("no look");
  if (!glance_->look.observation)
    return glance_->look.regions.empty() ? tr("nothing in view") : tr("no region attended");
  const runtime::Prediction& p = glance_->prediction;
  QString out;
  if (p.label >= 0) {
    out = tr("%1 %2%")
              .arg(QString::fromStdString(classifier_->classes().at(std::size_t(p.label))))
              .arg(std::lround(100 * p.confidence));
  } else {
    out = tr("unknown (best: %1 %2%)").arg(bestClass_).arg(std::lround(100 * bestConfidence_));
  }
  if (glance_->percept) {
    const runtime::Percept& seen = *glance_->percept;
    if (seen.whole) {
      out += tr(", whole object");
    } else {
      const runtime::ObjectModel& om = model_->objects.front();
      out +=
          seen.part >= 0 && seen.part < int(om.parts.size())
              ? tr(", part %1").arg(QString::fromStdString(om.parts[std::size_t(seen.part)].name))
              : tr(", part of a larger shape");
    }
    out += tr(", %1 m away").arg(seen.distance, 0, 'f', 2);
  }
  return out;
}

}  // namespace somod::modeler
