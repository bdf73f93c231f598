// The parts of the render layer that call into the bust layer (Bust::Mesh).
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
  if (bust == nullptr)
    return RenderViews(options, hair, static_cast<const TriangleMesh*>(nullptr), views);
  const TriangleMesh mesh = bust->Mesh();
  return RenderViews(options, hair, &mesh, views);
}

}  // namespace hairgan
