// glimpse_profile: the silhouette in focus read from a small foveal view (16 x 16 by default,
// `somod train --extractor glimpse_profile`), with none of shape_profile's image filtering:
// its size in metres, its outline from bottom to top and across, its grey levels across it
// and down it, its side faces and its top face. The cues are shape_profile's own
// (silhouette_cues.h, face_cues.h) at fewer samples; the pyramid's derivative responses, the
// resampled patch and the silhouette's grid are left out. perception.md, "Features".
#include "face_cues.h"
#include "foveal.h"
#include "silhouette_cues.h"

namespace somod::runtime::detail {
namespace {

constexpr int kWidthSamples = 8;
constexpr int kShadeSamples = 6;
constexpr int kSideSamples = 8;
constexpr int kContourSamples = 8;

class GlimpseProfile : public FeatureExtractor {
 public:
  GlimpseProfile() {
    manifest_.name = "glimpse_profile";
    manifest_.description =
        "physical size, outline, grey-level profiles and face cues of a small foveal view, "
        "with no image filtering: a fast look";
    manifest_.parameters = {{"width_samples", std::to_string(kWidthSamples)},
                            {"shade_samples", std::to_string(kShadeSamples)}};
    manifest_.outputSize =
        silhouetteCueCount(kWidthSamples, kShadeSamples, kSideSamples, kContourSamples) +
        faceCueCount();
    manifest_.fovealColumns = 16;
    manifest_.fovealRows = 16;
  }
  const ExtractorManifest& manifest() const override { return manifest_; }

  void extract(const Region& region, const Foveal& f, std::vector<float>& out) const override {
    (void)region;
    out.clear();
    const Extent e = extent(f);
    if (e.top < 0 || f.patch.width < 2 || f.patch.height < 2) {
      out.assign(static_cast<std::size_t>(manifest_.outputSize), 0.0f);
      return;
    }
    sizeCues(f, e, out);
    widthProfile(e, kWidthSamples, out);
    shadeProfiles(f, e, kShadeSamples, out);
    sideCues(f, e, kSideSamples, out);
    contourCues(f, e, kContourSamples, out);
    litTopCue(f, e, out);
    faceCues(f, e.x0, e.x1, e.top, e.bottom, out);
  }

 private:
  ExtractorManifest manifest_;
};

}  // namespace

std::unique_ptr<FeatureExtractor> makeGlimpseProfile() {
  return std::make_unique<GlimpseProfile>();
}

}  // namespace somod::runtime::detail
