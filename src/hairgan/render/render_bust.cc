// The parts of the render layer that call into the bust layer (Bust::Mesh, Bust::Posed).
#include "hairgan/bust/bust.h"
#include "hairgan/render/render.h"
#include "hairgan/render/views.h"

namespace hairgan {

RenderResult RenderStrands(const RenderOptions& options, const HairModel& hair, const Bust* bust) {
  if (bust == nullptr) return RenderStrands(options, hair);
  const TriangleMesh mesh = bust->Mesh();
  return RenderStrands(options, hair, &mesh);
}

std::vector<RenderResult> RenderViews(const RenderOptions& options, const HairModel& hair,
                                      const Bust* bust, const std::vector<View>& views) {
  options.Check();
  std::vector<RenderResult> results;
  for (const View view : views) {
    const Eigen::Isometry3d transform = ViewTransform(view);
    RenderOptions o = options;
    o.head_center = transform * options.head_center;
    const HairModel turned = TransformHair(hair, transform);
    if (bust != nullptr) {
      const Bust posed = bust->Posed(transform * bust->pose());
      results.push_back(RenderStrands(o, turned, &posed));
    } else {
      results.push_back(RenderStrands(o, turned));
    }
  }
  return results;
}

}  // namespace hairgan
